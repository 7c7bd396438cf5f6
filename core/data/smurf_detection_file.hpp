#pragma once
// SmurfDetectionFile: the per-clip JSON of SMURF 4D-radar detections (4D_Radar_MOT format) on
// View-of-Delft — boxes under `ground_truth_bboxes_hwlxyza` (despite the name, detections),
// scores under `bboxes_score`, and what the radar saw inside each box (from `bbox_mask`).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/sequence.hpp"

namespace motbench {

struct SmurfDetections {
  std::vector<double> timestamps;  // seconds since the clip's first frame (`time_stamp_info`, µs)
  PerFrame<Detection> detections;  // per label frame: car, then pedestrian, then cyclist boxes
};

// Frame k is `ordered_frame_info[k]`; a box [h, w, l, x, y, z, yaw] is in the radar frame with
// z the centre and yaw counter-clockwise about +z (the tracking frame). Per detection the
// radar summary counts the points its `bbox_mask` row selects, with their mean
// `velocity_r_compensated` and mean `RCS` (mask rows: car, pedestrian, cyclist boxes
// concatenated). Throws InputError naming file, JSON path and field: not valid JSON (at its byte),
// a missing key, a frame count different from `num_frames`, an unknown class, a box without 7
// numbers or with a size <= 0, scores or mask rows that do not match the boxes.
SmurfDetections read_smurf_detection_file(const std::string& path, std::size_t num_frames);
SmurfDetections parse_smurf_detections(const std::string& path, std::string_view content,
                                       std::size_t num_frames);

}  // namespace motbench
