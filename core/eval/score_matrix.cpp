#include "core/eval/score_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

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

namespace motbench {

namespace {

int find_root(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

// Two matchings whose totals differ by less than this are taken as tied.
double tie_tolerance(double total) {
  return 1e-9 * (1 + std::abs(total));
}

}  // namespace

ScoreMatrix SparseScoreMatrix::to_dense() const {
  ScoreMatrix dense = ScoreMatrix::Zero(rows_, cols_);
  for (const ScoreEntry& e : entries_) dense(e.row, e.col) = e.value;
  return dense;
}

double SparseScoreMatrix::at(int row, int col) const {
  const auto it = std::lower_bound(
      entries_.begin(), entries_.end(), std::pair{row, col}, [](const ScoreEntry& e, auto key) {
        return e.row < key.first || (e.row == key.first && e.col < key.second);
      });
  return it != entries_.end() && it->row == row && it->col == col ? it->value : 0.0;
}

SparseScoreMatrix SparseScoreMatrix::from_dense(const ScoreMatrix& dense) {
  SparseScoreMatrix s;
  s.reset(static_cast<int>(dense.rows()), static_cast<int>(dense.cols()));
  for (Eigen::Index i = 0; i < dense.rows(); ++i)
    for (Eigen::Index j = 0; j < dense.cols(); ++j)
      s.push(static_cast<int>(i), static_cast<int>(j), dense(i, j));
  return s;
}

const std::vector<AssignedPair>& MinCostMatching::solve_nonzero(const SparseScoreMatrix& cost) {
  if (solve_groups(cost)) return pairs_;
  dense_ = cost.to_dense();
  return solve_nonzero(dense_);
}

bool MinCostMatching::solve_groups(const SparseScoreMatrix& cost) {
  pairs_.clear();
  const std::vector<ScoreEntry>& entries = cost.entries();
  const int rows = cost.rows();
  // Union-find over rows [0, rows) and columns [rows, rows + cols).
  parent_.resize(static_cast<std::size_t>(rows + cost.cols()));
  std::iota(parent_.begin(), parent_.end(), 0);
  for (const ScoreEntry& e : entries) {
    const int a = find_root(parent_, e.row), b = find_root(parent_, rows + e.col);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  // Cells grouped by root (a counting sort, stable: a group's cells stay by row, then column).
  group_of_entry_.resize(entries.size());
  line_start_.assign(parent_.size() + 1, 0);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    group_of_entry_[k] = find_root(parent_, entries[k].row);
    ++line_start_[static_cast<std::size_t>(group_of_entry_[k]) + 1];
  }
  for (std::size_t g = 0; g + 1 < line_start_.size(); ++g) line_start_[g + 1] += line_start_[g];
  order_.resize(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k)
    order_[static_cast<std::size_t>(line_start_[group_of_entry_[k]]++)] = static_cast<int>(k);
  local_row_.assign(static_cast<std::size_t>(rows), -1);
  local_col_.assign(static_cast<std::size_t>(cost.cols()), -1);
  for (std::size_t begin = 0; begin < order_.size();) {
    std::size_t end = begin + 1;
    while (end < order_.size() && group_of_entry_[order_[end]] == group_of_entry_[order_[begin]])
      ++end;
    if (end - begin == 1) {
      const ScoreEntry& e = entries[order_[begin]];
      pairs_.push_back({e.row, e.col});
    } else if (!solve_group(cost, begin, end)) {
      return false;
    }
    begin = end;
  }
  std::sort(pairs_.begin(), pairs_.end(),
            [](const AssignedPair& a, const AssignedPair& b) { return a.row < b.row; });
  return true;
}

bool MinCostMatching::solve_group(const SparseScoreMatrix& cost, std::size_t begin,
                                  std::size_t end) {
  const std::vector<ScoreEntry>& entries = cost.entries();
  group_rows_.clear(), group_cols_.clear();
  for (std::size_t k = begin; k < end; ++k) {
    const ScoreEntry& e = entries[order_[k]];
    if (group_rows_.empty() || group_rows_.back() != e.row) group_rows_.push_back(e.row);
    if (local_col_[e.col] < 0) local_col_[e.col] = 0, group_cols_.push_back(e.col);
  }
  std::sort(group_cols_.begin(), group_cols_.end());
  const int nr = static_cast<int>(group_rows_.size()), nc = static_cast<int>(group_cols_.size());
  for (int r = 0; r < nr; ++r) local_row_[group_rows_[r]] = r;
  for (int c = 0; c < nc; ++c) local_col_[group_cols_[c]] = c;
  group_cost_.assign(static_cast<std::size_t>(nr) * nc, 0.0);
  for (std::size_t k = begin; k < end; ++k) {
    const ScoreEntry& e = entries[order_[k]];
    group_cost_[static_cast<std::size_t>(local_row_[e.row] * nc + local_col_[e.col])] = e.value;
  }
  const double best = solve_group_matrix(nr, nc);
  if (has_other_nonzero_optimum(group_cost_, nr, nc, workspace_, tie_tolerance(best))) {
    return false;
  }
  for (const AssignedPair& m : group_pairs_)
    pairs_.push_back({group_rows_[m.row], group_cols_[m.col]});
  return true;
}

double MinCostMatching::solve_group_matrix(int rows, int cols) {
  solve_linear_assignment(group_cost_, rows, cols, group_row_to_col_, workspace_);
  group_pairs_.clear();
  double total = 0;
  for (int r = 0; r < rows; ++r) {
    const int c = group_row_to_col_[static_cast<std::size_t>(r)];
    if (c < 0) continue;
    const double v = group_cost_[static_cast<std::size_t>(r * cols + c)];
    if (v == 0) continue;
    group_pairs_.push_back({r, c});
    total += v;
  }
  return total;
}

}  // namespace motbench
