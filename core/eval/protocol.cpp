#include "core/eval/protocol.hpp"

#include <algorithm>
#include <cctype>
#include <span>

#include "core/data/category.hpp"
#include "core/geometry/frames.hpp"
#include "core/io/decimal_rounding.hpp"

namespace motbench {

std::vector<Category> Protocol::distractors(Category cls) const {
  if (!has_distractors) return {};
  if (cls == Category::Car) return {Category::Van};
  if (cls == Category::Pedestrian) return {Category::PersonSitting};
  return {};
}

std::optional<Category> Protocol::category_of_type(std::string_view type) const {
  // The file convention's own type names (core/data/kitti_tracking_file.hpp).
  return parse_type(type, convention);
}

Protocol kitti_protocol() {
  Protocol p;
  p.name = "kitti";
  p.convention = FileConvention::KittiCamera;
  p.default_similarity = EvalSimilarity{SimilarityKind::ImageIou, 2.0};
  return p;
}

Protocol vod_protocol() {
  Protocol p;
  p.name = "vod";
  p.convention = FileConvention::VodRadar;
  p.default_similarity = EvalSimilarity{SimilarityKind::CenterDistance, 4.0};
  p.default_min_height = -1;
  p.max_truncation = std::nullopt;
  p.ignore_rule = IgnoreRule::NearbyBox;
  p.has_distractors = false;
  p.camera_frame_decimals = 6;
  return p;
}

const std::vector<std::string>& default_metric_names() {
  static const std::vector<std::string> names{"hota", "clear", "identity"};
  return names;
}

bool EvalSettings::reports(std::string_view metric) const {
  return std::find(metrics.begin(), metrics.end(), metric) != metrics.end();
}

std::optional<Protocol> find_protocol(std::string_view name) {
  if (name == "kitti") return kitti_protocol();
  if (name == "vod") return vod_protocol();
  return std::nullopt;
}

namespace {

Box rounded_copy(KittiCameraBox k, int decimals) {
  for (double* v : {&k.x, &k.y, &k.z, &k.rotation_y}) *v = rounded_as_printed(*v, decimals);
  return from_kitti_camera(k);
}

}  // namespace

Box camera_frame_rounded(const Box& box, int decimals) {
  return rounded_copy(to_kitti_camera(box), decimals);
}

Box camera_frame_rounded(const KittiTrackingRow& row, FileConvention convention, int decimals) {
  KittiCameraBox k = to_kitti_camera(box_of(row, convention));
  k.rotation_y = row.rot;
  return rounded_copy(k, decimals);
}

EvalSettings default_settings(const Protocol& protocol) {
  EvalSettings s;
  s.protocol = protocol;
  s.similarity = protocol.default_similarity;
  s.min_height = protocol.default_min_height;
  return s;
}

EvalSettings default_settings(const Protocol& protocol, FileConvention files) {
  EvalSettings s = default_settings(protocol);
  s.protocol.convention = files;
  return s;
}

}  // namespace motbench
