#include "core/eval/score_matrix.hpp"

#include <algorithm>

namespace motbench {

std::vector<AssignedPair> nonzero_cells_of(const ScoreMatrix& m) {
  std::vector<AssignedPair> cells;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (m(i, j) != 0) cells.push_back({static_cast<int>(i), static_cast<int>(j)});
  return cells;
}

namespace {

// Smaller matrices are solved whole: cheaper than the sparse solve and its uniqueness test
// (measured on KITTI's frames and on the 80-object dense scene, README "Dense scenes").
constexpr Eigen::Index kSparseFromCells = 1024;

}  // namespace

const std::vector<AssignedPair>& MinCostMatching::solve_nonzero(const ScoreMatrix& cost) {
  scanned_ = nonzero_cells_of(cost);
  return solve_nonzero(cost, scanned_);
}

const std::vector<AssignedPair>& MinCostMatching::solve_nonzero(
    const ScoreMatrix& cost, std::span<const AssignedPair> candidates) {
  pairs_.clear();
  negative_cells_.clear();
  column_taken_.assign(static_cast<std::size_t>(cost.cols()), 0);
  bool one_per_line = true, positive = false;
  double largest = 1;
  int row = -1;
  for (const AssignedPair& cell : candidates) {
    const double c = cost(cell.row, cell.col);
    if (c == 0) continue;
    positive = positive || c > 0;
    largest = std::max(largest, -c);
    negative_cells_.push_back({cell.row, cell.col, c});
    char& taken = column_taken_[static_cast<std::size_t>(cell.col)];
    if (c > 0 || cell.row == row || taken) one_per_line = false;
    taken = 1, row = cell.row;
    pairs_.push_back(cell);
  }
  if (one_per_line) return pairs_;
  // The cells compete: solved over the cells alone when that is exact, else the whole matrix,
  // and the nonzero pairs of the optimum.
  if (positive || cost.size() < kSparseFromCells || !solve_over_cells(cost, largest)) {
    ++dense_solves_;
    solve(cost);
    std::erase_if(pairs_, [&](const AssignedPair& m) { return cost(m.row, m.col) == 0; });
  }
  return pairs_;
}

bool MinCostMatching::solve_over_cells(const ScoreMatrix& cost, double largest) {
  const Eigen::Index rows = cost.rows(), cols = cost.cols();
  // The dense solve's rounding: about one unit in the last place of the largest cost per
  // step of its augmenting paths, at most rows + cols steps; the margin is 10^4 times that.
  const double margin = 1e-12 * largest * static_cast<double>(rows + cols);
  if (!solve_gated_assignment_if_unique(negative_cells_, static_cast<int>(rows),
                                        static_cast<int>(cols), 0.0, margin, row_to_col_,
                                        workspace_))
    return false;
  pairs_.clear();
  for (int r = 0; r < static_cast<int>(rows); ++r)
    if (row_to_col_[static_cast<std::size_t>(r)] >= 0)
      pairs_.push_back({r, row_to_col_[static_cast<std::size_t>(r)]});
  return true;
}

}  // namespace motbench
