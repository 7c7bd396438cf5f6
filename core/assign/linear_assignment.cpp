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
// a component completes before it.
int strong_components(int n, AssignmentWorkspace& ws) {
  ws.scc.assign(n, -1);
  ws.low.assign(n, 0);
  ws.index.assign(n, -1);
  ws.stack.clear();
  ws.call.clear();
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
        }
        ++components;
      }
    }
  }
  return components;
}

// Whether the component's optimum (ws.sub_assignment, with the duals ws.u, ws.v its solve left)
// is the only matching of its listed pairs within `margin` of the best. Seen from the assigned
// side (rows, or on the transpose columns) with reduced costs r = cost - u - v (>= 0, 0 on
// the assignment; v <= 0, and 0 on partners left free): another complete assignment is a set
// of moves "the owner of partner p takes partner q", closed into cycles or into paths that end
// at a free partner and free their first one, and costs more by the sum of r over the cells
// taken minus v of the partner freed. Within `margin` only cells of r <= margin and first
// partners of -v <= margin can take part. The optimum is shown unique when no matched pair is
// worth margin or less and no such near-tight move that changes the listed pairs (takes a listed
// cell, or gives one up) lies on a near-tight cycle or on a near-tight path from a possible
// first partner to a free one. Sufficient, not necessary; about the block's size in work.
bool optimum_is_unique(std::span<const AssignmentPair> pairs, std::size_t begin, std::size_t end,
                       double max_cost, double margin, AssignmentWorkspace& ws) {
  const int nr = static_cast<int>(ws.rows.size()), nc = static_cast<int>(ws.cols.size());
  const bool wide = nr <= nc;  // else the solve assigned the columns, on the transpose
  const int partners = wide ? nc : nr;
  const auto cell = [&](int owner, int partner) {
    return wide ? static_cast<std::size_t>(owner) * nc + partner
                : static_cast<std::size_t>(partner) * nc + owner;
  };
  ws.listed.assign(static_cast<std::size_t>(nr) * nc, 0);
  for (std::size_t k = begin; k < end; ++k) {
    const AssignmentPair& p = pairs[ws.order[k]];
    const int i = ws.row_index[p.row], j = ws.col_index[p.col];
    ws.listed[static_cast<std::size_t>(i) * nc + j] = 1;
    if (ws.sub_assignment[i] == j &&
        max_cost - ws.dense[static_cast<std::size_t>(i) * nc + j] <= margin)
      return false;  // leaving it out would be within margin
  }
  // The owner of each partner (-1: free), and the near-tight moves out of each partner.
  ws.owner.assign(partners, -1);
  for (int i = 0; i < nr; ++i) {
    const int j = ws.sub_assignment[i];
    if (j >= 0) ws.owner[wide ? j : i] = wide ? i : j;
  }
  ws.near_begin.assign(partners + 1, 0);
  ws.near_to.clear();
  ws.near_changes.clear();
  for (int p = 0; p < partners; ++p) {
    const int o = ws.owner[p];
    if (o >= 0)
      for (int q = 0; q < partners; ++q) {
        if (q == p) continue;
        const double reduced = ws.dense[cell(o, q)] - ws.u[o] - ws.v[q];
        if (reduced > margin) continue;
        ws.near_to.push_back(q);
        ws.near_changes.push_back(ws.listed[cell(o, q)] || ws.listed[cell(o, p)]);
      }
    ws.near_begin[p + 1] = static_cast<int>(ws.near_to.size());
  }
  const int components = strong_components(partners, ws);
  // Which components reach a free partner (successors complete first), which partners a
  // possible first partner reaches.
  ws.reaches_free.assign(components, 0);
  ws.order_of.assign(partners, 0);
  for (int p = 0; p < partners; ++p)
    if (ws.owner[p] < 0) ws.reaches_free[ws.scc[p]] = 1;
  // Nodes by component, in completion order, so successors are settled first.
  std::iota(ws.order_of.begin(), ws.order_of.end(), 0);
  std::sort(ws.order_of.begin(), ws.order_of.end(),
            [&](int a, int b) { return ws.scc[a] < ws.scc[b]; });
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

bool solve_gated_assignment_if_unique(std::span<const AssignmentPair> pairs, int rows, int cols,
                                      double max_cost, double margin, long max_component_cells,
                                      std::vector<int>& row_to_col, AssignmentWorkspace& ws) {
  row_to_col.assign(rows, -1);
  bool unique = true;
  for_each_component(pairs, rows, cols, max_cost, ws, [&](std::size_t begin, std::size_t end) {
    if (end - begin == 1) {
      const AssignmentPair& p = pairs[ws.order[begin]];
      row_to_col[p.row] = p.col;
      unique = max_cost - std::min(p.cost, max_cost) > margin;  // else leaving it out ties
      return unique;
    }
    const int nr = static_cast<int>(ws.rows.size()), nc = static_cast<int>(ws.cols.size());
    if (static_cast<long>(nr) * nc > max_component_cells) return unique = false;
    solve_linear_assignment(ws.dense, nr, nc, ws.sub_assignment, ws);
    unique = optimum_is_unique(pairs, begin, end, max_cost, margin, ws);
    keep_listed(pairs, begin, end, ws.sub_assignment, row_to_col, ws);
    return unique;
  });
  return unique;
}

}  // namespace motbench
