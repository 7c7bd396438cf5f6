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
  ScoreMatrix sim;
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    if (threshold > 0) {  // only nonzero cells can reach it
      const std::span<const AssignedPair> cells = data.nonzero(t);
      const std::span<const double> values = data.nonzero_value(t);
      for (std::size_t k = 0; k < cells.size(); ++k)
        if (values[k] >= threshold) hits.emplace_back(gids[cells[k].row], tids[cells[k].col]);
    } else {
      data.similarity(t, sim);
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

// The largest total overlap of a one-to-one pairing of gt and tracker ids. TrackEval solves
// this as one (ng + nt)^2 assignment with dummy rows and columns; its minimum is
// sum(gt) + sum(tracker) - 2 * (this maximum), so IDTP, IDFN and IDFP follow from the maximum
// alone, whichever optimal pairing is taken. The maximum is found by shortest augmenting paths
// over the overlapping pairs alone (ids that never overlap, most false tracks, cost nothing;
// a dense matrix of a dense scene's ids would grow with their square); frame counts are whole
// numbers, so its sums are exact.
double max_total_overlap(const std::vector<Overlap>& edges, int ng, int nt) {
  std::vector<AssignmentPair> pairs;
  pairs.reserve(edges.size());
  for (const Overlap& e : edges) pairs.push_back({e.gt, e.tracker, -e.frames});
  std::vector<int> gt_to_tracker;
  AssignmentWorkspace ws;
  solve_gated_assignment_sparse(pairs, ng, nt, 0.0, gt_to_tracker, ws);
  double total = 0;
  for (const Overlap& e : edges)
    if (gt_to_tracker[static_cast<std::size_t>(e.gt)] == e.tracker) total += e.frames;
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
  const std::vector<Overlap> edges = overlaps(data, threshold, gt_count, tracker_count);
  const double idtp = max_total_overlap(edges, ng, nt);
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
