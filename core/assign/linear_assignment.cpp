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

namespace {

// The connected components of the admissible pairs, each handed to `block(begin, end)` as the
// pairs order[begin, end) (grouped by component, then by row and column); a component of two
// pairs or more also laid out as the dense nr x nc matrix ws.dense (unlisted pairs at max_cost)
// over ws.rows x ws.cols, indexed by row_index / col_index. `block` returns false to stop.
template <class Block>
void for_each_component(std::span<const AssignmentPair> pairs, int rows, int cols, double max_cost,
                        AssignmentWorkspace& ws, Block block) {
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
  // The dense solves use only the solver's buffers of `ws`, not these.
  std::vector<int>& row_index = ws.row_index;
  std::vector<int>& col_index = ws.col_index;
  row_index.assign(rows, -1);
  col_index.assign(cols, -1);
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin;
    while (end < order.size() && root[order[end]] == root[order[begin]]) ++end;
    if (end - begin == 1) {
      if (!block(begin, end)) return;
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
    const bool go_on = block(begin, end);
    for (int r : ws.rows) row_index[r] = -1;
    for (int c : ws.cols) col_index[c] = -1;
    if (!go_on) return;
    begin = end;
  }
}

// Keeps the listed pairs the component's solve `sub` matched (an unlisted entry stands for
// "unmatched").
void keep_listed(std::span<const AssignmentPair> pairs, std::size_t begin, std::size_t end,
                 const std::vector<int>& sub, std::vector<int>& row_to_col,
                 const AssignmentWorkspace& ws) {
  for (std::size_t k = begin; k < end; ++k) {
    const AssignmentPair& p = pairs[ws.order[k]];
    if (sub[ws.row_index[p.row]] == ws.col_index[p.col]) row_to_col[p.row] = p.col;
  }
}

}  // namespace

void solve_gated_assignment(std::span<const AssignmentPair> pairs, int rows, int cols,
                            double max_cost, std::vector<int>& row_to_col,
                            AssignmentWorkspace& ws) {
  row_to_col.assign(rows, -1);
  for_each_component(pairs, rows, cols, max_cost, ws, [&](std::size_t begin, std::size_t end) {
    if (end - begin == 1) {
      const AssignmentPair& p = pairs[ws.order[begin]];
      row_to_col[p.row] = p.col;
      return true;
    }
    const int nr = static_cast<int>(ws.rows.size()), nc = static_cast<int>(ws.cols.size());
    solve_linear_assignment(ws.dense, nr, nc, ws.sub_assignment, ws);
    keep_listed(pairs, begin, end, ws.sub_assignment, row_to_col, ws);
    return true;
  });
}

