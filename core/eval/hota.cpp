#include "core/eval/hota.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

namespace motbench {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Fields that depend only on the counts and the association scores.
void finalise(Hota& r) {
  for (int a = 0; a < kNumAlphas; ++a) {
    r.det_re[a] = r.tp[a] / std::max(1.0, r.tp[a] + r.fn[a]);
    r.det_pr[a] = r.tp[a] / std::max(1.0, r.tp[a] + r.fp[a]);
    r.det_a[a] = r.tp[a] / std::max(1.0, r.tp[a] + r.fn[a] + r.fp[a]);
    r.hota[a] = std::sqrt(r.det_a[a] * r.ass_a[a]);
    r.owta[a] = std::sqrt(r.det_re[a] * r.ass_a[a]);
  }
  r.hota0 = r.hota[0];
  r.loc_a0 = r.loc_a[0];
  r.hota_loc_a0 = r.hota0 * r.loc_a0;
}

// A result for a sequence with no match possible: TrackEval returns it before finalising.
Hota unmatched_result(double fn, double fp) {
  Hota r;
  r.fn.fill(fn);
  r.fp.fill(fp);
  r.loc_a.fill(1.0);
  r.loc_a0 = 1.0;
  return r;
}

using Matrix = Eigen::MatrixXd;

// The similarity a match needs at each alpha (alpha - eps, as TrackEval compares).
const AlphaArray kAlphaThresholds = [] {
  AlphaArray t{};
  for (int a = 0; a < kNumAlphas; ++a) t[a] = hota_alpha(a) - kEps;
  return t;
}();

struct PairMatch {
  int gt = 0, tracker = 0;
  double similarity = 0;
};

constexpr int kAlphaHalf = 9;  // alpha = 0.5

constexpr HotaCurve kCurves[] = {
    {"HOTA", &Hota::hota},    {"DetA", &Hota::det_a},   {"AssA", &Hota::ass_a},
    {"LocA", &Hota::loc_a},   {"DetRe", &Hota::det_re}, {"DetPr", &Hota::det_pr},
    {"AssRe", &Hota::ass_re}, {"AssPr", &Hota::ass_pr}, {"HOTA_TP", &Hota::tp},
    {"HOTA_FN", &Hota::fn},   {"HOTA_FP", &Hota::fp},   {"OWTA", &Hota::owta}};

template <AlphaArray Hota::*Curve>
double mean_of(const Hota& h) {
  return curve_mean(h.*Curve);
}

template <AlphaArray Hota::*Curve>
double at_half(const Hota& h) {
  return (h.*Curve)[kAlphaHalf];
}

using enum FieldKind;
using enum Combination;

constexpr FieldOf<Hota> kFields[] = {
    {{"HOTA", Fraction, PerAlpha, true, true, "sqrt(DetA * AssA), mean over alpha"},
     &mean_of<&Hota::hota>},
    {{"DetA", Fraction, PerAlpha, true, true, "TP / (TP + FN + FP), mean over alpha"},
     &mean_of<&Hota::det_a>},
    {{"AssA", Fraction, PerAlpha, true, true, "mean association IoU of the TPs, mean over alpha"},
     &mean_of<&Hota::ass_a>},
    {{"LocA", Fraction, PerAlpha, true, false, "mean similarity of the TPs, mean over alpha"},
     &mean_of<&Hota::loc_a>},
    {{"DetRe", Fraction, PerAlpha, true, false, "TP / (TP + FN), mean over alpha"},
     &mean_of<&Hota::det_re>},
    {{"DetPr", Fraction, PerAlpha, true, false, "TP / (TP + FP), mean over alpha"},
     &mean_of<&Hota::det_pr>},
    {{"AssRe", Fraction, PerAlpha, true, false, "association recall, mean over alpha"},
     &mean_of<&Hota::ass_re>},
    {{"AssPr", Fraction, PerAlpha, true, false, "association precision, mean over alpha"},
     &mean_of<&Hota::ass_pr>},
    {{"OWTA", Fraction, PerAlpha, true, false, "sqrt(DetRe * AssA), mean over alpha"},
     &mean_of<&Hota::owta>},
    {{"HOTA_05", Fraction, PerAlpha, true, false, "HOTA at alpha 0.5"}, &at_half<&Hota::hota>},
    {{"DetA_05", Fraction, PerAlpha, true, false, "DetA at alpha 0.5"}, &at_half<&Hota::det_a>},
    {{"AssA_05", Fraction, PerAlpha, true, false, "AssA at alpha 0.5"}, &at_half<&Hota::ass_a>},
    {{"LocA_05", Fraction, PerAlpha, true, false, "LocA at alpha 0.5"}, &at_half<&Hota::loc_a>},
    {{"DetRe_05", Fraction, PerAlpha, true, false, "DetRe at alpha 0.5"}, &at_half<&Hota::det_re>},
    {{"DetPr_05", Fraction, PerAlpha, true, false, "DetPr at alpha 0.5"}, &at_half<&Hota::det_pr>},
    {{"AssRe_05", Fraction, PerAlpha, true, false, "AssRe at alpha 0.5"}, &at_half<&Hota::ass_re>},
    {{"AssPr_05", Fraction, PerAlpha, true, false, "AssPr at alpha 0.5"}, &at_half<&Hota::ass_pr>},
    {{"HOTA_TP_05", Count, Summed, true, false, "TPs at alpha 0.5"}, &at_half<&Hota::tp>},
    {{"HOTA_FN_05", Count, Summed, false, false, "FNs at alpha 0.5"}, &at_half<&Hota::fn>},
    {{"HOTA_FP_05", Count, Summed, false, false, "FPs at alpha 0.5"}, &at_half<&Hota::fp>},
    stored_field<Hota, &Hota::hota0>(
        {"HOTA(0)", Fraction, PerAlpha, true, false, "HOTA at the lowest alpha"}),
    stored_field<Hota, &Hota::loc_a0>(
        {"LocA(0)", Fraction, PerAlpha, true, false, "LocA at the lowest alpha"}),
    stored_field<Hota, &Hota::hota_loc_a0>(
        {"HOTALocA(0)", Fraction, PerAlpha, true, false, "HOTA(0) * LocA(0)"}),
};

}  // namespace

