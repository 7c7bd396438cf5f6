#include "core/eval/score_matrix.hpp"

#include <algorithm>

namespace motbench {

const std::vector<AssignedPair>& MinCostMatching::solve_nonzero(const ScoreMatrix& cost) {
  pairs_.clear();
  const Eigen::Index rows = cost.rows(), cols = cost.cols();
  column_taken_.assign(static_cast<std::size_t>(cols), 0);
  bool one_per_line = true;
  for (Eigen::Index i = 0; i < rows && one_per_line; ++i) {
    int in_row = 0;
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double c = cost(i, j);
      if (c == 0) continue;
      char& taken = column_taken_[static_cast<std::size_t>(j)];
      if (c > 0 || ++in_row > 1 || taken) {
        one_per_line = false;
        break;
      }
      taken = 1;
      pairs_.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
  }
  // Otherwise the cells compete: solve, and keep the nonzero pairs of the optimum.
  if (!one_per_line) {
    solve(cost);
    std::erase_if(pairs_, [&](const AssignedPair& m) { return cost(m.row, m.col) == 0; });
  }
  return pairs_;
}

}  // namespace motbench