namespace {

// The listed pairs as lists by row (ws.adj_begin, adj_to, adj_cost), each row's last entry its
// own partner cols + row, "unmatched", at max_cost: every row can be assigned, and another
// matching of the listed pairs is another assignment of the rows.
void list_by_row(std::span<const AssignmentPair> pairs, int rows, int cols, double max_cost,
                 AssignmentWorkspace& ws) {
  ws.adj_begin.assign(rows + 1, 0);
  for (const AssignmentPair& p : pairs) ++ws.adj_begin[p.row + 1];
  for (int r = 0; r < rows; ++r) ws.adj_begin[r + 1] += ws.adj_begin[r] + 1;
  const std::size_t entries = pairs.size() + static_cast<std::size_t>(rows);
  ws.adj_to.resize(entries);
  ws.adj_cost.resize(entries);
  ws.adj_fill.assign(ws.adj_begin.begin(), ws.adj_begin.end() - 1);
  for (const AssignmentPair& p : pairs) {
    const int e = ws.adj_fill[p.row]++;
    ws.adj_to[e] = p.col, ws.adj_cost[e] = std::min(p.cost, max_cost);
  }
  for (int r = 0; r < rows; ++r)
    ws.adj_to[ws.adj_fill[r]] = cols + r, ws.adj_cost[ws.adj_fill[r]] = max_cost;
}

// Takes the nearest partner of ws.frontier (reached, not yet settled) out of it; -1 when none.
// A linear scan: the frontier of a frame's search holds a few partners, where a heap costs more.
int nearest_unsettled(AssignmentWorkspace& ws, double& distance) {
  if (ws.frontier.empty()) return -1;
  const int* frontier = ws.frontier.data();
  const double* shortest = ws.shortest.data();
  std::size_t best = 0;
  for (std::size_t k = 1; k < ws.frontier.size(); ++k)
    if (shortest[frontier[k]] < shortest[frontier[best]]) best = k;
  const int j = frontier[best];
  ws.frontier[best] = ws.frontier.back();
  ws.frontier.pop_back();
  distance = shortest[j];
  return j;
}

// augmenting_path over the listed pairs only (Dijkstra on the reduced costs): the work grows
// with the pairs it reaches, not with the columns. Also lists the rows and partners it settled
// (ws.rows, ws.cols) and those it reached (ws.remaining), so that resetting them is as cheap.
// The arrays are read through local pointers: the lists it appends to could otherwise alias
// them, and every access would reload them.
int sparse_augmenting_path(AssignmentWorkspace& ws, int i, double& min_val) {
  min_val = 0;
  ws.frontier.clear(), ws.rows.clear(), ws.cols.clear(), ws.remaining.clear();
  const int *begin = ws.adj_begin.data(), *to = ws.adj_to.data(), *row4col = ws.row4col.data();
  const double *cost = ws.adj_cost.data(), *u = ws.u.data(), *v = ws.v.data();
  double* shortest = ws.shortest.data();
  int* path = ws.path.data();
  char* col_seen = ws.col_seen.data();
  for (;;) {
    ws.rows.push_back(i);
    for (int e = begin[i]; e < begin[i + 1]; ++e) {
      const int j = to[e];
      if (col_seen[j]) continue;
      const double r = min_val + cost[e] - u[i] - v[j];
      if (!(r < shortest[j])) continue;
      if (shortest[j] == kInf) ws.remaining.push_back(j), ws.frontier.push_back(j);
      path[j] = i;
      shortest[j] = r;
    }
    const int j = nearest_unsettled(ws, min_val);
    if (j < 0) return -1;
    col_seen[j] = 1;
    ws.cols.push_back(j);
    if (row4col[j] == -1) return j;
    i = row4col[j];
  }
}

// solve_wide's duals and augmentations over the settled rows and partners only.
void sparse_augment(AssignmentWorkspace& ws, int cur, int sink, double min_val) {
  ws.u[cur] += min_val;
  for (int i : ws.rows)
    if (i != cur) ws.u[i] += min_val - ws.shortest[ws.col4row[i]];
  for (int j : ws.cols) ws.v[j] -= min_val - ws.shortest[j];
  for (int j = sink;;) {
    const int i = ws.path[j];
    ws.row4col[j] = i;
    std::swap(ws.col4row[i], j);
    if (i == cur) break;
  }
  for (int j : ws.cols) ws.col_seen[j] = 0;
  for (int j : ws.remaining) ws.shortest[j] = kInf;
}

// The near-tight moves out of each row (ws.near_begin / near_to, rows + 1 entries): row o,
// leaving its partner, takes partner q at reduced cost <= margin, which displaces q's owner
// (near_to: that row, or -1 when q is free). False when a listed pair it holds is worth
// margin or less (leaving it out would be within margin).
bool list_near_tight_moves(int rows, int cols, double max_cost, double margin,
                           AssignmentWorkspace& ws) {
  ws.near_begin.assign(rows + 1, 0);
  ws.near_to.clear();
  for (int o = 0; o < rows; ++o) {
    const int p = ws.col4row[o];
    for (int e = ws.adj_begin[o]; e < ws.adj_begin[o + 1]; ++e) {
      const int q = ws.adj_to[e];
      if (q == p) {
        if (q < cols && max_cost - ws.adj_cost[e] <= margin) return false;
      } else if (ws.adj_cost[e] - ws.u[o] - ws.v[q] <= margin) {
        ws.near_to.push_back(ws.row4col[q]);
      }
    }
    ws.near_begin[o + 1] = static_cast<int>(ws.near_to.size());
  }
  return true;
}

// Whether the near-tight moves close no cycle, and whether each row's moves lead on to a free
// partner (ws.reaches_free), by one depth-first pass (ws.scc: 0 unseen, 1 on the path, 2 done).
bool near_tight_moves_are_acyclic(int rows, AssignmentWorkspace& ws) {
  ws.scc.assign(rows, 0);
  ws.reaches_free.assign(rows, 0);
  for (int root = 0; root < rows; ++root) {
    if (ws.scc[root] != 0 || ws.near_begin[root] == ws.near_begin[root + 1]) continue;
    ws.call.assign(1, {root, ws.near_begin[root]});
    ws.scc[root] = 1;
    while (!ws.call.empty()) {
      auto& [o, edge] = ws.call.back();
      if (edge == ws.near_begin[o + 1]) {
        ws.scc[o] = 2;
        ws.call.pop_back();
        if (!ws.call.empty() && ws.reaches_free[o]) ws.reaches_free[ws.call.back().first] = 1;
        continue;
      }
      const int next = ws.near_to[edge++];
      if (next < 0 || (ws.scc[next] == 2 && ws.reaches_free[next])) {
        ws.reaches_free[o] = 1;
      } else if (ws.scc[next] == 1) {
        return false;  // a cycle of near-tight moves
      } else if (ws.scc[next] == 0) {
        ws.scc[next] = 1;
        ws.call.push_back({next, ws.near_begin[next]});
      }
    }
  }
  return true;
}

// Whether the optimum of the rows over their lists (ws.col4row, duals ws.u, ws.v) is the only
// matching of the listed pairs within `margin` of the best. With reduced costs
// r = cost - u - v (>= 0, 0 on the assignment; v <= 0, and 0 on free partners), another
// assignment is a set of moves "the owner of partner p takes partner q", closed into cycles
// or into paths that end at a free partner and free their first one, and costs more by the sum
// of r over the entries taken minus v of the partner freed. Within `margin` only moves of
// r <= margin and first partners of -v <= margin can take part: the optimum is shown unique
// when those moves close no cycle and none from a row whose partner can be freed leads to a
// free partner. Each row's "unmatched" partner is its own, so every move changes the listed
// pairs. Sufficient, not necessary; about the lists' size in work.
bool sparse_optimum_is_unique(int rows, int cols, double max_cost, double margin,
                              AssignmentWorkspace& ws) {
  if (!list_near_tight_moves(rows, cols, max_cost, margin, ws)) return false;
  if (ws.near_to.empty()) return true;
  if (!near_tight_moves_are_acyclic(rows, ws)) return false;
  for (int o = 0; o < rows; ++o)
    if (-ws.v[ws.col4row[o]] <= margin && ws.reaches_free[o]) return false;
  return true;
}

}  // namespace

