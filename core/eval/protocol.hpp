#pragma once
// Protocol: the rules of one benchmark's evaluation — which file convention its files use, how
// class names map to categories, which ground truth counts, which tracker boxes are forgiven —
// and EvalSettings, a protocol plus the choices a user may override (similarity, height rule,
// classes).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/category.hpp"
#include "core/data/kitti_tracking_file.hpp"
#include "core/eval/samota_settings.hpp"
#include "core/eval/similarity.hpp"

namespace motbench {

// How an unmatched tracker box is forgiven near a DontCare ground-truth row.
enum class IgnoreRule {
  ImageRegion,  // KITTI: more than half of its image box lies inside a DontCare image box
  NearbyBox,    // View-of-Delft: (h, w, l, x, y, z) within 1 m of a DontCare box
};

struct Protocol {
  std::string name;  // "kitti", "vod"
  FileConvention convention = FileConvention::KittiCamera;
  EvalSimilarity default_similarity;
  double default_min_height = 25;         // px; unmatched tracker boxes this tall or less go
  int max_occlusion = 2;                  // ground truth more occluded is a distractor
  std::optional<int> max_truncation = 0;  // ditto for truncation (cast to int); none: no rule
  IgnoreRule ignore_rule = IgnoreRule::ImageRegion;
  bool has_distractors = true;  // van for car, person sitting for pedestrian
  // The published View-of-Delft numbers were computed by TrackEval on copies of the files
  // converted to the KITTI camera frame: location (x, y, z) and rotation_y (= the file's rot,
  // unwrapped) printed with this many decimals, h w l copied as written. Measured on the
  // reference cases: rounding nothing, or also h w l, or the wrapped angle, leaves 1e-6 … 1e-5
  // in MOTP_sum; this rule leaves 1e-12. Set: similarities are those of such copies.
  std::optional<int> camera_frame_decimals;

  // The distractor categories of an evaluated class (matched tracker boxes on them are removed).
  std::vector<Category> distractors(Category cls) const;
  // The category of a class name as this dataset's files write it (case-insensitive); nothing
  // when the name is unknown to the dataset.
  std::optional<Category> category_of_type(std::string_view type) const;
};

Protocol kitti_protocol();
Protocol vod_protocol();
// "kitti" or "vod"; nothing for another name.
std::optional<Protocol> find_protocol(std::string_view name);

// The metrics reported unless asked otherwise: "hota", "clear", "identity".
const std::vector<std::string>& default_metric_names();

struct EvalSettings {
  Protocol protocol;
  EvalSimilarity similarity;
  double min_height = 25;  // negative: no height rule
  std::vector<Category> classes{Category::Car, Category::Pedestrian, Category::Cyclist};
  // The metrics reported, by their registry names (core/eval/metric_registry.hpp). HOTA, CLEAR
  // and Identity are evaluated together when any of them is listed (they share TrackEval's
  // preprocessing); AB3DMOT's "samota" only when listed, with its own rules and IoU (`samota`).
  std::vector<std::string> metrics = default_metric_names();
  SamotaSettings samota;

  bool reports(std::string_view metric) const;
};

// The camera-frame copy (see Protocol::camera_frame_decimals) of a box in memory, its angle
// being the one our writers print (wrapped to [-pi, pi)).
Box camera_frame_rounded(const Box& box, int decimals);
// The camera-frame copy of a file row in `convention`, its angle being the row's rot as written
// (a View-of-Delft rot is the KITTI rotation_y of the same box).
Box camera_frame_rounded(const KittiTrackingRow& row, FileConvention convention, int decimals);

// The protocol's defaults: its similarity, zero distance and height rule, all three classes.
EvalSettings default_settings(const Protocol& protocol);
// The same for files written in `files`' convention, which may differ from the protocol's: a
// folder `simulate` wrote is evaluated under the vod rules from KITTI camera-frame files
// (Dataset::convention()).
EvalSettings default_settings(const Protocol& protocol, FileConvention files);

}  // namespace motbench
