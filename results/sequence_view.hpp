#pragma once
// The sequence viewer (`motbench show`): the evaluator's verdict on every object of a sequence
// (CLEAR's matching at alpha 0.5), and one self-contained HTML page that draws a bird's-eye
// view per frame — ground truth, detections, one or two trackers, radar points — with a frame
// slider, a timeline of errors and the verdicts listed per frame.

#include <cstdint>
#include <string>
#include <vector>

#include "core/data/sequence.hpp"
#include "core/eval/class_sequence_data.hpp"

namespace motbench {

// A ground-truth object is TruePositive, Missed or IdSwitch (matched, to another track than at
// its last match); a tracker box is TruePositive, FalsePositive or IdSwitch (the box matched in
// a switch). Ignored: what the protocol leaves out (DontCare, distractors, too occluded or
// truncated ground truth, forgiven tracker boxes, classes not evaluated).
enum class Verdict : std::uint8_t { TruePositive, Missed, FalsePositive, IdSwitch, Ignored };

// One tracker's verdicts in one frame, parallel to the frame's ground truth and tracker boxes.
struct FrameVerdicts {
  std::vector<Verdict> gt;
  std::vector<int> gt_matched_track;  // the matched tracker box's track id, or -1
  std::vector<Verdict> tracks;
};

// The verdicts of every frame, every class of the settings evaluated as the evaluator
// evaluates it (preprocess, then ClearMatcher at 0.5), so that per sequence and class the
// counts equal CLEAR's TP, FN, FP and IDSW.
std::vector<FrameVerdicts> clear_verdicts(const SequenceView& sequence,
                                          const EvalSettings& settings);

// One radar point in the tracking frame; `radial_velocity`: ego-motion compensated, m/s.
struct RadarPoint {
  double x = 0, y = 0, z = 0, radial_velocity = 0;
};

// The radar points of a View-of-Delft radar file (`radar/SEQ.json`: per frame number of
// "ordered_frame_info", "radar_point_cloud_info" {"position": N x 3, "velocity_r_compensated":
// N}). Throws InputError naming the file and JSON path; a frame count other than `num_frames`
// is an error.
PerFrame<RadarPoint> read_radar_points(const std::string& path, std::size_t num_frames);

struct ViewedTracker {
  std::string name;
  PerFrame<TrackedObject> tracks;
};

struct SequenceViewPage {
  std::string title;    // e.g. "kitti pointrcnn 0001"
  std::string command;  // the command line that wrote the page, shown in it
  const Sequence* sequence = nullptr;
  std::string source;                   // the detections drawn
  std::vector<ViewedTracker> trackers;  // one, or two side by side
  EvalSettings settings;                // classes drawn, and how they are evaluated
  PerFrame<RadarPoint> radar;           // empty: no radar points
};

// The HTML page: data embedded as compact JSON (centimetres, milliradians, integers), a small
// renderer drawing SVG; the same bytes for the same input. The page checks itself when opened
// with `#selftest=FRAME` (see sequence_view.cpp).
std::string sequence_view_html(const SequenceViewPage& page);

}  // namespace motbench
