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

// The strongly connected components of the graph near_begin / near_to over n nodes (iterative
// Tarjan): ws.scc[node], numbered in the order they complete — every component reachable from
// a component completes before it — and the nodes in that order, component by component
// (ws.order_of).
int strong_components(int n, AssignmentWorkspace& ws) {
  ws.scc.assign(n, -1);
  ws.low.assign(n, 0);
  ws.index.assign(n, -1);
  ws.stack.clear();
  ws.call.clear();
  ws.order_of.clear();
  int next_index = 0, components = 0;
  for (int root = 0; root < n; ++root) {
    if (ws.index[root] >= 0) continue;
    ws.call.push_back({root, ws.near_begin[root]});
    ws.index[root] = ws.low[root] = next_index++;
    ws.stack.push_back(root);
    while (!ws.call.empty()) {
      auto& [node, edge] = ws.call.back();
      if (edge < ws.near_begin[node + 1]) {
        const int to = ws.near_to[edge++];
        if (ws.index[to] < 0) {
          ws.index[to] = ws.low[to] = next_index++;
          ws.stack.push_back(to);
          ws.call.push_back({to, ws.near_begin[to]});
        } else if (ws.scc[to] < 0) {
          ws.low[node] = std::min(ws.low[node], ws.index[to]);
        }
        continue;
      }
      const int done = node;
      ws.call.pop_back();
      if (!ws.call.empty())
        ws.low[ws.call.back().first] = std::min(ws.low[ws.call.back().first], ws.low[done]);
      if (ws.low[done] == ws.index[done]) {
        for (int x = -1; x != done;) {
          x = ws.stack.back();
          ws.stack.pop_back();
          ws.scc[x] = components;
          ws.order_of.push_back(x);
        }
        ++components;
      }
    }
  }
  return components;
}

// Whether no near-tight move that changes the listed pairs (ws.near_begin / near_to /
// near_changes over `partners`, each partner's owner in ws.owner, -1 when free) lies on a
// near-tight cycle or on a near-tight path from a possible first partner (owned, -v <= margin)
// to a free one: then no other assignment is within margin and changes the listed pairs.
bool no_near_tight_change(int partners, double margin, AssignmentWorkspace& ws) {
  const int components = strong_components(partners, ws);
  // Which components reach a free partner (successors complete first), which partners a
  // possible first partner reaches.
  ws.reaches_free.assign(components, 0);
  for (int p = 0; p < partners; ++p)
    if (ws.owner[p] < 0) ws.reaches_free[ws.scc[p]] = 1;
  // ws.order_of: nodes by component, in completion order, so successors are settled first.
  for (int k = 0; k < partners;) {
    const int c = ws.scc[ws.order_of[k]];
    int e = k;
    for (; e < partners && ws.scc[ws.order_of[e]] == c; ++e)
      for (int x = ws.near_begin[ws.order_of[e]]; x < ws.near_begin[ws.order_of[e] + 1]; ++x)
        if (ws.reaches_free[ws.scc[ws.near_to[x]]]) ws.reaches_free[c] = 1;
    k = e;
  }
  ws.reached.assign(partners, 0);
  ws.stack.clear();
  for (int p = 0; p < partners; ++p)
    if (ws.owner[p] >= 0 && -ws.v[p] <= margin) ws.reached[p] = 1, ws.stack.push_back(p);
  while (!ws.stack.empty()) {
    const int p = ws.stack.back();
    ws.stack.pop_back();
    for (int x = ws.near_begin[p]; x < ws.near_begin[p + 1]; ++x)
      if (!ws.reached[ws.near_to[x]])
        ws.reached[ws.near_to[x]] = 1, ws.stack.push_back(ws.near_to[x]);
  }
  for (int p = 0; p < partners; ++p)
    for (int x = ws.near_begin[p]; x < ws.near_begin[p + 1]; ++x) {
      if (!ws.near_changes[x]) continue;
      const int q = ws.near_to[x];
      if (ws.scc[p] == ws.scc[q] || (ws.reached[p] && ws.reaches_free[ws.scc[q]])) return false;
    }
  return true;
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
  std::size_t best = 0;
  for (std::size_t k = 1; k < ws.frontier.size(); ++k)
    if (ws.shortest[ws.frontier[k]] < ws.shortest[ws.frontier[best]]) best = k;
  const int j = ws.frontier[best];
  ws.frontier[best] = ws.frontier.back();
  ws.frontier.pop_back();
  distance = ws.shortest[j];
  return j;
}

