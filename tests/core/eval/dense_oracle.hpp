#pragma once
// The evaluator as it was before its similarities and matchings became sparse: every frame's
// full gt x tracker matrix, every metric matching on it. Kept as the oracle of the sparse
// evaluator (dense_equivalence_test.cpp), which must give the same numbers to 1e-12.

#include <vector>

#include "core/eval/class_sequence_data.hpp"
#include "core/eval/clear.hpp"
#include "core/eval/hota.hpp"
#include "core/eval/identity.hpp"

namespace motbench::dense_oracle {

struct DenseSequenceData {
  std::vector<std::vector<int>> gt_ids, tracker_ids;
  std::vector<ScoreMatrix> similarity;  // every pair, zeros included
  int num_gt_ids = 0, num_tracker_ids = 0;
  long num_gt_dets = 0, num_tracker_dets = 0;

  std::size_t num_frames() const { return gt_ids.size(); }
};

DenseSequenceData preprocess(const SequenceView& sequence, Category cls,
                             const EvalSettings& settings);
Hota evaluate_hota(const DenseSequenceData& data);
Clear evaluate_clear(const DenseSequenceData& data, double threshold = 0.5);
Identity evaluate_identity(const DenseSequenceData& data, double threshold = 0.5);

}  // namespace motbench::dense_oracle
