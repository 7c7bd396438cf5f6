#include "core/data/kitti_tracking_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <span>

#include "core/geometry/frames.hpp"
#include "core/io/text_file.hpp"
#include "core/io/text_table.hpp"

namespace motbench {

namespace {

bool is_dontcare(std::string_view type) {
  return parse_category(type) == Category::DontCare;
}

constexpr std::string_view kColumns[] = {"frame",
                                         "id",
                                         "type",
                                         "truncated",
                                         "occluded",
                                         "alpha",
                                         "x1",
                                         "y1",
                                         "x2",
                                         "y2",
                                         "h",
                                         "w",
                                         "l",
                                         "x",
                                         "y",
                                         "z",
                                         "rotation_y",
                                         "score",
                                         "radar_points",
                                         "radial_velocity",
                                         "rcs",
                                         "relative_radial_velocity"};

// Columns 19-21 (22) of a detections row, checked. A box may hold no point (SMURF's often do):
// then it carries no Doppler, whatever its other columns say.
RadarSummary radar_columns(const TextTable& t) {
  RadarSummary r;
  const long points = t.integer(18, "radar_points");
  if (points < 0 || points > INT_MAX) t.fail("radar_points", "must be a count (0 or more)");
  r.num_points = static_cast<int>(points);
  r.mean_radial_velocity = t.number(19, "radial_velocity");
  r.mean_rcs = t.number(20, "rcs");
  if (t.columns() == 22) r.mean_relative_radial_velocity = t.number(21, "relative_radial_velocity");
  return r;
}

int to_int(const TextTable& t, std::size_t col, std::string_view name) {
  const long v = t.integer(col, name);
  if (v < INT_MIN || v > INT_MAX) t.fail(name, "out of range");
  return static_cast<int>(v);
}

}  // namespace

std::span<const TypeMapping> type_mapping(FileConvention convention) {
  return convention == FileConvention::KittiCamera ? kitti_type_mapping() : vod_type_mapping();
}

std::optional<Category> parse_type(std::string_view type, FileConvention convention) {
  return map_type(type_mapping(convention), type);
}

std::string_view type_name(Category category, FileConvention convention) {
  return convention == FileConvention::KittiCamera ? kitti_type_name(category)
                                                   : category_name(category);
}

std::string_view convention_name(FileConvention convention) {
  return convention == FileConvention::KittiCamera ? "kitti-camera" : "vod-radar";
}

namespace {

// Reads and checks each row of `t`, handing it to `row` (which may move from it).
template <class Row>
void for_each_row(TextTable& t, const KittiTrackingReadOptions& options, Row&& row) {
  int last_frame = -1;
  while (t.next()) {
    t.expect_columns(options.require_score ? 18 : 17, options.allow_radar ? 22 : 18, kColumns);
    if (t.columns() == 19 || t.columns() == 20)
      t.fail("column 19",
             "unexpected extra column (a detections row may end with three or four radar "
             "columns: points, radial velocity, RCS, relative radial velocity)");
    KittiTrackingRow r;
    r.line = t.line_number();
    r.frame = to_int(t, 0, "frame");
    if (r.frame < 0) t.fail("frame", "is negative");
    if (options.require_sorted_frames && r.frame < last_frame)
      t.fail("frame", fmt::format("frame {} comes after frame {} (frames out of order)", r.frame,
                                  last_frame));
    last_frame = std::max(last_frame, r.frame);
    r.track_id = to_int(t, 1, "id");
    r.type = std::string(t.text(2));
    r.truncation = t.number(3, "truncated");
    r.occlusion = to_int(t, 4, "occluded");
    double v[12];  // alpha, x1 y1 x2 y2, h w l x y z rotation_y
    t.numbers(5, v, std::span(kColumns).subspan(5, 12));
    r.alpha = v[0];
    r.image_box = ImageBox{v[1], v[2], v[3], v[4]};
    r.h = v[5], r.w = v[6], r.l = v[7], r.x = v[8], r.y = v[9], r.z = v[10], r.rot = v[11];
    if (t.columns() >= 18) r.score = t.number(17, "score");
    if (t.columns() >= 21) r.radar = radar_columns(t);
    const bool positive_size = r.h > 0 && r.w > 0 && r.l > 0;
    if (!positive_size && !(options.allow_nonpositive_size && is_dontcare(r.type))) {
      if (!(r.h > 0)) t.fail("h", "box height is not positive");
      if (!(r.w > 0)) t.fail("w", "box width is not positive");
      if (!(r.l > 0)) t.fail("l", "box length is not positive");
    }
    row(r);
  }
}

}  // namespace

std::vector<KittiTrackingRow> parse_kitti_tracking(const std::string& path,
                                                   std::string_view content,
                                                   const KittiTrackingReadOptions& options) {
  std::vector<KittiTrackingRow> rows;
  // One row per line: reserving up front spares the moves of a growing vector.
  rows.reserve(static_cast<std::size_t>(std::count(content.begin(), content.end(), '\n')) + 1);
  TextTable t(path, content, ' ');
  for_each_row(t, options, [&](KittiTrackingRow& r) { rows.push_back(std::move(r)); });
  return rows;
}

void read_each_kitti_tracking_row(const std::string& path, const KittiTrackingReadOptions& options,
                                  const std::function<void(const KittiTrackingRow&)>& row) {
  TextTable t = TextTable::from_file(path, ' ');
  for_each_row(t, options, row);
}

void parse_each_kitti_tracking_row(const std::string& path, std::string_view content,
                                   const KittiTrackingReadOptions& options,
                                   const std::function<void(const KittiTrackingRow&)>& row) {
  TextTable t(path, content, ' ');
  for_each_row(t, options, row);
}

std::vector<KittiTrackingRow> read_kitti_tracking_file(const std::string& path,
                                                       const KittiTrackingReadOptions& options) {
  const std::string content = read_text_file(path);
  return parse_kitti_tracking(path, content, options);
}

namespace {

// The radar columns (the point covariance has none: it is not written).
std::string format_radar(const RadarSummary& r, fmt::string_view number) {
  const auto num = [&](double v) { return fmt::vformat(number, fmt::make_format_args(v)); };
  std::string s =
      fmt::format(" {} {} {}", r.num_points, num(r.mean_radial_velocity), num(r.mean_rcs));
  if (r.mean_relative_radial_velocity) s += " " + num(*r.mean_relative_radial_velocity);
  return s;
}

}  // namespace

std::string format_kitti_tracking_row(const KittiTrackingRow& r, NumberFormat format) {
  if (format == NumberFormat::Shortest) {
    std::string s =
        fmt::format("{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}", r.frame, r.track_id,
                    r.type, r.truncation, r.occlusion, r.alpha, r.image_box.x1, r.image_box.y1,
                    r.image_box.x2, r.image_box.y2, r.h, r.w, r.l, r.x, r.y, r.z, r.rot);
    if (r.score) s += fmt::format(" {}", *r.score);
    if (r.score && r.radar) s += format_radar(*r.radar, "{}");
    s += '\n';
    return s;
  }
  std::string s = fmt::format(
      "{} {} {} {:g} {} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} "
      "{:.6f} {:.6f}",
      r.frame, r.track_id, r.type, r.truncation, r.occlusion, r.alpha, r.image_box.x1,
      r.image_box.y1, r.image_box.x2, r.image_box.y2, r.h, r.w, r.l, r.x, r.y, r.z, r.rot);
  if (r.score) s += fmt::format(" {:.6f}", *r.score);
  if (r.score && r.radar) s += format_radar(*r.radar, "{:.6f}");
  s += '\n';
  return s;
}

Box box_of(const KittiTrackingRow& r, FileConvention convention) {
  if (convention == FileConvention::KittiCamera)
    return from_kitti_camera(KittiCameraBox{r.h, r.w, r.l, r.x, r.y, r.z, r.rot});
  return from_vod_label(VodLabelBox{r.h, r.w, r.l, r.x, r.y, r.z, r.rot});
}

void set_box(KittiTrackingRow& r, const Box& b, FileConvention convention) {
  if (convention == FileConvention::KittiCamera) {
    const KittiCameraBox k = to_kitti_camera(b);
    r.h = k.h, r.w = k.w, r.l = k.l, r.x = k.x, r.y = k.y, r.z = k.z, r.rot = k.rotation_y;
  } else {
    const VodLabelBox v = to_vod_label(b);
    r.h = v.h, r.w = v.w, r.l = v.l, r.x = v.x, r.y = v.y, r.z = v.z, r.rot = v.rot;
  }
}

}  // namespace motbench
