#pragma once
// Clear: TrackEval's CLEAR MOT metrics for one class (MOTA, MOTP, IDSW, Frag, MT/PT/ML, ...) for
// one sequence, and combined over sequences or classes as TrackEval combines them.

#include <cstddef>
#include <span>
#include <vector>

#include "core/eval/class_sequence_data.hpp"
#include "core/eval/metric_field.hpp"

namespace motbench {

struct Clear {
  // Counts (summed when combining).
  double tp = 0, fn = 0, fp = 0, idsw = 0, mt = 0, pt = 0, ml = 0, frag = 0, frames = 0;
  double motp_sum = 0;
  // Scores.
  double mota = 0, motp = 0, moda = 0, recall = 0, precision = 0, mtr = 0, ptr = 0, mlr = 0;
  double smota = 0, f1 = 0, fp_per_frame = 0, motal = 0;
};

// One pair CLEAR matched in a frame: row and column of the frame's gt_ids / tracker_ids (and
// similarity matrix); `id_switch` when the gt id's last match, in any earlier frame, was
// another tracker id.
struct ClearMatch {
  int gt = 0, tracker = 0;
  double similarity = 0;
  bool id_switch = false;
};

// CLEAR's matching, frame by frame (frames visited in order 0, 1, ...): the one evaluate_clear
// counts and the sequence viewer shows, so a verdict drawn is the verdict counted. It keeps
// the tracker id each gt id had last (for IDSW) and in the previous matched frame (matching
// favours continuing it); a frame without gt or without tracker boxes matches nothing and
// leaves that memory untouched, as TrackEval skips such frames.
class ClearMatcher {
 public:
  ClearMatcher(const ClassSequenceData& data, double threshold);
  const std::vector<ClearMatch>& match(std::size_t frame);

 private:
  const ClassSequenceData& data_;
  double threshold_;
  std::vector<int> last_tracker_, previous_frame_tracker_;
  MinCostMatching solver_;
  ScoreMatrix sim_, cost_;  // the frame's, reused (sim_: a threshold of 0 reads every cell)
  std::vector<double> cell_costs_, pair_costs_;  // of the nonzero cells; of the matched pairs
  std::vector<ClearMatch> matches_;
};

// `threshold`: the similarity a pair needs to count as a match (TrackEval: 0.5).
Clear evaluate_clear(const ClassSequenceData& data, double threshold = 0.5);
Clear combine_clear(std::span<const Clear> parts);
// Class average: scores averaged over classes, counts summed.
Clear average_clear(std::span<const Clear> classes);
// Its fields, with TrackEval's names, in the order of its output.
MetricTable<Clear> clear_table();

}  // namespace motbench
