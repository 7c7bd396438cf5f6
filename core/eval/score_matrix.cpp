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
  scanned_costs_.resize(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k)
    scanned_costs_[k] = cost(candidates[k].row, candidates[k].col);
  return solve_candidates(static_cast<int>(cost.rows()), static_cast<int>(cost.cols()), candidates,
                          scanned_costs_, &cost, 0.0);
}

const std::vector<AssignedPair>& MinCostMatching::solve_cells(int rows, int cols,
                                                              std::span<const AssignedPair> cells,
                                                              std::span<const double> costs,
                                                              double background) {
  return solve_candidates(rows, cols, cells, costs, nullptr, background);
}

const std::vector<AssignedPair>& MinCostMatching::solve_candidates(
    int rows, int cols, std::span<const AssignedPair> cells, std::span<const double> costs,
    const ScoreMatrix* dense, double background) {
  pairs_.clear();
  negative_cells_.clear();
  column_taken_.assign(static_cast<std::size_t>(cols), 0);
  bool one_per_line = true, positive = false;
  double largest = 1;
  int row = -1;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const AssignedPair& cell = cells[k];
    const double c = costs[k];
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
  const Eigen::Index size = static_cast<Eigen::Index>(rows) * cols;
  if (!positive && size >= kSparseFromCells && solve_over_cells(rows, cols, largest)) return pairs_;
  if (!dense) {
    dense_.setConstant(rows, cols, background);
    for (std::size_t k = 0; k < cells.size(); ++k) dense_(cells[k].row, cells[k].col) = costs[k];
    dense = &dense_;
  }
  ++dense_solves_;
  solve(*dense);
  std::erase_if(pairs_, [&](const AssignedPair& m) { return (*dense)(m.row, m.col) == 0; });
  return pairs_;
}

bool MinCostMatching::solve_over_cells(int rows, int cols, double largest) {
  // The dense solve's rounding: about one unit in the last place of the largest cost per
  // step of its augmenting paths, at most rows + cols steps; the margin is 10^4 times that.
  const double margin = 1e-12 * largest * static_cast<double>(rows + cols);
  if (!solve_gated_assignment_if_unique(negative_cells_, rows, cols, 0.0, margin, row_to_col_,
                                        workspace_))
    return false;
  pairs_.clear();
  for (int r = 0; r < rows; ++r)
    if (row_to_col_[static_cast<std::size_t>(r)] >= 0)
      pairs_.push_back({r, row_to_col_[static_cast<std::size_t>(r)]});
  return true;
}

}  // namespace motbench
