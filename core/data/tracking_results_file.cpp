#include "core/data/tracking_results_file.hpp"

#include <fmt/format.h>

#include "core/data/frame_order.hpp"
#include "core/data/ground_truth_file.hpp"
#include "core/data/track_id_check.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"

namespace motbench {

std::string format_tracking_results(const PerFrame<TrackedObject>& frames,
                                    FileConvention convention, NumberFormat format) {
  std::string out;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (const TrackedObject& o : frames[f]) {
      KittiTrackingRow r;
      r.frame = static_cast<int>(f);
      r.track_id = o.track_id;
      r.type = std::string(type_name(o.category, convention));
      r.alpha = o.alpha;
      r.image_box = image_box_or_unknown(o.image_box);
      set_box(r, o.box, convention);
      r.score = o.score;
      out += format_kitti_tracking_row(r, format);
    }
  }
  return out;
}

void write_tracking_results_file(const std::string& path, const PerFrame<TrackedObject>& frames,
                                 FileConvention convention) {
  write_file_atomically(path, format_tracking_results(frames, convention));
}

namespace {

// Every row of a results file, checked, with its category and box in the tracking frame.
template <class Visit>
void visit_results_rows(const std::string& path, std::string_view content, std::size_t num_frames,
                        FileConvention convention, Visit visit) {
  KittiTrackingReadOptions options;
  options.require_score = true;
  options.require_sorted_frames = true;
  const std::vector<KittiTrackingRow> rows = parse_kitti_tracking(path, content, options);
  long previous = -1;
  for (const KittiTrackingRow& r : rows) {
    const std::string line = std::to_string(r.line);
    if (auto problem = frame_order_problem(r.frame, previous, num_frames))
      throw InputError(path, line, "frame", *problem);
    previous = r.frame;
    const auto category = parse_type(r.type, convention);
    if (!category)
      throw InputError(path, line, "type",
                       fmt::format("unknown class '{}' for the {} convention", r.type,
                                   convention_name(convention)));
    visit(r, *category, box_of(r, convention));
  }
}

// The fields a Detection and a TrackedObject share, from one checked row.
template <class Object>
Object object_of(const KittiTrackingRow& r, Category category, const Box& box) {
  Object o;
  o.category = category;
  o.box = box;
  o.score = *r.score;
  o.image_box = known_image_box(r.image_box);
  o.alpha = r.alpha;
  return o;
}

}  // namespace

PerFrame<Detection> parse_tracking_results_as_detections(const std::string& path,
                                                         std::string_view content,
                                                         std::size_t num_frames,
                                                         FileConvention convention) {
  PerFrame<Detection> frames(num_frames);
  visit_results_rows(
      path, content, num_frames, convention,
      [&](const KittiTrackingRow& r, Category category, const Box& box) {
        frames[static_cast<std::size_t>(r.frame)].push_back(object_of<Detection>(r, category, box));
      });
  return frames;
}

PerFrame<TrackedObject> read_tracking_results(const std::string& path, std::size_t num_frames,
                                              FileConvention convention) {
  PerFrame<TrackedObject> frames(num_frames);
  TrackIdCheck ids(path);
  visit_results_rows(path, read_text_file(path), num_frames, convention,
                     [&](const KittiTrackingRow& r, Category category, const Box& box) {
                       if (r.track_id < 0)
                         throw InputError(path, std::to_string(r.line), "id",
                                          "a track id must be 0 or more");
                       ids.add(r, category);
                       TrackedObject o = object_of<TrackedObject>(r, category, box);
                       o.track_id = r.track_id;
                       frames[static_cast<std::size_t>(r.frame)].push_back(o);
                     });
  ids.finish();
  return frames;
}

PerFrame<Detection> read_tracking_results_as_detections(const std::string& path,
                                                        std::size_t num_frames,
                                                        FileConvention convention) {
  return parse_tracking_results_as_detections(path, read_text_file(path), num_frames, convention);
}

}  // namespace motbench
