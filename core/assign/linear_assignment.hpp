#pragma once
// Exact rectangular linear assignment (minimum total cost, as many pairs as the smaller side)
// by shortest augmenting paths with dual variables (Jonker–Volgenant / Crouse, the algorithm of
// scipy's linear_sum_assignment, including its tie rule), and the gated variant that matches
// only admissible pairs, solving each connected component of the admissible graph on its own.

#include <span>
#include <utility>
#include <vector>

namespace motbench {

// Reusable buffers so that repeated solves allocate nothing once warm.
struct AssignmentWorkspace {
  std::vector<double> u, v, shortest, transposed, dense;
  std::vector<int> path, col4row, row4col, remaining;
  std::vector<int> parent, order, root, rows, cols, row_index, col_index, sub_assignment;
  std::vector<char> row_seen, col_seen, reaches_free;
  std::vector<int> near_begin, near_to, scc;
  std::vector<std::pair<int, int>> call;
  std::vector<int> adj_begin, adj_to, adj_fill, frontier;  // the sparse solve's
  std::vector<double> adj_cost;
};

// Minimises sum cost[r * cols + c] over a complete assignment of the smaller side. Writes
// row_to_col[r] = c or -1. Entries may be +infinity (forbidden); returns false when no complete
// assignment of finite cost exists (row_to_col is then all -1).
bool solve_linear_assignment(std::span<const double> cost, int rows, int cols,
                             std::vector<int>& row_to_col, AssignmentWorkspace& ws);

struct AssignmentPair {
  int row = 0, col = 0;
  double cost = 0;
};

// Matches admissible pairs only (each pair listed at most once): among all matchings of the
// listed pairs, the one of maximum total (max_cost - cost), i.e. the minimum of
// sum min(cost, max_cost) over complete assignments with unlisted pairs costing max_cost.
// Costs must be <= max_cost. Writes row_to_col (size rows) with -1 for unmatched rows.
void solve_gated_assignment(std::span<const AssignmentPair> pairs, int rows, int cols,
                            double max_cost, std::vector<int>& row_to_col, AssignmentWorkspace& ws);

// solve_gated_assignment's optimum by shortest augmenting paths over the listed pairs alone,
// each row free to stay unmatched at max_cost: work grows with the pairs, not with the rows x
// columns of a component, however far the pairs connect. Among several optima it may choose
// another (its own tie rule).
void solve_gated_assignment_sparse(std::span<const AssignmentPair> pairs, int rows, int cols,
                                   double max_cost, std::vector<int>& row_to_col,
                                   AssignmentWorkspace& ws);

// solve_gated_assignment_sparse, and whether its matching is shown to be the only one within
// `margin` of the best total (by the solve's dual variables; a sufficient test, so false may
// also mean "not shown"). Then every matching within `margin` of the best keeps exactly these
// pairs — in particular the dense solve of the whole matrix (unlisted pairs at max_cost), whose
// rounding stays far below `margin`, whatever its tie rule would choose among near-equal optima.
bool solve_gated_assignment_if_unique(std::span<const AssignmentPair> pairs, int rows, int cols,
                                      double max_cost, double margin, std::vector<int>& row_to_col,
                                      AssignmentWorkspace& ws);

}  // namespace motbench
