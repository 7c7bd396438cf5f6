#pragma once
// ClassSequenceData: one class of one sequence after the protocol's preprocessing, what every
// metric reads (TrackEval's per-class `data`): per frame the kept ground-truth and tracker ids,
// relabelled 0 … n-1 in ascending order of the original ids, and their similarities.

#include <algorithm>
#include <span>
#include <string_view>
#include <vector>

#include "core/data/sequence.hpp"
#include "core/eval/protocol.hpp"
#include "core/eval/score_matrix.hpp"

namespace motbench {

struct ClassSequenceData {
  std::vector<std::vector<int>> gt_ids, tracker_ids;  // one entry per frame
  // Frame t's gt x tracker similarities are its cells that are not 0, by row then column, and
  // their values; the others are 0. Only these are stored: the pairs a metric can match, far
  // fewer than a dense scene's cells (its dense matrices were most of the evaluation's memory
  // traffic). All frames' in one array.
  std::vector<AssignedPair> nonzero_cells;
  std::vector<double> nonzero_values;    // one per cell
  std::vector<std::size_t> nonzero_end;  // frame t's cells end here (start: frame t - 1's end)
  int num_gt_ids = 0, num_tracker_ids = 0;
  long num_gt_dets = 0, num_tracker_dets = 0;

  std::size_t num_frames() const { return gt_ids.size(); }
  std::size_t nonzero_begin(std::size_t t) const { return t == 0 ? 0 : nonzero_end[t - 1]; }
  std::span<const AssignedPair> nonzero(std::size_t t) const {
    return std::span(nonzero_cells).subspan(nonzero_begin(t), nonzero_end[t] - nonzero_begin(t));
  }
  std::span<const double> nonzero_value(std::size_t t) const {
    return std::span(nonzero_values).subspan(nonzero_begin(t), nonzero_end[t] - nonzero_begin(t));
  }
  // The similarity of frame t's cell (row, col): its value when listed, else 0 (a search of the
  // frame's cells, which are ordered).
  double similarity_at(std::size_t t, int row, int col) const;
  // Frame t's whole gt x tracker matrix into `out` (reused by the metrics that read every cell
  // or need its layout, such as HOTA's row and column sums).
  void similarity(std::size_t t, ScoreMatrix& out) const;
  // Appends the next frame's matrix as its nonzero cells (hand-made data, tests).
  void push_frame(const ScoreMatrix& sim);
};

// One sequence's inputs for the evaluator, without copies: per frame the ground truth and the
// tracker output in the tracking frame. A frame missing on one side (shorter vector) is empty.
struct SequenceView {
  std::string_view name;
  std::span<const std::vector<GroundTruthObject>> ground_truth;
  std::span<const std::vector<TrackedObject>> tracks;

  std::size_t num_frames() const { return std::max(ground_truth.size(), tracks.size()); }
};

// Where the objects preprocess kept came from: per frame, for each entry of gt_ids /
// tracker_ids, its index in the sequence's frame (SequenceView::ground_truth[t] / tracks[t]),
// so that a verdict on a kept object can be drawn on the object itself.
struct KeptObjects {
  std::vector<std::vector<int>> gt, tracker;
};

// Applies the protocol's rules for class `cls` (TrackEval's get_preprocessed_seq_data): keeps
// the class and its distractors, matches them to the class's tracker boxes on the similarity
// (>= 0.5), removes tracker boxes matched to distractors or to too occluded / truncated ground
// truth, removes unmatched tracker boxes that are too small or in a DontCare region, then keeps
// only the class's own visible ground truth. Objects with a negative track id are not
// evaluated (DontCare regions excepted). A tracker object without an image box is never "too
// small" nor "in a DontCare image region". Throws InputError (naming the sequence and frame)
// when an id occurs twice in one frame after preprocessing.
// With `kept`, also records where each kept object came from.
ClassSequenceData preprocess(const SequenceView& sequence, Category cls,
                             const EvalSettings& settings, KeptObjects* kept = nullptr);

}  // namespace motbench
