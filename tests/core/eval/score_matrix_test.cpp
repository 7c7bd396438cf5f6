// MinCostMatching::solve_nonzero against the full solve: on random sparse cost matrices (many
// rows and columns with one negative cell, where the shortcut applies, and many with several,
// where it must not) the nonzero pairs are those of the solver's optimum, in row order.
#include <gtest/gtest.h>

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
    // A column of a 0-row matrix would offset its null data pointer (UB): none to look at.
    for (int j = 0; rows > 0 && j < cols; ++j)
      simple = simple && (cost.col(j).array() != 0).count() <= 1;
    shortcut_cases += simple;
    EXPECT_EQ(pairs_of(reused.solve_nonzero(cost)), nonzero_pairs_of_full_solve(cost))
        << "trial " << trial << "\n"
        << cost;
  }
  EXPECT_GT(shortcut_cases, 500);
  EXPECT_LT(shortcut_cases, 2500);
}

}  // namespace
}  // namespace motbench
