#include "core/assign/linear_assignment.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace motbench {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Shortest augmenting path from row i to a free column (Crouse 2016, Algorithm 1). Returns
// the sink column, or -1 when every reachable column costs infinity.
int augmenting_path(const double* cost, int nc, AssignmentWorkspace& ws, int i, double& min_val) {
  min_val = 0;
  int num_remaining = nc;
  for (int it = 0; it < nc; ++it) ws.remaining[it] = nc - it - 1;
  std::fill(ws.row_seen.begin(), ws.row_seen.end(), 0);
  std::fill(ws.col_seen.begin(), ws.col_seen.end(), 0);
  std::fill(ws.shortest.begin(), ws.shortest.begin() + nc, kInf);
  int sink = -1;
  while (sink == -1) {
    int index = -1;
    double lowest = kInf;
    ws.row_seen[i] = 1;
    for (int it = 0; it < num_remaining; ++it) {
      const int j = ws.remaining[it];
      const double r = min_val + cost[i * nc + j] - ws.u[i] - ws.v[j];
      if (r < ws.shortest[j]) {
        ws.path[j] = i;
        ws.shortest[j] = r;
      }
      // The lowest reduced cost; on ties prefer a free column (a shorter path).
      if (ws.shortest[j] < lowest || (ws.shortest[j] == lowest && ws.row4col[j] == -1)) {
        lowest = ws.shortest[j];
        index = it;
      }
    }
    min_val = lowest;
    if (min_val == kInf) return -1;
    const int j = ws.remaining[index];
    if (ws.row4col[j] == -1)
      sink = j;
    else
      i = ws.row4col[j];
    ws.col_seen[j] = 1;
    ws.remaining[index] = ws.remaining[--num_remaining];
  }
  return sink;
}

// Requires nr <= nc.
bool solve_wide(const double* cost, int nr, int nc, AssignmentWorkspace& ws) {
  ws.u.assign(nr, 0);
  ws.v.assign(nc, 0);
  ws.shortest.resize(nc);
  ws.path.assign(nc, -1);
  ws.col4row.assign(nr, -1);
  ws.row4col.assign(nc, -1);
  ws.row_seen.resize(nr);
  ws.col_seen.resize(nc);
  ws.remaining.resize(nc);
  for (int cur = 0; cur < nr; ++cur) {
    double min_val = 0;
    const int sink = augmenting_path(cost, nc, ws, cur, min_val);
    if (sink < 0) return false;
    ws.u[cur] += min_val;
    for (int i = 0; i < nr; ++i)
      if (ws.row_seen[i] && i != cur) ws.u[i] += min_val - ws.shortest[ws.col4row[i]];
    for (int j = 0; j < nc; ++j)
      if (ws.col_seen[j]) ws.v[j] -= min_val - ws.shortest[j];
    for (int j = sink;;) {
      const int i = ws.path[j];
      ws.row4col[j] = i;
      std::swap(ws.col4row[i], j);
      if (i == cur) break;
    }
  }
  return true;
}

}  // namespace

bool solve_linear_assignment(std::span<const double> cost, int rows, int cols,
                             std::vector<int>& row_to_col, AssignmentWorkspace& ws) {
  row_to_col.assign(rows, -1);
  if (rows == 0 || cols == 0) return true;
  if (rows <= cols) {
    if (!solve_wide(cost.data(), rows, cols, ws)) return false;
    for (int r = 0; r < rows; ++r) row_to_col[r] = ws.col4row[r];
    return true;
  }
  // Tall: solve the transpose, as scipy does.
  ws.transposed.resize(static_cast<std::size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) ws.transposed[c * rows + r] = cost[r * cols + c];
  if (!solve_wide(ws.transposed.data(), cols, rows, ws)) return false;
  for (int c = 0; c < cols; ++c) row_to_col[ws.col4row[c]] = c;
  return true;
}

namespace {

int find_root(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

}  // namespace

void solve_gated_assignment(std::span<const AssignmentPair> pairs, int rows, int cols,
                            double max_cost, std::vector<int>& row_to_col,
                            AssignmentWorkspace& ws) {
  row_to_col.assign(rows, -1);
  // Union-find over rows [0, rows) and columns [rows, rows + cols).
  ws.parent.resize(rows + cols);
  std::iota(ws.parent.begin(), ws.parent.end(), 0);
  for (const AssignmentPair& p : pairs) {
    const int a = find_root(ws.parent, p.row), b = find_root(ws.parent, rows + p.col);
    if (a != b) ws.parent[std::max(a, b)] = std::min(a, b);
  }
  // Pairs grouped by component root (then by row and column, for a fixed dense layout).
  std::vector<int>& order = ws.order;
  order.resize(pairs.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<int>& root = ws.root;
  root.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) root[k] = find_root(ws.parent, pairs[k].row);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (root[a] != root[b]) return root[a] < root[b];
    if (pairs[a].row != pairs[b].row) return pairs[a].row < pairs[b].row;
    return pairs[a].col < pairs[b].col;
  });
  // The dense solves below use only the solver's buffers of `ws`, not these.
  std::vector<int>& row_index = ws.row_index;
  std::vector<int>& col_index = ws.col_index;
  std::vector<int>& sub_row_to_col = ws.sub_assignment;
  row_index.assign(rows, -1);
  col_index.assign(cols, -1);
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin;
    while (end < order.size() && root[order[end]] == root[order[begin]]) ++end;
    if (end - begin == 1) {
      const AssignmentPair& p = pairs[order[begin]];
      row_to_col[p.row] = p.col;
      begin = end;
      continue;
    }
    ws.rows.clear();
    ws.cols.clear();
    for (std::size_t k = begin; k < end; ++k) {
      const AssignmentPair& p = pairs[order[k]];
      if (row_index[p.row] < 0) {
        row_index[p.row] = static_cast<int>(ws.rows.size());
        ws.rows.push_back(p.row);
      }
      if (col_index[p.col] < 0) {
        col_index[p.col] = static_cast<int>(ws.cols.size());
        ws.cols.push_back(p.col);
      }
    }
    std::sort(ws.cols.begin(), ws.cols.end());
    for (std::size_t c = 0; c < ws.cols.size(); ++c) col_index[ws.cols[c]] = static_cast<int>(c);
    const int nr = static_cast<int>(ws.rows.size()), nc = static_cast<int>(ws.cols.size());
    ws.dense.assign(static_cast<std::size_t>(nr) * nc, max_cost);
    for (std::size_t k = begin; k < end; ++k) {
      const AssignmentPair& p = pairs[order[k]];
      ws.dense[row_index[p.row] * nc + col_index[p.col]] = std::min(p.cost, max_cost);
    }
    solve_linear_assignment(ws.dense, nr, nc, sub_row_to_col, ws);
    // Keep only listed pairs: an unlisted entry stands for "unmatched".
    for (std::size_t k = begin; k < end; ++k) {
      const AssignmentPair& p = pairs[order[k]];
      if (sub_row_to_col[row_index[p.row]] == col_index[p.col]) row_to_col[p.row] = p.col;
    }
    for (int r : ws.rows) row_index[r] = -1;
    for (int c : ws.cols) col_index[c] = -1;
    begin = end;
  }
}

}  // namespace motbench
