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

// The cells of m that are not 0, by row then column.
std::vector<AssignedPair> nonzero_cells_of(const ScoreMatrix& m);

// Reusable: keeps its buffers between calls, so one matching per frame does not allocate once
// warm.
class MinCostMatching {
 public:
  // The pairs of a minimum-cost assignment whose cost is not zero, by row: all the metrics
  // count. Costs must be finite. When no cost is positive and each row and each column holds
  // at most one negative cost (most frames: every object overlaps one box at most), every
  // optimal assignment takes exactly those cells, so they are the answer without a solve.
  // Otherwise, in a matrix of 1,024 cells or more with no positive cost, the negative cells are
  // matched by shortest augmenting paths over those cells alone (solve_gated_assignment_if_unique,
  // whose work grows with the cells however far they connect) — when that optimum is the only
  // one within a margin far above rounding, it is the one the dense solve would find, whatever
  // its tie rule; else (a smaller matrix, ties, a positive cost) the whole matrix is solved
  // densely, as scipy does.
  const std::vector<AssignedPair>& solve_nonzero(const ScoreMatrix& cost);
  // The same, reading only the candidate cells for the nonzero costs: they must hold every
  // cell whose cost is not 0, by row then column (zeros among them are skipped).
  const std::vector<AssignedPair>& solve_nonzero(const ScoreMatrix& cost,
                                                 std::span<const AssignedPair> candidates);
  // The same for a rows x cols matrix given by its candidate cells alone, `costs[k]` the cost
  // of cells[k], every other cell costing `background` (0 or -0.0): the matrix is laid out only
  // for a dense solve, so a frame the cells decide costs no ng x nt work.
  const std::vector<AssignedPair>& solve_cells(int rows, int cols,
                                               std::span<const AssignedPair> cells,
                                               std::span<const double> costs, double background);

  // How many matrices solve_nonzero solved whole (every case but "one per line" and the
  // sparse solve).
  long dense_solves() const { return dense_solves_; }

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
  std::vector<AssignmentPair> negative_cells_;
  long dense_solves_ = 0;

  std::vector<AssignedPair> scanned_;
  std::vector<double> scanned_costs_;
  ScoreMatrix dense_;  // solve_cells' matrix, when it needs one

  // The candidates with their costs; `dense` the whole matrix (null: laid out from the cells
  // on `background` when needed).
  const std::vector<AssignedPair>& solve_candidates(int rows, int cols,
                                                    std::span<const AssignedPair> cells,
                                                    std::span<const double> costs,
                                                    const ScoreMatrix* dense, double background);
  // negative_cells_ (every nonzero cost, none positive; `largest` the largest |cost|, >= 1).
  bool solve_over_cells(int rows, int cols, double largest);
};

}  // namespace motbench