double curve_mean(const AlphaArray& v) {
  // numpy's pairwise_sum for 8 <= n <= 128: eight running sums, combined as a tree, then the rest.
  double r[8];
  for (int j = 0; j < 8; ++j) r[j] = v[j];
  constexpr int kBlocked = kNumAlphas - kNumAlphas % 8;
  for (int i = 8; i < kBlocked; i += 8)
    for (int j = 0; j < 8; ++j) r[j] += v[i + j];
  double s = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
  for (int i = kBlocked; i < kNumAlphas; ++i) s += v[i];
  return s / kNumAlphas;
}

MetricTable<Hota> hota_table() {
  return {"hota", "TrackEval's HOTA family: HOTA, DetA, AssA, LocA, ... over alpha 0.05 ... 0.95",
          kFields};
}

std::span<const HotaCurve> hota_curves() {
  return kCurves;
}

double hota_alpha(int k) {
  return 0.05 + k * 0.05;
}

Hota evaluate_hota(const ClassSequenceData& data) {
  if (data.num_tracker_dets == 0) return unmatched_result(static_cast<double>(data.num_gt_dets), 0);
  if (data.num_gt_dets == 0) return unmatched_result(0, static_cast<double>(data.num_tracker_dets));
  const int ng = data.num_gt_ids, nt = data.num_tracker_ids;
  Matrix potential = Matrix::Zero(ng, nt);
  Eigen::VectorXd gt_count = Eigen::VectorXd::Zero(ng), tracker_count = Eigen::VectorXd::Zero(nt);

  // Global association: per frame each pair's similarity normalised like an IoU over the row
  // and column sums, accumulated per id pair.
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    const ScoreMatrix& sim = data.similarity[t];
    if (!gids.empty() && !tids.empty()) {
      const Eigen::VectorXd col_sum = sim.colwise().sum().transpose();
      const Eigen::VectorXd row_sum = sim.rowwise().sum();
      for (Eigen::Index i = 0; i < sim.rows(); ++i)
        for (Eigen::Index j = 0; j < sim.cols(); ++j) {
          const double denom = col_sum[j] + row_sum[i] - sim(i, j);
          if (denom > 0 + kEps) potential(gids[i], tids[j]) += sim(i, j) / denom;
        }
    }
    for (int g : gids) gt_count[g] += 1;
    for (int k : tids) tracker_count[k] += 1;
  }
  Matrix alignment(ng, nt);
  for (int i = 0; i < ng; ++i)
    for (int j = 0; j < nt; ++j)
      alignment(i, j) = potential(i, j) / (gt_count[i] + tracker_count[j] - potential(i, j));

  Hota r;
  // Every match at the lowest alpha as (id pair, similarity): the per-alpha match counts of
  // an id pair follow from them, and only pairs that matched at all are stored (19 dense
  // ng x nt count matrices would be most of the evaluation's memory).
  std::vector<PairMatch> matched;
  MinCostMatching solver;
  ScoreMatrix cost;
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    const double n_gt = static_cast<double>(gids.size()), n_tr = static_cast<double>(tids.size());
    if (gids.empty() || tids.empty()) {
      for (int a = 0; a < kNumAlphas; ++a) r.fp[a] += n_tr, r.fn[a] += n_gt;
      continue;
    }
    const ScoreMatrix& sim = data.similarity[t];
    cost.resize(sim.rows(), sim.cols());
    for (Eigen::Index i = 0; i < sim.rows(); ++i)
      for (Eigen::Index j = 0; j < sim.cols(); ++j)
        cost(i, j) = -(alignment(gids[i], tids[j]) * sim(i, j));
    const std::vector<AssignedPair>& pairs = solver.solve_nonzero(cost);
    for (int a = 0; a < kNumAlphas; ++a) {
      double num_matches = 0, loc_sum = 0;
      for (const AssignedPair& m : pairs) {
        const double s = sim(m.row, m.col);
        if (!(s >= kAlphaThresholds[a])) continue;
        num_matches += 1;
        loc_sum += s;
        if (a == 0) matched.push_back(PairMatch{gids[m.row], tids[m.col], s});
      }
      r.tp[a] += num_matches;
      r.fn[a] += n_gt - num_matches;
      r.fp[a] += n_tr - num_matches;
      r.loc_a[a] += loc_sum;
    }
  }

  // The association sums over id pairs in row-major order, as over the dense count matrices
  // (pairs that never matched add zero).
  std::sort(matched.begin(), matched.end(), [](const PairMatch& x, const PairMatch& y) {
    return std::tie(x.gt, x.tracker) < std::tie(y.gt, y.tracker);
  });
  AlphaArray ass_a{}, ass_re{}, ass_pr{};
  for (std::size_t begin = 0; begin < matched.size();) {
    const int i = matched[begin].gt, j = matched[begin].tracker;
    AlphaArray count{};
    std::size_t end = begin;
    for (; end < matched.size() && matched[end].gt == i && matched[end].tracker == j; ++end)
      for (int a = 0; a < kNumAlphas; ++a)
        if (matched[end].similarity >= kAlphaThresholds[a]) count[a] += 1;
    for (int a = 0; a < kNumAlphas; ++a) {
      const double m = count[a];
      ass_a[a] += m * (m / std::max(1.0, gt_count[i] + tracker_count[j] - m));
      ass_re[a] += m * (m / std::max(1.0, gt_count[i]));
      ass_pr[a] += m * (m / std::max(1.0, tracker_count[j]));
    }
    begin = end;
  }
  for (int a = 0; a < kNumAlphas; ++a) {
    const double tp = std::max(1.0, r.tp[a]);
    r.ass_a[a] = ass_a[a] / tp;
    r.ass_re[a] = ass_re[a] / tp;
    r.ass_pr[a] = ass_pr[a] / tp;
    r.loc_a[a] = std::max(1e-10, r.loc_a[a]) / std::max(1e-10, r.tp[a]);
  }
  finalise(r);
  return r;
}

