#include "core/eval/clear.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motbench {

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

using enum FieldKind;
using enum Combination;

constexpr FieldOf<Clear> kFields[] = {
    stored_field<Clear, &Clear::mota>(
        {"MOTA", Fraction, FromTotals, true, true, "1 - (FN + FP + IDSW) / gt detections"}),
    stored_field<Clear, &Clear::motp>(
        {"MOTP", Fraction, FromTotals, true, false, "mean similarity of the matched pairs"}),
    stored_field<Clear, &Clear::moda>(
        {"MODA", Fraction, FromTotals, true, false, "1 - (FN + FP) / gt detections"}),
    stored_field<Clear, &Clear::smota>(
        {"sMOTA", Fraction, FromTotals, true, false, "(MOTP_sum - FP - IDSW) / gt detections"}),
    stored_field<Clear, &Clear::recall>(
        {"CLR_Re", Fraction, FromTotals, true, false, "TP / gt detections"}),
    stored_field<Clear, &Clear::precision>(
        {"CLR_Pr", Fraction, FromTotals, true, false, "TP / tracker detections"}),
    stored_field<Clear, &Clear::mtr>(
        {"MTR", Fraction, FromTotals, true, false, "share of gt ids matched in > 80 % of frames"}),
    stored_field<Clear, &Clear::ptr>(
        {"PTR", Fraction, FromTotals, false, false, "share of gt ids matched in 20-80 %"}),
    stored_field<Clear, &Clear::mlr>(
        {"MLR", Fraction, FromTotals, false, false, "share of gt ids matched in < 20 %"}),
    stored_field<Clear, &Clear::motal>(
        {"MOTAL", Fraction, FromTotals, true, false, "MOTA with log10(IDSW) for IDSW"}),
    stored_field<Clear, &Clear::f1>(
        {"CLR_F1", Fraction, FromTotals, true, false, "TP / (TP + (FN + FP) / 2)"}),
    stored_field<Clear, &Clear::idsw>({"IDSW", Count, Summed, false, false, "identity switches"}),
    stored_field<Clear, &Clear::tp>({"CLR_TP", Count, Summed, true, false, "matched pairs"}),
    stored_field<Clear, &Clear::fn>(
        {"CLR_FN", Count, Summed, false, false, "unmatched gt detections"}),
    stored_field<Clear, &Clear::fp>(
        {"CLR_FP", Count, Summed, false, false, "unmatched tracker detections"}),
    stored_field<Clear, &Clear::mt>({"MT", Count, Summed, true, false, "mostly tracked gt ids"}),
    stored_field<Clear, &Clear::pt>({"PT", Count, Summed, false, false, "partly tracked gt ids"}),
    stored_field<Clear, &Clear::ml>({"ML", Count, Summed, false, false, "mostly lost gt ids"}),
    stored_field<Clear, &Clear::frag>(
        {"Frag", Count, Summed, false, false, "fragmentations (a gt id tracked again)"}),
    stored_field<Clear, &Clear::motp_sum>(
        {"MOTP_sum", Real, Summed, true, false, "sum of the matched pairs' similarities"}),
    stored_field<Clear, &Clear::frames>({"CLR_Frames", Count, Summed, true, false, "frames"}),
    stored_field<Clear, &Clear::fp_per_frame>(
        {"FP_per_frame", Real, FromTotals, false, false, "FP / frames"}),
};

}  // namespace

MetricTable<Clear> clear_table() {
  return {"clear", "TrackEval's CLEAR MOT metrics: MOTA, MOTP, IDSW, Frag, MT/PT/ML", kFields};
}

ClearMatcher::ClearMatcher(const ClassSequenceData& data, double threshold)
    : data_(data),
      threshold_(threshold),
      last_tracker_(static_cast<std::size_t>(data.num_gt_ids), kNone),
      previous_frame_tracker_(static_cast<std::size_t>(data.num_gt_ids), kNone) {}

