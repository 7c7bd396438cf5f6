#pragma once
// Samota: AB3DMOT's KITTI 3D MOT metrics for one class — sAMOTA, AMOTA, AMOTP over its recall
// points and its CLEAR values at the best-MOTA score threshold — exactly as its
// scripts/KITTI/evaluate.py (xinshuoweng/AB3DMOT, commit 61f3bd7) computes them, oddities
// included (README.md, "AB3DMOT's sAMOTA").
//
// Unlike the TrackEval metrics, a sequence's counts cannot be summed: evaluate.py picks its score
// thresholds from the matched scores of *all* sequences, then evaluates every sequence again at
// each threshold, each pass changing what the next one sees (a tracker box once matched is never
// forgiven again; a track's mean score is re-averaged in place). So "evaluating a sequence" keeps
// what every pass reads (SamotaSequence: the kept boxes, their flags and the admissible pairs),
// and "combining" runs the passes over the kept sequences in order. A per-sequence value's
// summary is evaluate.py run on that sequence alone.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/data/category.hpp"
#include "core/eval/class_sequence_data.hpp"
#include "core/eval/metric_field.hpp"
#include "core/eval/samota_settings.hpp"

namespace motbench {

// A gt-tracker pair whose overlap passes min_overlap; rows are frame-local indices.
struct SamotaPair {
  int gt = 0, tracker = 0;
  double cost = 0;  // 1 - IoU, as evaluate.py's cost matrix holds it
};

// One sequence of one class as evaluate.py loads it. Flat arrays, one range per frame.
struct SamotaSequence {
  std::size_t num_frames = 0;         // evaluate.py's count: the sequence's frames + 1
  std::vector<int> gt_begin;          // frame f's gt rows: [gt_begin[f], gt_begin[f + 1])
  std::vector<char> gt_ignored;       // occluded, truncated or a distractor class
  std::vector<int> trajectory_begin;  // trajectory t's gt rows, in frame order:
  std::vector<int> trajectory_rows;   // trajectory_rows[trajectory_begin[t] …]
  std::vector<int> tracker_begin;
  std::vector<int> tracker_track;        // per tracker row: its track (0 …, order of appearance)
  std::vector<double> tracker_score;     // as written
  std::vector<char> tracker_forgivable;  // distractor, too small or in a DontCare region
  std::vector<int> pair_begin;           // frame f's pairs
  std::vector<SamotaPair> pairs;
  int num_trajectories = 0, num_tracks = 0;
};

// evaluate.py's values at one score threshold (compute3rdPartyMetrics). Fractions; counts
// are whole numbers.
struct SamotaValues {
  double threshold = 0, recall_point = 0;  // the row's threshold and recall (best: recall 1)
  double smota = 0, mota = 0, motp = 0, moda = 0, modp = 0, motal = 0;
  double recall = 0, precision = 0, f1 = 0, far = 0, mt = 0, pt = 0, ml = 0;
  long tp = 0, fp = 0, fn = 0, itp = 0, ifn = 0, id_switches = 0, fragments = 0;
  long n_gt = 0, n_igt = 0, n_tr = 0, n_itr = 0, n_gt_trajectories = 0, n_tr_trajectories = 0;
};

struct SamotaSummary {
  double samota = 0, amota = 0, amotp = 0;  // sums over the recall rows / 40
  SamotaValues best;                        // at the threshold of the best MOTA
  std::vector<SamotaValues> per_recall;     // one row per threshold getThresholds returned
};

struct Samota {
  std::vector<SamotaSequence> sequences;  // what the passes read, in combination order
  SamotaSummary summary;
};

// The values of one threshold (a recall row, or the best threshold), with evaluate.py's names.
std::span<const FieldOf<SamotaValues>> samota_value_fields();
// The summary fields: sAMOTA, AMOTA, AMOTP and the best-threshold values shown in tables.
MetricTable<Samota> samota_table();

// One class of one sequence: what the passes read, kept without running them (its summary is
// empty; combine_samota of it alone is evaluate_samota). Evaluation keeps only this: the passes
// are run once, over what is combined, not once more per sequence.
Samota keep_samota(const SequenceView& sequence, Category cls, const SamotaSettings& settings);
// One class of one sequence kept and evaluated alone.
Samota evaluate_samota(const SequenceView& sequence, Category cls, const SamotaSettings& settings);
// Over sequences, in the order given: the passes of evaluate.py over all their sequences.
Samota combine_samota(std::span<const Samota> parts);
// Class average: sAMOTA, AMOTA, AMOTP and the best-threshold values averaged over classes (no
// sequences kept, no recall rows: evaluate.py reports classes separately).
Samota average_samota(std::span<const Samota> classes);

}  // namespace motbench