void solve_gated_assignment_sparse(std::span<const AssignmentPair> pairs, int rows, int cols,
                                   double max_cost, std::vector<int>& row_to_col,
                                   AssignmentWorkspace& ws) {
  list_by_row(pairs, rows, cols, max_cost, ws);
  const int partners = cols + rows;
  ws.u.assign(rows, 0);
  ws.v.assign(partners, 0);
  ws.shortest.assign(partners, kInf);
  ws.path.assign(partners, -1);
  ws.col4row.assign(rows, -1);
  ws.row4col.assign(partners, -1);
  ws.col_seen.assign(partners, 0);
  for (int cur = 0; cur < rows; ++cur) {
    // A row without listed pairs takes its own partner, as its search would (no other row
    // can reach that partner).
    if (ws.adj_begin[cur + 1] - ws.adj_begin[cur] == 1) {
      ws.u[cur] = max_cost, ws.col4row[cur] = cols + cur, ws.row4col[cols + cur] = cur;
      continue;
    }
    double min_val = 0;
    // Always found: the row's own "unmatched" partner is free until it takes it.
    const int sink = sparse_augmenting_path(ws, cur, min_val);
    sparse_augment(ws, cur, sink, min_val);
  }
  row_to_col.assign(rows, -1);
  for (int r = 0; r < rows; ++r)
    if (ws.col4row[r] < cols) row_to_col[r] = ws.col4row[r];
}

bool solve_gated_assignment_if_unique(std::span<const AssignmentPair> pairs, int rows, int cols,
                                      double max_cost, double margin, std::vector<int>& row_to_col,
                                      AssignmentWorkspace& ws) {
  solve_gated_assignment_sparse(pairs, rows, cols, max_cost, row_to_col, ws);
  return sparse_optimum_is_unique(rows, cols, max_cost, margin, ws);
}

}  // namespace motbench
