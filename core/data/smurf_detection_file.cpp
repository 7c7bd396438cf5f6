#include "core/data/smurf_detection_file.hpp"

#include <fmt/format.h>

#include <array>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"

namespace motbench {

namespace {

using nlohmann::json;

// The JSON being read, with errors that name the file and the JSON path.
class JsonReader {
 public:
  explicit JsonReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& where, std::string_view field,
                         const std::string& what) const {
    throw InputError(path_, where, std::string(field), what);
  }
  const json& member(const json& object, const std::string& where, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(where + "/" + key, key, "is missing");
    return *it;
  }
  const json& typed(const json& value, const std::string& where, std::string_view field,
                    json::value_t type, const char* type_name) const {
    if (value.type() != type) fail(where, field, fmt::format("is not {}", type_name));
    return value;
  }
  const json& array(const json& v, const std::string& where, std::string_view field) const {
    return typed(v, where, field, json::value_t::array, "an array");
  }
  const json& object(const json& v, const std::string& where, std::string_view field) const {
    return typed(v, where, field, json::value_t::object, "an object");
  }
  double number(const json& v, const std::string& where, std::string_view field) const {
    if (!v.is_number()) fail(where, field, fmt::format("'{}' is not a number", v.dump()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, field, "is not finite");
    return d;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

constexpr std::pair<const char*, Category> kSmurfClasses[] = {
    {"car", Category::Car}, {"pedestrian", Category::Pedestrian}, {"cyclist", Category::Cyclist}};

Box smurf_box(const JsonReader& in, const json& v, const std::string& where) {
  in.array(v, where, "box");
  if (v.size() != 7)
    in.fail(where, "box", fmt::format("has {} numbers, expected 7 (h w l x y z yaw)", v.size()));
  static constexpr const char* kNames[] = {"h", "w", "l", "x", "y", "z", "yaw"};
  double f[7];
  for (std::size_t i = 0; i < 7; ++i) {
    f[i] = in.number(v[i], where + "/" + std::to_string(i), kNames[i]);
    if (i < 3 && !(f[i] > 0))
      in.fail(where + "/" + std::to_string(i), kNames[i],
              fmt::format("box size {} is not positive", f[i]));
  }
  return Box{f[3], f[4], f[5], f[2], f[1], f[0], wrap_angle(f[6])};
}

// Every class key must be a SMURF class; boxes of one frame, car, pedestrian, cyclist.
std::vector<Detection> frame_detections(const JsonReader& in, const json& boxes, const json& scores,
                                        const std::string& frame) {
  const std::string bwhere = "/ground_truth_bboxes_hwlxyza/" + frame;
  const std::string swhere = "/bboxes_score/" + frame;
  in.object(boxes, bwhere, "frame");
  for (const auto& item : boxes.items()) {
    const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture one
    const bool known = std::any_of(std::begin(kSmurfClasses), std::end(kSmurfClasses),
                                   [&](const auto& c) { return key == c.first; });
    if (!known)
      in.fail(bwhere + "/" + key, "class",
              fmt::format("unknown class '{}' (expected car, pedestrian, cyclist)", key));
  }
  std::vector<Detection> out;
  for (const auto& [name, category] : kSmurfClasses) {
    const auto it = boxes.find(name);
    if (it == boxes.end()) continue;
    const std::string where = bwhere + "/" + name;
    in.array(*it, where, "boxes");
    const json& class_scores =
        in.array(in.member(scores, swhere, name), swhere + "/" + name, "scores");
    if (class_scores.size() != it->size())
      in.fail(swhere + "/" + name, "scores",
              fmt::format("has {} scores for {} boxes", class_scores.size(), it->size()));
    for (std::size_t i = 0; i < it->size(); ++i) {
      Detection d;
      d.category = category;
      d.box = smurf_box(in, (*it)[i], where + "/" + std::to_string(i));
      d.score = in.number(class_scores[i], swhere + "/" + name + "/" + std::to_string(i), "score");
      out.push_back(d);
    }
  }
  return out;
}

// The sample covariance (xx, xy, yy) of two points or more.
std::array<double, 3> sample_covariance(const std::vector<std::array<double, 2>>& xy) {
  double mx = 0, my = 0;
  for (const auto& p : xy) mx += p[0], my += p[1];
  const double n = static_cast<double>(xy.size());
  mx /= n, my /= n;
  std::array<double, 3> c{0, 0, 0};
  for (const auto& p : xy) {
    c[0] += (p[0] - mx) * (p[0] - mx);
    c[1] += (p[0] - mx) * (p[1] - my);
    c[2] += (p[1] - my) * (p[1] - my);
  }
  for (double& v : c) v /= n - 1;
  return c;
}

// Fills each detection's radar summary from the frame's `bbox_mask`, one row per detection.
void add_radar_summaries(const JsonReader& in, const json& radar, const std::string& frame,
                         std::vector<Detection>& detections) {
  const std::string where = "/radar_point_cloud_info/" + frame;
  in.object(radar, where, "frame");
  const auto mask_it = radar.find("bbox_mask");
  if (mask_it == radar.end()) return;
  const json& mask = in.array(*mask_it, where + "/bbox_mask", "bbox_mask");
  if (mask.size() != detections.size())
    in.fail(where + "/bbox_mask", "bbox_mask",
            fmt::format("has {} rows for {} boxes", mask.size(), detections.size()));
  if (detections.empty()) return;
  const json& velocity = in.array(in.member(radar, where, "velocity_r_compensated"),
                                  where + "/velocity_r_compensated", "velocity_r_compensated");
  // Every per-point array has one entry per radar point.
  const auto same_points = [&](const json& values, const std::string& field) {
    if (values.size() != velocity.size())
      in.fail(
          where + "/" + field, field,
          fmt::format("has {} points, velocity_r_compensated {}", values.size(), velocity.size()));
  };
  const json& rcs = in.array(in.member(radar, where, "RCS"), where + "/RCS", "RCS");
  same_points(rcs, "RCS");
  // velocity_r (as measured, relative to the moving radar) is optional.
  const auto relative_it = radar.find("velocity_r");
  const json* relative = relative_it == radar.end()
                             ? nullptr
                             : &in.array(*relative_it, where + "/velocity_r", "velocity_r");
  if (relative) same_points(*relative, "velocity_r");
  // Point positions [x, y, z] (radar frame = tracking frame) are optional too.
  const auto position_it = radar.find("position");
  const json* positions = position_it == radar.end()
                              ? nullptr
                              : &in.array(*position_it, where + "/position", "position");
  if (positions) same_points(*positions, "position");
  const auto point_xy = [&](std::size_t p) {
    const std::string pw = where + "/position/" + std::to_string(p);
    const json& xyz = in.array((*positions)[p], pw, "position");
    if (xyz.size() != 3) in.fail(pw, "position", fmt::format("has {} entries, not 3", xyz.size()));
    return std::array<double, 2>{in.number(xyz[0], pw + "/0", "position"),
                                 in.number(xyz[1], pw + "/1", "position")};
  };
  for (std::size_t b = 0; b < detections.size(); ++b) {
    const std::string row_where = where + "/bbox_mask/" + std::to_string(b);
    const json& row = in.array(mask[b], row_where, "bbox_mask");
    if (row.size() != velocity.size())
      in.fail(row_where, "bbox_mask",
              fmt::format("has {} entries for {} radar points", row.size(), velocity.size()));
    RadarSummary s;
    double sum_v = 0, sum_rcs = 0, sum_relative = 0;
    std::vector<std::array<double, 2>> xy;
    for (std::size_t p = 0; p < row.size(); ++p) {
      if (!row[p].is_boolean())
        in.fail(row_where + "/" + std::to_string(p), "bbox_mask", "is not true or false");
      if (!row[p].get<bool>()) continue;
      ++s.num_points;
      sum_v += in.number(velocity[p], where + "/velocity_r_compensated/" + std::to_string(p),
                         "velocity_r_compensated");
      sum_rcs += in.number(rcs[p], where + "/RCS/" + std::to_string(p), "RCS");
      if (relative)
        sum_relative +=
            in.number((*relative)[p], where + "/velocity_r/" + std::to_string(p), "velocity_r");
      if (positions) xy.push_back(point_xy(p));
    }
    if (xy.size() >= 2) s.point_covariance_xy = sample_covariance(xy);
    if (s.num_points > 0) {
      s.mean_radial_velocity = sum_v / s.num_points;
      s.mean_rcs = sum_rcs / s.num_points;
      if (relative) s.mean_relative_radial_velocity = sum_relative / s.num_points;
    }
    detections[b].radar = s;
  }
}

std::vector<double> relative_timestamps(const JsonReader& in, const json& root, std::size_t n) {
  const json& stamps =
      in.array(in.member(root, "", "time_stamp_info"), "/time_stamp_info", "time_stamp_info");
  if (stamps.size() != n)
    in.fail("/time_stamp_info", "time_stamp_info",
            fmt::format("has {} entries for {} frames", stamps.size(), n));
  std::vector<double> out(n);
  double first = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::string where = "/time_stamp_info/" + std::to_string(k);
    const double us = in.number(stamps[k], where, "time_stamp_info");
    if (k == 0) first = us;
    out[k] = (us - first) * 1e-6;
    if (k > 0 && !(out[k] > out[k - 1]))
      in.fail(where, "time_stamp_info", "timestamps do not increase");
  }
  return out;
}

}  // namespace

SmurfDetections parse_smurf_detections(const std::string& path, std::string_view content,
                                       std::size_t num_frames) {
  const JsonReader in(path);
  const json root = parse_json_document(path, content);
  in.object(root, "", "document");
  const json& frames = in.array(in.member(root, "", "ordered_frame_info"), "/ordered_frame_info",
                                "ordered_frame_info");
  if (frames.size() != num_frames)
    in.fail("/ordered_frame_info", "ordered_frame_info",
            fmt::format("lists {} frames, the sequence has {}", frames.size(), num_frames));
  const json& boxes = in.object(in.member(root, "", "ground_truth_bboxes_hwlxyza"),
                                "/ground_truth_bboxes_hwlxyza", "ground_truth_bboxes_hwlxyza");
  const json& scores =
      in.object(in.member(root, "", "bboxes_score"), "/bboxes_score", "bboxes_score");
  const auto radar_it = root.find("radar_point_cloud_info");

  SmurfDetections out;
  out.timestamps = relative_timestamps(in, root, num_frames);
  out.detections.resize(num_frames);
  std::set<std::string> seen;
  for (std::size_t k = 0; k < num_frames; ++k) {
    const std::string where = "/ordered_frame_info/" + std::to_string(k);
    if (!frames[k].is_string()) in.fail(where, "ordered_frame_info", "is not a string");
    const std::string frame = frames[k].get<std::string>();
    // The same name twice would give two frames the same detections.
    if (!seen.insert(frame).second)
      in.fail(where, "ordered_frame_info", fmt::format("frame '{}' is listed twice", frame));
    const auto b = boxes.find(frame);
    if (b == boxes.end()) continue;  // no detection in this frame
    const auto s = scores.find(frame);
    if (s == scores.end()) in.fail("/bboxes_score/" + frame, "bboxes_score", "is missing");
    out.detections[k] = frame_detections(in, *b, *s, frame);
    if (radar_it != root.end()) {
      const auto r = radar_it->find(frame);
      if (r != radar_it->end()) add_radar_summaries(in, *r, frame, out.detections[k]);
    }
  }
  return out;
}

SmurfDetections read_smurf_detection_file(const std::string& path, std::size_t num_frames) {
  return parse_smurf_detections(path, read_text_file(path), num_frames);
}

}  // namespace motbench
