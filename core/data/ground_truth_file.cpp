#include "core/data/ground_truth_file.hpp"

#include <fmt/format.h>

#include "core/data/frame_order.hpp"
#include "core/data/track_id_check.hpp"
#include "core/io/input_error.hpp"

namespace motbench {

namespace {

[[noreturn]] void fail(const std::string& path, const KittiTrackingRow& r, const char* field,
                       const std::string& what) {
  throw InputError(path, std::to_string(r.line), field, what);
}

}  // namespace

std::optional<ImageBox> known_image_box(const ImageBox& b) {
  if (b.x1 == -1 && b.y1 == -1 && b.x2 == -1 && b.y2 == -1) return std::nullopt;
  return b;
}

ImageBox image_box_or_unknown(const std::optional<ImageBox>& box) {
  return box ? *box : ImageBox{-1, -1, -1, -1};
}

PerFrame<GroundTruthObject> ground_truth_from_rows(const std::string& path,
                                                   const std::vector<KittiTrackingRow>& rows,
                                                   std::size_t num_frames,
                                                   FileConvention convention) {
  PerFrame<GroundTruthObject> frames(num_frames);
  TrackIdCheck ids(path);
  long previous = -1;
  for (const KittiTrackingRow& r : rows) {
    if (auto problem = frame_order_problem(r.frame, previous, num_frames))
      fail(path, r, "frame", *problem);
    previous = r.frame;
    const auto category = parse_type(r.type, convention);
    if (!category)
      fail(path, r, "type",
           fmt::format("unknown class '{}' for the {} convention", r.type,
                       convention_name(convention)));
    if (r.track_id < 0 && *category != Category::DontCare)
      fail(path, r, "id",
           fmt::format("track id {} is negative on a '{}' object", r.track_id, r.type));
    ids.add(r, *category);
    GroundTruthObject o;
    o.track_id = r.track_id;
    o.category = *category;
    o.type = r.type;
    o.box = box_of(r, convention);
    o.image_box = known_image_box(r.image_box);
    o.truncation = r.truncation;
    o.occlusion = r.occlusion;
    o.alpha = r.alpha;
    o.score = r.score.value_or(1.0);
    frames[static_cast<std::size_t>(r.frame)].push_back(std::move(o));
  }
  ids.finish();
  return frames;
}

PerFrame<GroundTruthObject> read_ground_truth_file(const std::string& path, std::size_t num_frames,
                                                   FileConvention convention) {
  KittiTrackingReadOptions options;
  options.require_sorted_frames = true;
  options.allow_nonpositive_size = true;  // DontCare regions only
  return ground_truth_from_rows(path, read_kitti_tracking_file(path, options), num_frames,
                                convention);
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
