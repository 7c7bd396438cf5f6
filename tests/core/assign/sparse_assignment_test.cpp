// solve_gated_assignment_sparse and solve_gated_assignment_if_unique against the dense gated
// solve (solve_gated_assignment): on random pair lists, sparse ones with many small groups and
// dense ones whose pairs connect nearly every row and column (as dense scenes do), the sparse
// solve reaches the same best total, exactly with whole-number costs; and whenever the
// uniqueness test says so, it keeps exactly the dense solve's pairs.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/assign/linear_assignment.hpp"

namespace motbench {
namespace {

struct Problem {
  int rows = 0, cols = 0;
  std::vector<AssignmentPair> pairs;  // by row, then column; each cell at most once
};

// Each cell listed with probability `density`; costs whole numbers -1 ... -5 (ties) or uniform
// in (-1, 0) (distinct).
Problem random_problem(std::mt19937& rng, double density, bool whole_numbers) {
  Problem p;
  p.rows = 1 + static_cast<int>(rng() % 60), p.cols = 1 + static_cast<int>(rng() % 60);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int r = 0; r < p.rows; ++r)
    for (int c = 0; c < p.cols; ++c)
      if (unit(rng) < density)
        p.pairs.push_back(
            {r, c, whole_numbers ? -1.0 - static_cast<double>(rng() % 5) : -unit(rng) - 1e-3});
  return p;
}

// The matched listed pairs' total (max_cost 0), and whether row_to_col is a matching of them.
double total_of(const Problem& p, const std::vector<int>& row_to_col) {
  std::vector<int> col_taken(static_cast<std::size_t>(p.cols), 0);
  double total = 0;
  int matched = 0;
  for (const AssignmentPair& a : p.pairs)
    if (row_to_col[static_cast<std::size_t>(a.row)] == a.col) {
      total -= a.cost, ++matched;
      EXPECT_EQ(col_taken[static_cast<std::size_t>(a.col)]++, 0) << "column taken twice";
    }
  int assigned = 0;
  for (int c : row_to_col) assigned += c >= 0;
  EXPECT_EQ(assigned, matched) << "a row assigned to an unlisted pair";
  return total;
}

TEST(SparseGatedAssignment, ReachesTheDenseSolvesTotal) {
  std::mt19937 rng(21);
  AssignmentWorkspace dense_ws, sparse_ws;  // reused, as the evaluator does
  std::vector<int> dense, sparse;
  for (const double density : {0.03, 0.2, 0.6})
    for (int trial = 0; trial < 150; ++trial) {
      const bool whole = trial % 2 == 0;
      const Problem p = random_problem(rng, density, whole);
      solve_gated_assignment(p.pairs, p.rows, p.cols, 0.0, dense, dense_ws);
      solve_gated_assignment_sparse(p.pairs, p.rows, p.cols, 0.0, sparse, sparse_ws);
      const double expected = total_of(p, dense), got = total_of(p, sparse);
      if (whole)
        ASSERT_EQ(got, expected) << "density " << density << " trial " << trial;
      else
        ASSERT_NEAR(got, expected, 1e-12) << "density " << density << " trial " << trial;
    }
}

TEST(SparseGatedAssignment, AUniqueOptimumIsTheDenseSolvesPairs) {
  std::mt19937 rng(22);
  AssignmentWorkspace dense_ws, sparse_ws;
  std::vector<int> dense, sparse;
  for (const bool whole : {false, true}) {
    int unique = 0, trials = 0;
    for (const double density : {0.03, 0.2, 0.6})
      for (int trial = 0; trial < 150; ++trial, ++trials) {
        const Problem p = random_problem(rng, density, whole);
        solve_gated_assignment(p.pairs, p.rows, p.cols, 0.0, dense, dense_ws);
        const bool shown =
            solve_gated_assignment_if_unique(p.pairs, p.rows, p.cols, 0.0, 1e-9, sparse, sparse_ws);
        unique += shown;
        if (shown) {
          ASSERT_EQ(sparse, dense) << "density " << density << " trial " << trial;
        }
      }
    // Distinct costs: nearly always shown unique; whole numbers tie, and seldom are.
    if (whole) {
      EXPECT_GT(unique, trials / 20);
      EXPECT_LT(unique, trials / 2);
    } else {
      EXPECT_GT(unique, trials * 9 / 10);
    }
  }
}

}  // namespace
}  // namespace motbench
