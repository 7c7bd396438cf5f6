#pragma once
// TrackingResultsFile: a tracker's output in KITTI tracking format (18 columns, score last) in
// the dataset's own convention, and the same files read back as a detection source, so any
// tracker's output can be fed into another.

#include <cstddef>
#include <string>
#include <string_view>

#include "core/data/kitti_tracking_file.hpp"
#include "core/data/sequence.hpp"

namespace motbench {

// One row per tracked object, frame by frame: type in the convention's spelling, truncation 0,
// occlusion 0, the object's alpha, its 2D box carried from the matched detection (or -1 -1 -1
// -1), the 3D box in the convention, score last.
std::string format_tracking_results(const PerFrame<TrackedObject>& frames,
                                    FileConvention convention,
                                    NumberFormat format = NumberFormat::Fixed6);
void write_tracking_results_file(const std::string& path, const PerFrame<TrackedObject>& frames,
                                 FileConvention convention);

// A results (or detections) file in KITTI tracking format as detections per frame; the track
// id is dropped, an image box of -1 is "unknown", columns 19-21 (22), when present, are the
// detection's radar summary (KittiTrackingRow::radar). Throws InputError naming file, line and
// field: not 18, 21 or 22 columns, bad numbers, size <= 0, a radar point count below 1, unknown
// class, frames out of order or beyond `num_frames`. A tracker's results file read back as tracked
// objects, with the same checks, and also: a track id below 0 is an error (but on DontCare rows),
// and ids follow the track-id rule (core/data/kitti_object_file.hpp states every rule).
PerFrame<TrackedObject> read_tracking_results(const std::string& path, std::size_t num_frames,
                                              FileConvention convention);

PerFrame<Detection> read_tracking_results_as_detections(const std::string& path,
                                                        std::size_t num_frames,
                                                        FileConvention convention);
PerFrame<Detection> parse_tracking_results_as_detections(const std::string& path,
                                                         std::string_view content,
                                                         std::size_t num_frames,
                                                         FileConvention convention);

}  // namespace motbench
