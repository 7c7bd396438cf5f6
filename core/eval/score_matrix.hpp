#pragma once
// ScoreMatrix, the gt x tracker matrix of one frame every metric works on, and MinCostMatching,
// the matching TrackEval takes of it: scipy's linear_sum_assignment, ties included (TrackEval's
// numbers depend on which of several optimal matchings is chosen). core/assign's solver follows
// scipy's algorithm step for step, so the evaluator uses it.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/assign/linear_assignment.hpp"

namespace motbench {

// Row-major so that a frame's gt x tracker matrix is laid out as scipy sees it.
using ScoreMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct AssignedPair {
  int row = 0;
  int col = 0;
};

// Reusable: keeps its buffers between calls, so one matching per frame does not allocate once
// warm.
class MinCostMatching {
 public:
  // The pairs of a minimum-cost assignment whose cost is not zero, by row: all the metrics
  // count. Costs must be finite. When no cost is positive and each row and each column holds
  // at most one negative cost (most frames: every object overlaps one box at most), every
  // optimal assignment takes exactly those cells, so they are the answer without a solve.
  const std::vector<AssignedPair>& solve_nonzero(const ScoreMatrix& cost);

  // Minimises the total cost over min(rows, cols) pairs, listed by row. Costs must be finite.
  const std::vector<AssignedPair>& solve(const ScoreMatrix& cost) {
    pairs_.clear();
    const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
    solve_linear_assignment(
        std::span<const double>(cost.data(), static_cast<std::size_t>(cost.size())), rows, cols,
        row_to_col_, workspace_);
    for (int r = 0; r < rows; ++r)
      if (row_to_col_[static_cast<std::size_t>(r)] >= 0)
        pairs_.push_back({r, row_to_col_[static_cast<std::size_t>(r)]});
    return pairs_;
  }

 private:
  AssignmentWorkspace workspace_;
  std::vector<int> row_to_col_;
  std::vector<AssignedPair> pairs_;
  std::vector<char> column_taken_;
};

}  // namespace motbench