const std::vector<ClearMatch>& ClearMatcher::match(std::size_t t) {
  matches_.clear();
  const auto& gids = data_.gt_ids[t];
  const auto& tids = data_.tracker_ids[t];
  if (gids.empty() || tids.empty()) return matches_;
  const auto rows = static_cast<Eigen::Index>(gids.size()),
             cols = static_cast<Eigen::Index>(tids.size());
  const auto cost = [&](Eigen::Index i, Eigen::Index j, double sim) {
    const double continues = tids[j] == previous_frame_tracker_[gids[i]] ? 1.0 : 0.0;
    return -(sim < threshold_ - kEps ? 0.0 : 1000 * continues + sim);
  };
  // A pair below the threshold costs 0: with a positive threshold only the nonzero cells can
  // cost anything.
  const bool sparse = threshold_ - kEps > 0;
  const std::span<const AssignedPair> cells = data_.nonzero(t);
  if (sparse) {
    const std::span<const double> values = data_.nonzero_value(t);
    cell_costs_.resize(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k)
      cell_costs_[k] = cost(cells[k].row, cells[k].col, values[k]);
  } else {
    data_.similarity(t, sim_);
    cost_.resize(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) cost_(i, j) = cost(i, j, sim_(i, j));
  }
  // The cost of a matched pair, as the matching saw it (before the memory below changes).
  const auto pair_cost = [&](const AssignedPair& m) {
    return sparse ? cost(m.row, m.col, data_.similarity_at(t, m.row, m.col)) : cost_(m.row, m.col);
  };
  const std::vector<AssignedPair>& pairs =
      sparse ? solver_.solve_cells(static_cast<int>(rows), static_cast<int>(cols), cells,
                                   cell_costs_, -0.0)
             : solver_.solve_nonzero(cost_);
  pair_costs_.clear();
  for (const AssignedPair& m : pairs) pair_costs_.push_back(pair_cost(m));
  // Each gt row is matched once: its memory is updated as its match is found.
  std::fill(previous_frame_tracker_.begin(), previous_frame_tracker_.end(), kNone);
  for (const AssignedPair& m : pairs) {
    if (!(-pair_costs_[&m - pairs.data()] > 0 + kEps)) continue;
    int& last = last_tracker_[gids[m.row]];
    const int tracker = tids[m.col];
    matches_.push_back(
        {m.row, m.col, data_.similarity_at(t, m.row, m.col), last != kNone && last != tracker});
    last = tracker;
    previous_frame_tracker_[gids[m.row]] = tracker;
  }
  return matches_;
}

Clear evaluate_clear(const ClassSequenceData& data, double threshold) {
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
  // A fragment starts when a gt id is matched and was not in the previous frame that had both
  // sides (TrackEval skips the others): the number of that frame, counted, at its last match.
  std::vector<long> matched_at(ng, -2);
  long both_sides = 0;
  ClearMatcher matcher(data, threshold);
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    if (gids.empty()) {
      r.fp += static_cast<double>(tids.size());
      continue;
    }
    for (int g : gids) gt_count[g] += 1;
    if (tids.empty()) {
      r.fn += static_cast<double>(gids.size());
      continue;
    }
    const std::vector<ClearMatch>& matches = matcher.match(t);
    double sim_sum = 0;
    for (const ClearMatch& m : matches) {
      const int g = gids[m.gt];
      if (m.id_switch) r.idsw += 1;
      gt_matched[g] += 1;
      if (matched_at[g] != both_sides - 1) gt_frag[g] += 1;
      matched_at[g] = both_sides;
      sim_sum += m.similarity;
    }
    ++both_sides;
    const double n = static_cast<double>(matches.size());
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

Clear combine_clear(std::span<const Clear> parts) {
  Clear r;
  for (const Clear& p : parts) {
    r.tp += p.tp, r.fn += p.fn, r.fp += p.fp, r.idsw += p.idsw, r.mt += p.mt, r.pt += p.pt;
    r.ml += p.ml, r.frag += p.frag, r.frames += p.frames, r.motp_sum += p.motp_sum;
  }
  finalise(r);
  return r;
}

Clear average_clear(std::span<const Clear> classes) {
  Clear r;
  if (classes.empty()) return r;
  for (const Clear& c : classes) {
    r.tp += c.tp, r.fn += c.fn, r.fp += c.fp, r.idsw += c.idsw, r.mt += c.mt, r.pt += c.pt;
    r.ml += c.ml, r.frag += c.frag, r.frames += c.frames;
    r.motp_sum += c.motp_sum, r.mota += c.mota, r.motp += c.motp, r.moda += c.moda;
    r.recall += c.recall, r.precision += c.precision, r.mtr += c.mtr, r.ptr += c.ptr;
    r.mlr += c.mlr, r.smota += c.smota, r.f1 += c.f1, r.fp_per_frame += c.fp_per_frame;
    r.motal += c.motal;
  }
  // TrackEval averages every float field over classes, MOTP_sum included.
  const double n = static_cast<double>(classes.size());
  for (double* f : {&r.motp_sum, &r.mota, &r.motp, &r.moda, &r.recall, &r.precision, &r.mtr, &r.ptr,
                    &r.mlr, &r.smota, &r.f1, &r.fp_per_frame, &r.motal})
    *f /= n;
  return r;
}

}  // namespace motbench
