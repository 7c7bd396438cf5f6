// The evaluator as it was before its similarities and matchings became sparse: every frame's
// full gt x tracker matrix, every metric matching on it. Kept as the oracle of the sparse
// evaluator (dense_equivalence_test.cpp), which must give the same numbers to 1e-12.
#include "core/eval/dense_oracle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motbench::dense_oracle {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kNone = -1;  // no tracker id (numpy's NaN in TrackEval)

void finalise(Clear& r) {
  const double num_gt_ids = r.mt + r.ml + r.pt;
  const double gt = std::max(1.0, r.tp + r.fn);
  r.mtr = r.mt / std::max(1.0, num_gt_ids);
  r.mlr = r.ml / std::max(1.0, num_gt_ids);
  r.ptr = r.pt / std::max(1.0, num_gt_ids);
  r.recall = r.tp / gt;
  r.precision = r.tp / std::max(1.0, r.tp + r.fp);
  r.moda = (r.tp - r.fp) / gt;
  r.mota = (r.tp - r.fp - r.idsw) / gt;
  r.motp = r.motp_sum / std::max(1.0, r.tp);
  r.smota = (r.motp_sum - r.fp - r.idsw) / gt;
  r.f1 = r.tp / std::max(1.0, r.tp + 0.5 * r.fn + 0.5 * r.fp);
  r.fp_per_frame = r.fp / std::max(1.0, r.frames);
  const double safe_log_idsw = r.idsw > 0 ? std::log10(r.idsw) : r.idsw;
  r.motal = (r.tp - r.fp - safe_log_idsw) / gt;
}

}  // namespace

Clear evaluate_clear(const DenseSequenceData& data, double threshold) {
  Clear r;
  // Empty sides return early in TrackEval, without the final fields.
  if (data.num_tracker_dets == 0) {
    r.fn = static_cast<double>(data.num_gt_dets);
    r.ml = data.num_gt_ids;
    r.mlr = 1.0;
    return r;
  }
  if (data.num_gt_dets == 0) {
    r.fp = static_cast<double>(data.num_tracker_dets);
    r.mlr = 1.0;
    return r;
  }
  const int ng = data.num_gt_ids;
  std::vector<double> gt_count(ng, 0), gt_matched(ng, 0), gt_frag(ng, 0);
  // IDSW is scored against the last tracker id a gt id had (any frame before), but matching
  // favours continuing the tracker id of the previous frame only.
  std::vector<int> prev_tracker(ng, kNone), prev_frame_tracker(ng, kNone);
  MinCostMatching solver;
  ScoreMatrix cost;
  std::vector<int> matched_gt, matched_tr;
  std::vector<char> was_tracked(ng);
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    if (gids.empty()) {
      r.fp += static_cast<double>(tids.size());
      continue;
    }
    if (tids.empty()) {
      r.fn += static_cast<double>(gids.size());
      for (int g : gids) gt_count[g] += 1;
      continue;
    }
    const ScoreMatrix& sim = data.similarity[t];
    cost.resize(sim.rows(), sim.cols());
    for (Eigen::Index i = 0; i < sim.rows(); ++i)
      for (Eigen::Index j = 0; j < sim.cols(); ++j) {
        const double continues = tids[j] == prev_frame_tracker[gids[i]] ? 1.0 : 0.0;
        const double score = sim(i, j) < threshold - kEps ? 0.0 : 1000 * continues + sim(i, j);
        cost(i, j) = -score;
      }
    matched_gt.clear(), matched_tr.clear();
    double sim_sum = 0;
    for (const AssignedPair& m : solver.solve_nonzero(cost)) {
      if (!(-cost(m.row, m.col) > 0 + kEps)) continue;
      matched_gt.push_back(gids[m.row]);
      matched_tr.push_back(tids[m.col]);
      sim_sum += sim(m.row, m.col);
    }
    for (std::size_t k = 0; k < matched_gt.size(); ++k) {
      const int prev = prev_tracker[matched_gt[k]];
      if (prev != kNone && prev != matched_tr[k]) r.idsw += 1;
    }
    for (int g : gids) gt_count[g] += 1;
    for (int g : matched_gt) gt_matched[g] += 1;
    for (int g = 0; g < ng; ++g) was_tracked[g] = prev_frame_tracker[g] != kNone;
    std::fill(prev_frame_tracker.begin(), prev_frame_tracker.end(), kNone);
    for (std::size_t k = 0; k < matched_gt.size(); ++k) {
      prev_tracker[matched_gt[k]] = matched_tr[k];
      prev_frame_tracker[matched_gt[k]] = matched_tr[k];
    }
    for (int g = 0; g < ng; ++g)
      if (!was_tracked[g] && prev_frame_tracker[g] != kNone) gt_frag[g] += 1;
    const double n = static_cast<double>(matched_gt.size());
    r.tp += n;
    r.fn += static_cast<double>(gids.size()) - n;
    r.fp += static_cast<double>(tids.size()) - n;
    if (n > 0) r.motp_sum += sim_sum;
  }
  for (int g = 0; g < ng; ++g) {
    if (gt_count[g] > 0) {
      const double ratio = gt_matched[g] / gt_count[g];
      if (ratio > 0.8)
        r.mt += 1;
      else if (ratio >= 0.2)
        r.pt += 1;
    }
    if (gt_frag[g] > 0) r.frag += gt_frag[g] - 1;
  }
  r.ml = ng - r.mt - r.pt;
  r.frames = static_cast<double>(data.num_frames());
  finalise(r);
  return r;
}

}  // namespace motbench::dense_oracle
