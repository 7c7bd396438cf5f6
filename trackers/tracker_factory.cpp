#include "trackers/tracker_factory.hpp"

#include "trackers/association/assigner_factory.hpp"
#include "trackers/castrack/kitti_lidar_tracking.hpp"
#include "trackers/life/life_cycle_factory.hpp"
#include "trackers/prediction/motion_model_factory.hpp"
#include "trackers/preprocessing/preprocessor_factory.hpp"
#include "trackers/similarity/similarity_factory.hpp"

namespace motbench {

PipelineComponents build_pipeline(const ConfigNode& node) {
  PipelineComponents c;
  if (node.has("preprocessing"))
    for (const ConfigNode& p : node.children("preprocessing"))
      c.preprocessing.push_back(make_preprocessor(p));
  c.prediction = make_motion_model(node.child("prediction"));
  c.similarity = make_similarity(node.child("similarity"), *c.prediction);
  c.association = make_assigner(node.child("association"));
  c.life = make_life_cycle(node.child("life"));
  if (const auto second = node.optional_child("secondary_association")) {
    c.secondary_similarity = make_similarity(second->child("similarity"), *c.prediction);
    c.secondary_association = make_assigner(second->child("association"));
    second->reject_unknown_keys();
  }
  if (node.choice("frame", {"dataset", "kitti_lidar"}, "dataset") == "kitti_lidar")
    c.frame = std::make_unique<KittiLidarTrackingFrame>();
  if (const auto report = node.optional_child("report")) {
    c.report.min_score = report->number("min_score", c.report.min_score);
    c.report.score =
        report->choice("score", {"detection", "track_mean"}, "detection") == "track_mean"
            ? ReportRule::Score::TrackMean
            : ReportRule::Score::Detection;
    const std::string image_box = report->choice(
        "image_box", {"detection", "projected", "projected_when_missed"}, "detection");
    c.report.image_box = image_box == "projected"   ? ReportRule::ImageBox::Projected
                         : image_box == "detection" ? ReportRule::ImageBox::Detection
                                                    : ReportRule::ImageBox::ProjectedWhenMissed;
    // The lidar frame projects every row itself, after the report stage.
    if (c.frame && c.report.image_box != ReportRule::ImageBox::Detection)
      report->fail("image_box", "the kitti_lidar frame already reports projected image boxes");
    report->reject_unknown_keys();
  }
  if (const auto filter = node.optional_child("offline_filter")) {
    c.offline_filter = OfflineTrackFilter{filter->number("min_mean_score")};
    filter->reject_unknown_keys();
  }
  c.gate = node.boolean("gate", true);
  c.ego_motion = node.boolean("ego_motion", false);
  node.reject_unknown_keys();
  return c;
}

MultiClassTracker build_tracker(const TrackerConfig& config) {
  std::vector<ClassTracker> classes;
  for (Category c : config.classes()) classes.emplace_back(c, build_pipeline(config.class_node(c)));
  return MultiClassTracker(std::move(classes));
}

MultiClassTracker build_tracker(const std::string& preset, const std::string& params,
                                const std::string& config_file) {
  return build_tracker(load_tracker_config(preset, params, config_file));
}

}  // namespace motbench