// augmenting_path over the listed pairs only (Dijkstra on the reduced costs): the work grows
// with the pairs it reaches, not with the columns. Also lists the rows and partners it settled
// (ws.rows, ws.cols) and those it reached (ws.remaining), so that resetting them is as cheap.
int sparse_augmenting_path(AssignmentWorkspace& ws, int i, double& min_val) {
  min_val = 0;
  ws.frontier.clear(), ws.rows.clear(), ws.cols.clear(), ws.remaining.clear();
  for (;;) {
    ws.row_seen[i] = 1;
    ws.rows.push_back(i);
    for (int e = ws.adj_begin[i]; e < ws.adj_begin[i + 1]; ++e) {
      const int j = ws.adj_to[e];
      if (ws.col_seen[j]) continue;
      const double r = min_val + ws.adj_cost[e] - ws.u[i] - ws.v[j];
      if (!(r < ws.shortest[j])) continue;
      if (ws.shortest[j] == kInf) ws.remaining.push_back(j), ws.frontier.push_back(j);
      ws.path[j] = i;
      ws.shortest[j] = r;
    }
    const int j = nearest_unsettled(ws, min_val);
    if (j < 0) return -1;
    ws.col_seen[j] = 1;
    ws.cols.push_back(j);
    if (ws.row4col[j] == -1) return j;
    i = ws.row4col[j];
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
  for (int i : ws.rows) ws.row_seen[i] = 0;
  for (int j : ws.cols) ws.col_seen[j] = 0;
  for (int j : ws.remaining) ws.shortest[j] = kInf;
}

// Whether the optimum of the rows over their lists (ws.col4row, duals ws.u, ws.v) is the only
// matching of the listed pairs within `margin` of the best. With reduced costs
// r = cost - u - v (>= 0, 0 on the assignment; v <= 0, and 0 on free partners), another
// assignment is a set of moves "the owner of partner p takes partner q", closed into cycles
// or into paths that end at a free partner and free their first one, and costs more by the sum
// of r over the entries taken minus v of the partner freed. Within `margin` only entries of
// r <= margin and first partners of -v <= margin can take part (no_near_tight_change). Each
// row's "unmatched" partner is its own, so every move changes the listed pairs.
bool sparse_optimum_is_unique(int rows, int cols, double max_cost, double margin,
                              AssignmentWorkspace& ws) {
  const int partners = cols + rows;
  for (int r = 0; r < rows; ++r)
    for (int e = ws.adj_begin[r]; e < ws.adj_begin[r + 1]; ++e)
      if (ws.adj_to[e] == ws.col4row[r] && ws.adj_to[e] < cols &&
          max_cost - ws.adj_cost[e] <= margin)
        return false;  // leaving the pair out would be within margin
  ws.owner.assign(ws.row4col.begin(), ws.row4col.end());
  ws.near_begin.assign(partners + 1, 0);
  ws.near_to.clear();
  for (int p = 0; p < partners; ++p) {
    const int o = ws.owner[p];
    for (int e = o < 0 ? 0 : ws.adj_begin[o]; o >= 0 && e < ws.adj_begin[o + 1]; ++e) {
      const int q = ws.adj_to[e];
      if (q != p && ws.adj_cost[e] - ws.u[o] - ws.v[q] <= margin) ws.near_to.push_back(q);
    }
    ws.near_begin[p + 1] = static_cast<int>(ws.near_to.size());
  }
  ws.near_changes.assign(ws.near_to.size(), 1);
  return no_near_tight_change(partners, margin, ws);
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
  ws.row_seen.assign(rows, 0);
  ws.col_seen.assign(partners, 0);
  for (int cur = 0; cur < rows; ++cur) {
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