Hota combine_hota(std::span<const Hota> parts) {
  Hota r;
  for (int a = 0; a < kNumAlphas; ++a) {
    double loc_weighted = 0;
    for (const Hota& p : parts) {
      r.tp[a] += p.tp[a], r.fn[a] += p.fn[a], r.fp[a] += p.fp[a];
      r.ass_a[a] += p.ass_a[a] * p.tp[a];
      r.ass_re[a] += p.ass_re[a] * p.tp[a];
      r.ass_pr[a] += p.ass_pr[a] * p.tp[a];
      loc_weighted += p.loc_a[a] * p.tp[a];
    }
    const double tp = std::max(1.0, r.tp[a]);
    r.ass_a[a] /= tp, r.ass_re[a] /= tp, r.ass_pr[a] /= tp;
    r.loc_a[a] = std::max(1e-10, loc_weighted) / std::max(1e-10, r.tp[a]);
  }
  finalise(r);
  return r;
}

Hota average_hota(std::span<const Hota> classes) {
  Hota r;
  if (classes.empty()) return r;
  const double n = static_cast<double>(classes.size());
  auto mean = [&](AlphaArray Hota::*field) {
    for (int a = 0; a < kNumAlphas; ++a) {
      double s = 0;
      for (const Hota& c : classes) s += (c.*field)[a];
      (r.*field)[a] = s / n;
    }
  };
  for (AlphaArray Hota::*f : {&Hota::hota, &Hota::det_a, &Hota::ass_a, &Hota::det_re, &Hota::det_pr,
                              &Hota::ass_re, &Hota::ass_pr, &Hota::loc_a, &Hota::owta})
    mean(f);
  for (const Hota& c : classes) {
    for (int a = 0; a < kNumAlphas; ++a) r.tp[a] += c.tp[a], r.fn[a] += c.fn[a], r.fp[a] += c.fp[a];
    r.hota0 += c.hota0, r.loc_a0 += c.loc_a0, r.hota_loc_a0 += c.hota_loc_a0;
  }
  r.hota0 /= n, r.loc_a0 /= n, r.hota_loc_a0 /= n;
  return r;
}

}  // namespace motbench
