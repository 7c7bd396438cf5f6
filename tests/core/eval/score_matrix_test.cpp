// MinCostMatching::solve_nonzero against the full solve: on random sparse cost matrices (many
// rows and columns with one negative cell, where the shortcut applies, and many with several,
// where it must not) the nonzero pairs are those of the solver's optimum, in row order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// Frames of a dense scene: groups of competing cells (blocks along the diagonal, shuffled), one
// cell joining two of them. With distinct costs each group is solved on its own; with ties
// (costs from a set of five) the uniqueness test sends the frame to the full solve. Either
// way the pairs are the full solve's, and the candidate list gives the same as the scan.
TEST(MinCostMatching, GroupsOfCompetingCellsGiveTheFullSolvesPairs) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> cost_of(-1.0, -0.01);
  for (const bool ties : {false, true}) {
    MinCostMatching reused, scanning;
    const int trials = 400;
    for (int trial = 0; trial < trials; ++trial) {
      const int blocks = 20 + static_cast<int>(rng() % 16);  // >= 2,400 cells: solved by groups
      const int rows = 3 * blocks, cols = 2 * blocks + static_cast<int>(rng() % 5);
      std::vector<int> row_of(rows), col_of(cols);
      for (int k = 0; k < rows; ++k) row_of[k] = k;
      for (int k = 0; k < cols; ++k) col_of[k] = k;
      std::shuffle(row_of.begin(), row_of.end(), rng);
      std::shuffle(col_of.begin(), col_of.end(), rng);
      ScoreMatrix cost = ScoreMatrix::Zero(rows, cols);
      const double values[] = {-0.5, -0.7, -1.0, -0.9, -0.25};
      for (int b = 0; b < blocks; ++b)
        for (int k = 0; k < 4; ++k) {
          const int i = row_of[3 * b + static_cast<int>(rng() % 3)];
          const int j = col_of[2 * b + static_cast<int>(rng() % 2)];
          cost(i, j) = ties ? values[rng() % 5] : cost_of(rng);
        }
      // One cell joining two blocks into a larger group.
      cost(row_of[rng() % rows], col_of[rng() % (2 * blocks)]) = ties ? -0.5 : cost_of(rng);
      const std::vector<AssignedPair> candidates = nonzero_cells_of(cost);
      const auto expected = nonzero_pairs_of_full_solve(cost);
      EXPECT_EQ(pairs_of(reused.solve_nonzero(cost, candidates)), expected) << cost;
      EXPECT_EQ(pairs_of(scanning.solve_nonzero(cost)), expected) << cost;
    }
    // Distinct costs: nearly every frame by groups; ties: many frames solved in full.
    if (ties)
      EXPECT_GT(reused.dense_solves(), trials / 4);
    else
      EXPECT_LT(reused.dense_solves(), trials / 20);
    EXPECT_EQ(reused.dense_solves(), scanning.dense_solves());
  }
}

// Frames of a dense field of view: gt and tracker points in a small square, a cell for every
// pair closer than the reach, costing -(1 - d / reach) — competing cells that connect nearly
// the whole frame into one group. Solved over the cells alone, the frame gives the full solve's
// pairs; with distinct costs nearly every frame without the full solve, with costs rounded to
// tenths (ties) whenever the uniqueness test lets it.
TEST(MinCostMatching, FramesWhoseGroupsPercolateGiveTheFullSolvesPairs) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> coordinate(0.0, 20.0);
  for (const bool ties : {false, true}) {
    MinCostMatching reused;
    const int trials = 200;
    for (int trial = 0; trial < trials; ++trial) {
      const int rows = 32 + static_cast<int>(rng() % 50), cols = 32 + static_cast<int>(rng() % 50);
      std::vector<double> x(static_cast<std::size_t>(rows + cols)), y(x.size());
      for (std::size_t k = 0; k < x.size(); ++k) x[k] = coordinate(rng), y[k] = coordinate(rng);
      ScoreMatrix cost = ScoreMatrix::Zero(rows, cols);
      for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) {
          const std::size_t a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(rows + j);
          const double d = std::sqrt((x[a] - x[b]) * (x[a] - x[b]) + (y[a] - y[b]) * (y[a] - y[b]));
          const double s = std::max(0.0, 1.0 - d / 4.0);
          cost(i, j) = -(ties ? std::round(s * 10) / 10 : s);
        }
      EXPECT_EQ(pairs_of(reused.solve_nonzero(cost, nonzero_cells_of(cost))),
                nonzero_pairs_of_full_solve(cost))
          << "trial " << trial;
    }
    if (ties)
      EXPECT_GT(reused.dense_solves(), 0);
    else
      EXPECT_LT(reused.dense_solves(), trials / 20);
  }
}

TEST(NonzeroCells, ListsTheCellsThatAreNotZeroByRowThenColumn) {
  ScoreMatrix m = ScoreMatrix::Zero(3, 4);
  m(0, 3) = 0.5, m(0, 1) = -0.0, m(2, 0) = 1e-300, m(1, 2) = -2;
  const std::vector<AssignedPair> cells = nonzero_cells_of(m);
  EXPECT_EQ(pairs_of(cells), (std::vector<std::pair<int, int>>{{0, 3}, {1, 2}, {2, 0}}));
}

}  // namespace
}  // namespace motbench
