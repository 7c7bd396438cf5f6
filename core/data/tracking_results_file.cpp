#include "core/data/tracking_results_file.hpp"

#include <fmt/format.h>

#include "core/data/ground_truth_file.hpp"
#include "core/data/kitti_object_file.hpp"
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

// Results files: the score column, frames in order inside the sequence; tracks also follow the
// track-id rules, detections have no ids to check and may carry radar columns.
KittiObjectRules results_rules(std::size_t num_frames, FileConvention convention, bool tracks) {
  KittiObjectRules rules;
  rules.convention = convention;
  rules.num_frames = num_frames;
  rules.ascending_frames = true;
  rules.require_score = true;
  rules.allow_nonpositive_size = false;
  rules.ids_nonnegative = tracks;
  rules.check_ids = tracks;
  rules.radar_columns = !tracks;
  return rules;
}

}  // namespace

PerFrame<Detection> parse_tracking_results_as_detections(const std::string& path,
                                                         std::string_view content,
                                                         std::size_t num_frames,
                                                         FileConvention convention) {
  return read_kitti_objects<Detection>(path, results_rules(num_frames, convention, false),
                                       tracking_frame_object<Detection>(convention), content);
}

PerFrame<TrackedObject> read_tracking_results(const std::string& path, std::size_t num_frames,
                                              FileConvention convention) {
  return read_kitti_objects<TrackedObject>(path, results_rules(num_frames, convention, true),
                                           tracking_frame_object<TrackedObject>(convention));
}

PerFrame<Detection> read_tracking_results_as_detections(const std::string& path,
                                                        std::size_t num_frames,
                                                        FileConvention convention) {
  return parse_tracking_results_as_detections(path, read_text_file(path), num_frames, convention);
}

}  // namespace motbench
