#include "core/data/ground_truth_file.hpp"

#include "core/data/kitti_object_file.hpp"

namespace motbench {

std::optional<ImageBox> known_image_box(const ImageBox& b) {
  if (b.x1 == -1 && b.y1 == -1 && b.x2 == -1 && b.y2 == -1) return std::nullopt;
  return b;
}

ImageBox image_box_or_unknown(const std::optional<ImageBox>& box) {
  return box ? *box : ImageBox{-1, -1, -1, -1};
}

namespace {

KittiObjectRules ground_truth_rules(std::size_t num_frames, FileConvention convention) {
  KittiObjectRules rules;
  rules.convention = convention;
  rules.num_frames = num_frames;
  rules.ascending_frames = true;
  rules.ids_nonnegative = true;
  return rules;
}

}  // namespace

PerFrame<GroundTruthObject> read_ground_truth_file(const std::string& path, std::size_t num_frames,
                                                   FileConvention convention) {
  return read_kitti_objects<GroundTruthObject>(
      path, ground_truth_rules(num_frames, convention),
      tracking_frame_object<GroundTruthObject>(convention));
}

PerFrame<GroundTruthObject> parse_ground_truth(const std::string& path, std::string_view content,
                                               std::size_t num_frames, FileConvention convention) {
  return read_kitti_objects<GroundTruthObject>(path, ground_truth_rules(num_frames, convention),
                                               tracking_frame_object<GroundTruthObject>(convention),
                                               content);
}

std::vector<KittiTrackingRow> ground_truth_rows(const PerFrame<GroundTruthObject>& frames,
                                                FileConvention convention) {
  std::vector<KittiTrackingRow> rows;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (const GroundTruthObject& o : frames[f]) {
      KittiTrackingRow r;
      r.frame = static_cast<int>(f);
      r.track_id = o.track_id;
      r.type = o.type.empty() ? std::string(type_name(o.category, convention)) : o.type;
      r.truncation = o.truncation;
      r.occlusion = o.occlusion;
      r.alpha = o.alpha;
      r.image_box = image_box_or_unknown(o.image_box);
      set_box(r, o.box, convention);
      if (convention == FileConvention::VodRadar) r.score = o.score;
      rows.push_back(std::move(r));
    }
  }
  return rows;
}

std::string format_ground_truth(const PerFrame<GroundTruthObject>& frames,
                                FileConvention convention, NumberFormat format) {
  std::string out;
  for (const KittiTrackingRow& r : ground_truth_rows(frames, convention))
    out += format_kitti_tracking_row(r, format);
  return out;
}

}  // namespace motbench
