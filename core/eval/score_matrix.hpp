#pragma once
// SparseScoreMatrix, the gt x tracker scores of one frame every metric works on (only the
// nonzero cells: in a dense scene almost every pair is apart), ScoreMatrix, its dense form, and
// MinCostMatching, the matching TrackEval takes of it: scipy's linear_sum_assignment, ties
// included (TrackEval's numbers depend on which of several optimal matchings is chosen).
// core/assign's solver follows scipy's algorithm step for step, so the evaluator uses it.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/assign/linear_assignment.hpp"

namespace motbench {

// Row-major so that a frame's gt x tracker matrix is laid out as scipy sees it.
using ScoreMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct ScoreEntry {
  int row = 0, col = 0;
  double value = 0;
};

// rows x cols scores of which only the nonzero cells are stored, by row, then column.
class SparseScoreMatrix {
 public:
  void reset(int rows, int cols) {
    rows_ = rows, cols_ = cols;
    entries_.clear();
  }
  // Cells must come by row, then column; a zero value is not stored.
  void push(int row, int col, double value) {
    if (value != 0) entries_.push_back({row, col, value});
  }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  const std::vector<ScoreEntry>& entries() const { return entries_; }
  // The value of a cell, 0 when not stored (a binary search).
  double at(int row, int col) const;

  ScoreMatrix to_dense() const;
  static SparseScoreMatrix from_dense(const ScoreMatrix& dense);

 private:
  int rows_ = 0, cols_ = 0;
  std::vector<ScoreEntry> entries_;
};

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

  // The same pairs from the nonzero cells alone, which must all be negative (negated scores),
  // at a cost linear in the cells for the usual frame. The optimum's total is the sum of those
  // of the connected groups of cells, so each group is solved on its own. That is the dense
  // solve's answer whenever each group's optimum is unique; where a group has a second optimal
  // matching (equal total to 1e-9, ties of TrackEval's own rules) which of them scipy takes
  // depends on the whole matrix, so the frame is solved densely as before.
  const std::vector<AssignedPair>& solve_nonzero(const SparseScoreMatrix& cost);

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
  // solve_nonzero(SparseScoreMatrix)'s buffers.
  std::vector<int> parent_, group_of_entry_, line_start_, order_, group_rows_, group_cols_;
  std::vector<int> local_row_, local_col_, group_row_to_col_;
  std::vector<double> group_cost_;
  std::vector<AssignedPair> group_pairs_;
  ScoreMatrix dense_;

  bool solve_groups(const SparseScoreMatrix& cost);
  bool solve_group(const SparseScoreMatrix& cost, std::size_t begin, std::size_t end);
  double solve_group_matrix(int rows, int cols);
};

}  // namespace motbench
