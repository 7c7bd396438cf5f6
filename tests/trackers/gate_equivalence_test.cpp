// The centre-distance gate never removes a pair the threshold would accept: for every
// similarity (each with its default and a loose threshold) and assigner, tracking with the gate
// gives the same output, bit for bit, as computing every pair — on the real KITTI PointRCNN
// detections of the training split and on a dense synthetic scene (400 objects, clutter).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/datasets/dataset_catalogue.hpp"
#include "support/dense_scene.hpp"
#include "support/paths.hpp"
#include "trackers/kitti_reference_run.hpp"
#include "trackers/scene_stepper.hpp"

namespace motbench {
namespace {

using nlohmann::json;

struct GateCase {
  std::string preset;
  json similarity;
  std::string association;
};

std::vector<GateCase> gate_cases() {
  std::vector<GateCase> cases;
  const json similarities[] = {
      {{"type", "iou_3d"}, {"threshold", 0.01}},
      {{"type", "bev_iou"}, {"threshold", 0.1}},
      {{"type", "giou_3d"}, {"threshold", -0.2}},
      {{"type", "giou_3d"}, {"threshold", -0.8}, {"float32_costs", true}},
      {{"type", "bev_giou"}, {"threshold", -0.5}},
      {{"type", "center_distance_bev"}, {"threshold", 2.0}},
      {{"type", "center_distance_3d"}, {"threshold", 4.0}, {"float32_costs", true}},
      {{"type", "aggregated_pairwise_cost"}, {"threshold", 4.0}},
  };
  for (const json& s : similarities)
    for (const char* a : {"hungarian", "greedy"}) cases.push_back({"ab3dmot", s, a});
  for (const double t : {11.0, 30.0}) {
    cases.push_back({"ab3dmot-mh", {{"type", "mahalanobis"}, {"threshold", t}}, "greedy"});
    cases.push_back({"ab3dmot-mh", {{"type", "mahalanobis"}, {"threshold", t}}, "hungarian"});
  }
  // The physical bound (distance_bounded_similarity.hpp), for the all-pairs Hungarian too.
  const json bounded[] = {
      {{"type", "mahalanobis"}, {"threshold", 11.0}, {"max_distance", 2.0}},
      {{"type", "giou_3d"}, {"threshold", -0.8}, {"max_distance", 1.0}},
  };
  for (const json& s : bounded)
    for (const char* a : {"hungarian", "greedy"})
      cases.push_back({s.at("type") == "mahalanobis" ? "ab3dmot-mh" : "ab3dmot", s, a});
  cases.push_back(
      {"ab3dmot-all",
       {{"type", "association_log_likelihood"}, {"threshold", 140.0}, {"max_distance", 2.0}},
       "greedy"});
  for (const double t : {140.0, 400.0})
    cases.push_back(
        {"ab3dmot-all", {{"type", "association_log_likelihood"}, {"threshold", t}}, "greedy"});
  return cases;
}

MultiClassTracker tracker_of(const GateCase& c, bool gate) {
  return test::tracker_with(c.preset, json{{"pipeline",
                                            {{"similarity", c.similarity},
                                             {"association", {{"type", c.association}}},
                                             {"gate", gate}}}});
}

// Bit-identical outputs; returns the first difference or "".
std::string difference(const PerFrame<TrackedObject>& a, const PerFrame<TrackedObject>& b) {
  if (a.size() != b.size()) return "frame counts differ";
  for (std::size_t f = 0; f < a.size(); ++f) {
    if (a[f].size() != b[f].size()) return "frame " + std::to_string(f) + ": row counts differ";
    for (std::size_t i = 0; i < a[f].size(); ++i) {
      const TrackedObject &x = a[f][i], &y = b[f][i];
      if (x.track_id != y.track_id || x.category != y.category || x.box.x != y.box.x ||
          x.box.y != y.box.y || x.box.z != y.box.z || x.box.l != y.box.l || x.box.w != y.box.w ||
          x.box.h != y.box.h || x.box.yaw != y.box.yaw || x.score != y.score)
        return "frame " + std::to_string(f) + " row " + std::to_string(i) + " differs";
    }
  }
  return "";
}

std::size_t rows_of(const PerFrame<TrackedObject>& out) {
  std::size_t n = 0;
  for (const auto& f : out) n += f.size();
  return n;
}

TEST(GateEquivalence, SameResultsWithAndWithoutTheGateOnKittiPointRcnn) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  const auto dataset = open_dataset("kitti", test::data_dir());
  std::vector<Sequence> sequences;
  for (const std::string& s : test::kitti_training_split())
    sequences.push_back(dataset->load(s, {"pointrcnn"}));
  for (const GateCase& c : gate_cases()) {
    MultiClassTracker gated = tracker_of(c, true), ungated = tracker_of(c, false);
    std::size_t rows = 0;
    for (const Sequence& s : sequences) {
      const auto a = gated.run(s, "pointrcnn");
      EXPECT_EQ(difference(a, ungated.run(s, "pointrcnn")), "")
          << c.similarity.dump() << " " << c.association << " on " << s.name;
      rows += rows_of(a);
    }
    EXPECT_GT(rows, 1000u) << c.similarity.dump();
  }
}

TEST(GateEquivalence, SameResultsWithAndWithoutTheGateWithDopplerAndPerDetectionNoise) {
  // The probabilistic similarities' other paths (the joint 8-dimensional residual; a covariance
  // per detection) on a dense radar scene: 300 objects, radar summaries on every detection.
  test::DenseScene scene;
  scene.objects = 300;
  scene.frames = 12;
  scene.radar = true;
  const PerFrame<Detection> detections = test::dense_scene(scene);
  const Sequence seq = test::dense_sequence(scene);
  const json doppler{{"prediction", {{"doppler", json::object()}}}};
  const json noise{{"detection_noise", {{"from", "points_and_score"}}}};
  std::vector<std::pair<std::string, json>> cases{
      {"ab3dmot-mh", doppler},
      {"ab3dmot-all", doppler},
      {"ab3dmot-mh", {{"similarity", noise}}},
      {"ab3dmot-all", {{"similarity", noise}, {"prediction", {{"doppler", json::object()}}}}}};
  for (const auto& [preset, pipeline] : cases) {
    json gated = pipeline, ungated = pipeline;
    gated["gate"] = true;
    ungated["gate"] = false;
    MultiClassTracker a = test::tracker_with(preset, json{{"pipeline", gated}});
    MultiClassTracker b = test::tracker_with(preset, json{{"pipeline", ungated}});
    const auto out = a.run(seq, detections);
    EXPECT_EQ(difference(out, b.run(seq, detections)), "") << preset << " " << pipeline.dump();
    EXPECT_GT(rows_of(out), 1000u) << preset << " " << pipeline.dump();
  }
}

TEST(GateEquivalence, SameResultsWithAndWithoutTheGateOnADenseScene) {
  // 400 objects on a 120 m square, scores in PointRCNN's logit range, 40 clutter boxes a frame.
  test::DenseScene scene;
  scene.objects = 400;
  scene.frames = 15;
  scene.side = 120;
  scene.max_car_speed = 12;
  scene.max_pedestrian_speed = 1.5;
  scene.score = {2, 10};
  scene.clutter = 40;
  scene.clutter_score = {0, 1};
  const PerFrame<Detection> detections = test::dense_scene(scene);
  const Sequence seq = test::dense_sequence(scene);
  for (const GateCase& c : gate_cases()) {
    MultiClassTracker gated = tracker_of(c, true), ungated = tracker_of(c, false);
    const auto a = gated.run(seq, detections);
    EXPECT_EQ(difference(a, ungated.run(seq, detections)), "")
        << c.similarity.dump() << " " << c.association;
    EXPECT_GT(rows_of(a), 2000u) << c.similarity.dump();
  }
}

}  // namespace
}  // namespace motbench
