#include "core/eval/identity.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace motbench {

namespace {

void finalise(Identity& r) {
  r.idr = r.idtp / std::max(1.0, r.idtp + r.idfn);
  r.idp = r.idtp / std::max(1.0, r.idtp + r.idfp);
  r.idf1 = r.idtp / std::max(1.0, r.idtp + 0.5 * r.idfp + 0.5 * r.idfn);
}

// How often a gt id and a tracker id were similar enough in the same frame.
struct Overlap {
  int gt = 0, tracker = 0;
  double frames = 0;
};

// The (gt id, tracker id) pairs similar enough in some frame, with their frame counts, in
// ascending (gt, tracker) order; and each id's frame count.
std::vector<Overlap> overlaps(const ClassSequenceData& data, double threshold,
                              std::vector<double>& gt_count, std::vector<double>& tracker_count) {
  std::vector<std::pair<int, int>> hits;
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    const ScoreMatrix& sim = data.similarity[t];
    if (threshold > 0) {  // only nonzero cells can reach it
      for (const auto [i, j] : data.nonzero(t))
        if (sim(i, j) >= threshold) hits.emplace_back(gids[i], tids[j]);
    } else {
      for (Eigen::Index i = 0; i < sim.rows(); ++i)
        for (Eigen::Index j = 0; j < sim.cols(); ++j)
          if (sim(i, j) >= threshold) hits.emplace_back(gids[i], tids[j]);
    }
    for (int g : gids) gt_count[g] += 1;
    for (int k : tids) tracker_count[k] += 1;
  }
  std::sort(hits.begin(), hits.end());
  std::vector<Overlap> out;
  for (const auto& [g, k] : hits)
    if (!out.empty() && out.back().gt == g && out.back().tracker == k)
      out.back().frames += 1;
    else
      out.push_back(Overlap{g, k, 1});
  return out;
}

int root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// The largest total overlap of a one-to-one pairing of gt and tracker ids. TrackEval solves
// this as one (ng + nt)^2 assignment with dummy rows and columns; its minimum is
// sum(gt) + sum(tracker) - 2 * (this maximum), so IDTP, IDFN and IDFP follow from the maximum
// alone, whichever optimal pairing is taken. The maximum is found per connected group of
// overlapping ids, each a small assignment: ids that never overlap (most false tracks) cost
// nothing.
double max_total_overlap(std::vector<Overlap> edges, int ng, int nt) {
  std::vector<int> parent(static_cast<std::size_t>(ng + nt));
  for (std::size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
  for (const Overlap& e : edges) parent[root(parent, e.gt)] = root(parent, ng + e.tracker);
  std::vector<int> group(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) group[k] = root(parent, edges[k].gt);
  std::vector<std::size_t> order(edges.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return group[a] < group[b]; });
  double total = 0;
  MinCostMatching matching;
  ScoreMatrix cost;
  std::vector<int> rows, cols;
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin;
    rows.clear(), cols.clear();
    for (; end < order.size() && group[order[end]] == group[order[begin]]; ++end) {
      rows.push_back(edges[order[end]].gt);
      cols.push_back(edges[order[end]].tracker);
    }
    for (std::vector<int>* ids : {&rows, &cols}) {
      std::sort(ids->begin(), ids->end());
      ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
    }
    auto index_of = [](const std::vector<int>& ids, int id) {
      return static_cast<Eigen::Index>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin());
    };
    cost = ScoreMatrix::Zero(static_cast<Eigen::Index>(rows.size()),
                             static_cast<Eigen::Index>(cols.size()));
    for (std::size_t k = begin; k < end; ++k) {
      const Overlap& e = edges[order[k]];
      cost(index_of(rows, e.gt), index_of(cols, e.tracker)) = -e.frames;
    }
    for (const AssignedPair& m : matching.solve_nonzero(cost)) total -= cost(m.row, m.col);
    begin = end;
  }
  return total;
}

using enum FieldKind;
using enum Combination;

constexpr FieldOf<Identity> kFields[] = {
    stored_field<Identity, &Identity::idf1>(
        {"IDF1", Fraction, FromTotals, true, true, "IDTP / (IDTP + (IDFN + IDFP) / 2)"}),
    stored_field<Identity, &Identity::idr>(
        {"IDR", Fraction, FromTotals, true, false, "IDTP / (IDTP + IDFN)"}),
    stored_field<Identity, &Identity::idp>(
        {"IDP", Fraction, FromTotals, true, false, "IDTP / (IDTP + IDFP)"}),
    stored_field<Identity, &Identity::idtp>(
        {"IDTP", Count, Summed, true, false, "detections on the best one-to-one id matching"}),
    stored_field<Identity, &Identity::idfn>(
        {"IDFN", Count, Summed, false, false, "gt detections off that matching"}),
    stored_field<Identity, &Identity::idfp>(
        {"IDFP", Count, Summed, false, false, "tracker detections off that matching"}),
};

}  // namespace

MetricTable<Identity> identity_table() {
  return {"identity", "TrackEval's Identity metrics: IDF1, IDR, IDP", kFields};
}

Identity evaluate_identity(const ClassSequenceData& data, double threshold) {
  Identity r;
  if (data.num_tracker_dets == 0) {
    r.idfn = static_cast<double>(data.num_gt_dets);
    return r;
  }
  if (data.num_gt_dets == 0) {
    r.idfp = static_cast<double>(data.num_tracker_dets);
    return r;
  }
  const int ng = data.num_gt_ids, nt = data.num_tracker_ids;
  std::vector<double> gt_count(static_cast<std::size_t>(ng), 0);
  std::vector<double> tracker_count(static_cast<std::size_t>(nt), 0);
  std::vector<Overlap> edges = overlaps(data, threshold, gt_count, tracker_count);
  const double idtp = max_total_overlap(std::move(edges), ng, nt);
  double total_gt = 0, total_tracker = 0;
  for (double c : gt_count) total_gt += c;
  for (double c : tracker_count) total_tracker += c;
  // Counts: whole numbers, exact in doubles (TrackEval truncates its sums to integers).
  r.idtp = idtp;
  r.idfn = total_gt - idtp;
  r.idfp = total_tracker - idtp;
  finalise(r);
  return r;
}

Identity combine_identity(std::span<const Identity> parts) {
  Identity r;
  for (const Identity& p : parts) r.idtp += p.idtp, r.idfn += p.idfn, r.idfp += p.idfp;
  finalise(r);
  return r;
}

Identity average_identity(std::span<const Identity> classes) {
  Identity r;
  if (classes.empty()) return r;
  for (const Identity& c : classes) {
    r.idtp += c.idtp, r.idfn += c.idfn, r.idfp += c.idfp;
    r.idf1 += c.idf1, r.idr += c.idr, r.idp += c.idp;
  }
  const double n = static_cast<double>(classes.size());
  r.idf1 /= n, r.idr /= n, r.idp /= n;
  return r;
}

}  // namespace motbench
