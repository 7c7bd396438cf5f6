// MinCostMatching::solve_nonzero against the full solve: on random sparse cost matrices (many
// rows and columns with one negative cell, where the shortcut applies, and many with several,
// where it must not) the nonzero pairs are those of the solver's optimum, in row order; the
// sparse form (solved per group of connected cells) gives the same pairs, ties included.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/eval/score_matrix.hpp"

namespace motbench {
namespace {

std::vector<std::pair<int, int>> nonzero_pairs_of_full_solve(const ScoreMatrix& cost) {
  MinCostMatching m;
  std::vector<std::pair<int, int>> out;
  for (const AssignedPair& p : m.solve(cost))
    if (cost(p.row, p.col) != 0) out.emplace_back(p.row, p.col);
  return out;
}

std::vector<std::pair<int, int>> pairs_of(const std::vector<AssignedPair>& pairs) {
  std::vector<std::pair<int, int>> out;
  for (const AssignedPair& p : pairs) out.emplace_back(p.row, p.col);
  return out;
}

TEST(MinCostMatching, SolveNonzeroGivesTheNonzeroPairsOfTheFullSolve) {
  std::mt19937 rng(3);
  MinCostMatching reused;  // buffers kept between calls, as the metrics use it
  int shortcut_cases = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int rows = static_cast<int>(rng() % 7), cols = static_cast<int>(rng() % 9);
    ScoreMatrix cost = ScoreMatrix::Zero(rows, cols);
    const int cells = rows * cols == 0 ? 0 : static_cast<int>(rng() % (rows + 2));
    const double values[] = {-0.5, -0.7, -1.0, -1.0, -0.25};  // ties included
    for (int k = 0; k < cells; ++k) cost(rng() % rows, rng() % cols) = values[rng() % 5];
    if (trial % 10 == 0 && rows * cols > 0) cost(rng() % rows, rng() % cols) = 0.5;  // positive
    // Does every row and column hold at most one nonzero cell, none positive?
    bool simple = (cost.array() <= 0).all();
    for (int i = 0; i < rows; ++i) simple = simple && (cost.row(i).array() != 0).count() <= 1;
    for (int j = 0; j < cols; ++j) simple = simple && (cost.col(j).array() != 0).count() <= 1;
    shortcut_cases += simple;
    EXPECT_EQ(pairs_of(reused.solve_nonzero(cost)), nonzero_pairs_of_full_solve(cost))
        << "trial " << trial << "\n"
        << cost;
  }
  EXPECT_GT(shortcut_cases, 500);
  EXPECT_LT(shortcut_cases, 2500);
}

// Random sparse matrices of negative cells in clusters, with values from a small set (many
// ties, where a group's optimum is not unique and which one scipy takes depends on the whole
// matrix) or continuous ones (a unique optimum per group, solved group by group).
ScoreMatrix random_clustered_costs(std::mt19937& rng, bool ties) {
  const int rows = static_cast<int>(rng() % 30), cols = static_cast<int>(rng() % 30);
  ScoreMatrix cost = ScoreMatrix::Zero(rows, cols);
  if (rows == 0 || cols == 0) return cost;
  std::uniform_real_distribution<double> u(0.05, 1.0);
  const double values[] = {-0.5, -1.0, -1.0, -0.25, -0.75};
  const int clusters = 1 + static_cast<int>(rng() % 8);
  for (int c = 0; c < clusters; ++c) {
    const int r0 = static_cast<int>(rng() % rows), c0 = static_cast<int>(rng() % cols);
    const int cells = 1 + static_cast<int>(rng() % 10);
    for (int k = 0; k < cells; ++k) {
      const int r = std::min(rows - 1, r0 + static_cast<int>(rng() % 4));
      const int q = std::min(cols - 1, c0 + static_cast<int>(rng() % 4));
      cost(r, q) = ties ? values[rng() % 5] : -u(rng);
    }
  }
  return cost;
}

TEST(MinCostMatching, SparseSolveGivesTheNonzeroPairsOfTheDenseSolve) {
  std::mt19937 rng(11);
  MinCostMatching sparse, dense;
  int groups_with_competition = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    const ScoreMatrix cost = random_clustered_costs(rng, trial % 2 == 0);
    const std::vector<std::pair<int, int>> expected = pairs_of(dense.solve_nonzero(cost));
    EXPECT_EQ(pairs_of(sparse.solve_nonzero(SparseScoreMatrix::from_dense(cost))), expected)
        << "trial " << trial << "\n"
        << cost;
    bool competition = false;
    for (Eigen::Index i = 0; i < cost.rows(); ++i)
      competition = competition || (cost.row(i).array() != 0).count() > 1;
    groups_with_competition += competition;
  }
  EXPECT_GT(groups_with_competition, 3000);
}

// The tie test decides from the duals: a unique optimum is recognised (solved group-wise), and
// two equal ways to match (identical cells) are not.
TEST(LinearAssignment, OtherNonzeroOptimumFromTheDuals) {
  AssignmentWorkspace ws;
  std::vector<int> row_to_col;
  auto other = [&](std::vector<double> cost, int rows, int cols) {
    EXPECT_TRUE(solve_linear_assignment(cost, rows, cols, row_to_col, ws));
    return has_other_nonzero_optimum(cost, rows, cols, ws, 1e-9);
  };
  EXPECT_FALSE(other({-1.0, -0.5, -0.5, -1.0}, 2, 2));  // the diagonal, uniquely
  EXPECT_TRUE(other({-1.0, -1.0, -1.0, -1.0}, 2, 2));   // both diagonals
  EXPECT_TRUE(other({-0.7, -0.7}, 1, 2));               // one row, two equal columns
  EXPECT_TRUE(other({-0.7, -0.7}, 2, 1));               // tall: transposed inside
  EXPECT_FALSE(other({-0.7, -0.6}, 2, 1));
  // Taking (0,0) alone or (0,1) + (1,0) both total -1: an alternating path through a free row.
  EXPECT_TRUE(other({-1.0, -0.5, -0.5, 0.0}, 2, 2));
  EXPECT_FALSE(other({-1.0, -0.5, -0.4, 0.0}, 2, 2));
  // A zero-cost alternative (another free column) changes no nonzero cell.
  EXPECT_FALSE(other({-1.0, 0.0, 0.0}, 1, 3));
}

}  // namespace
}  // namespace motbench
