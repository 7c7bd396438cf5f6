#include "core/eval/identity.hpp"

#include <algorithm>

namespace motbench {

namespace {

void finalise(Identity& r) {
  r.idr = r.idtp / std::max(1.0, r.idtp + r.idfn);
  r.idp = r.idtp / std::max(1.0, r.idtp + r.idfp);
  r.idf1 = r.idtp / std::max(1.0, r.idtp + 0.5 * r.idfp + 0.5 * r.idfn);
}

// TrackEval's cost for leaving a trajectory unmatched when it could be matched: large enough
// that a gt id is never paired with another gt's dummy column.
constexpr double kForbidden = 1e10;

}  // namespace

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
  Eigen::MatrixXd potential = Eigen::MatrixXd::Zero(ng, nt);
  std::vector<double> gt_count(ng, 0), tracker_count(nt, 0);
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    const ScoreMatrix& sim = data.similarity[t];
    for (Eigen::Index i = 0; i < sim.rows(); ++i)
      for (Eigen::Index j = 0; j < sim.cols(); ++j)
        if (sim(i, j) >= threshold) potential(gids[i], tids[j]) += 1;
    for (int g : gids) gt_count[g] += 1;
    for (int k : tids) tracker_count[k] += 1;
  }
  // Square problem over gt ids + tracker ids: rows are gt ids then dummies for tracker ids,
  // columns tracker ids then dummies for gt ids. Its fn and fp parts are computed where needed
  // rather than stored: three (ng + nt)^2 matrices would be most of the evaluation's memory.
  const int n = ng + nt;
  auto fn = [&](int row, int col) {
    if (row >= ng) return 0.0;
    if (col < nt) return gt_count[row] - potential(row, col);
    return col == nt + row ? gt_count[row] : kForbidden;
  };
  auto fp = [&](int row, int col) {
    if (col >= nt) return 0.0;
    if (row < ng) return tracker_count[col] - potential(row, col);
    return row == ng + col ? tracker_count[col] : kForbidden;
  };
  ScoreMatrix cost(n, n);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) cost(row, col) = fn(row, col) + fp(row, col);
  double idfn = 0, idfp = 0, total_gt = 0;
  MinCostMatching matching;
  for (const AssignedPair& m : matching.solve(cost)) {
    idfn += fn(m.row, m.col);
    idfp += fp(m.row, m.col);
  }
  for (double c : gt_count) total_gt += c;
  // TrackEval truncates the sums to integers.
  r.idfn = static_cast<double>(static_cast<long long>(idfn));
  r.idfp = static_cast<double>(static_cast<long long>(idfp));
  r.idtp = static_cast<double>(static_cast<long long>(total_gt - r.idfn));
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
