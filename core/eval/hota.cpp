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

struct PairMatch {
  int gt = 0, tracker = 0;
  double similarity = 0;
};

// `items` stably sorted by `key` (values 0 ... keys - 1).
template <class T>
std::vector<T> stable_counting_sort(const std::vector<T>& items, std::size_t keys, int T::*key) {
  std::vector<std::size_t> start(keys + 1, 0);
  for (const T& x : items) ++start[static_cast<std::size_t>(x.*key) + 1];
  for (std::size_t k = 0; k < keys; ++k) start[k + 1] += start[k];
  std::vector<T> out(items.size());
  for (const T& x : items) out[start[static_cast<std::size_t>(x.*key)]++] = x;
  return out;
}

// HOTA's global alignment score of each (gt id, tracker id) pair — the pair's summed
// similarity, each frame's normalised like an IoU over its row and column sums (the
// "potential"), over the frames either id is in minus it — for every nonzero cell of every
// frame (ClassSequenceData::nonzero_cells): a dense ng x nt matrix would grow with the square
// of a scene's ids.
struct CellAlignment {
  std::vector<double> gt_count, tracker_count;  // frames each id is in
  std::vector<double> of_cell;                  // by index in nonzero_cells
};

CellAlignment cell_alignment(const ClassSequenceData& data) {
  CellAlignment a;
  a.gt_count.assign(static_cast<std::size_t>(data.num_gt_ids), 0);
  a.tracker_count.assign(static_cast<std::size_t>(data.num_tracker_ids), 0);
  // Every nonzero cell's contribution (0 where TrackEval's denominator is not positive); sorted
  // by id pair, then cell (frames in order), each pair's sum adds up as the dense accumulation
  // over frames does (zeros add nothing).
  struct Contribution {
    int gt, tracker;
    std::size_t cell;
    double value;
  };
  std::vector<Contribution> parts;
  parts.reserve(data.nonzero_cells.size());
  ScoreMatrix sim;  // a frame's matrix: its sums taken as over the dense matrix, bit for bit
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    const std::span<const AssignedPair> cells = data.nonzero(t);
    const std::span<const double> values = data.nonzero_value(t);
    if (!cells.empty()) {
      data.similarity(t, sim);
      const Eigen::VectorXd col_sum = sim.colwise().sum().transpose();
      const Eigen::VectorXd row_sum = sim.rowwise().sum();
      const std::size_t first = data.nonzero_begin(t);
      for (std::size_t k = 0; k < cells.size(); ++k) {
        const auto [i, j] = cells[k];
        const double denom = col_sum[j] + row_sum[i] - values[k];
        parts.push_back({gids[i], tids[j], first + k, denom > 0 + kEps ? values[k] / denom : 0.0});
      }
    }
    for (int g : gids) a.gt_count[static_cast<std::size_t>(g)] += 1;
    for (int k : tids) a.tracker_count[static_cast<std::size_t>(k)] += 1;
  }
  a.of_cell.resize(data.nonzero_cells.size());
  const auto alignment_of = [&](int g, int t, double potential) {
    return potential / (a.gt_count[static_cast<std::size_t>(g)] +
                        a.tracker_count[static_cast<std::size_t>(t)] - potential);
  };
  // Few ids: an ng x nt matrix of sums, cheaper than sorting (and not larger than a few times
  // the cells); many ids (dense scenes): the contributions sorted by id pair.
  const auto ng = static_cast<std::size_t>(data.num_gt_ids),
             nt = static_cast<std::size_t>(data.num_tracker_ids);
  if (ng * nt <= 4 * parts.size() + 65536) {
    std::vector<double> potential(ng * nt, 0.0);
    for (const Contribution& c : parts)
      potential[static_cast<std::size_t>(c.gt) * nt + static_cast<std::size_t>(c.tracker)] +=
          c.value;
    for (const Contribution& c : parts)
      a.of_cell[c.cell] = alignment_of(
          c.gt, c.tracker,
          potential[static_cast<std::size_t>(c.gt) * nt + static_cast<std::size_t>(c.tracker)]);
    return a;
  }
  // By id pair, cells in order: two stable counting sorts (by tracker id, then by gt id), linear
  // in the cells where a comparison sort was a fifth of a dense scene's HOTA.
  parts = stable_counting_sort(stable_counting_sort(parts, nt, &Contribution::tracker), ng,
                               &Contribution::gt);
  for (std::size_t begin = 0; begin < parts.size();) {
    const int g = parts[begin].gt, t = parts[begin].tracker;
    double potential = 0;
    std::size_t end = begin;
    for (; end < parts.size() && parts[end].gt == g && parts[end].tracker == t; ++end)
      potential += parts[end].value;
    const double alignment = alignment_of(g, t, potential);
    for (; begin < end; ++begin) a.of_cell[parts[begin].cell] = alignment;
  }
  return a;
}

// The similarity a match needs at each alpha (alpha - eps, as TrackEval compares).
const AlphaArray kAlphaThresholds = [] {
  AlphaArray t{};
  for (int a = 0; a < kNumAlphas; ++a) t[a] = hota_alpha(a) - kEps;
  return t;
}();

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
  const CellAlignment alignment = cell_alignment(data);
  Hota r;
  // Every match at the lowest alpha as (id pair, similarity): the per-alpha match counts of
  // an id pair follow from them, and only pairs that matched at all are stored (19 dense
  // ng x nt count matrices would be most of the evaluation's memory).
  std::vector<PairMatch> matched;
  MinCostMatching solver;
  std::vector<double> cost;        // of each nonzero cell of the frame
  std::vector<double> similarity;  // of each matched pair
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    const auto& gids = data.gt_ids[t];
    const auto& tids = data.tracker_ids[t];
    const double n_gt = static_cast<double>(gids.size()), n_tr = static_cast<double>(tids.size());
    if (gids.empty() || tids.empty()) {
      for (int a = 0; a < kNumAlphas; ++a) r.fp[a] += n_tr, r.fn[a] += n_gt;
      continue;
    }
    const std::span<const AssignedPair> cells = data.nonzero(t);
    const std::span<const double> values = data.nonzero_value(t);
    const double* cell_alignment = alignment.of_cell.data() + data.nonzero_begin(t);
    cost.resize(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) cost[k] = -(cell_alignment[k] * values[k]);
    // Every other cell costs -(alignment * 0).
    const std::vector<AssignedPair>& pairs = solver.solve_cells(
        static_cast<int>(gids.size()), static_cast<int>(tids.size()), cells, cost, -0.0);
    similarity.clear();
    for (const AssignedPair& m : pairs) similarity.push_back(data.similarity_at(t, m.row, m.col));
    for (int a = 0; a < kNumAlphas; ++a) {
      double num_matches = 0, loc_sum = 0;
      for (const AssignedPair& m : pairs) {
        const double s = similarity[&m - pairs.data()];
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
      ass_a[a] += m * (m / std::max(1.0, alignment.gt_count[i] + alignment.tracker_count[j] - m));
      ass_re[a] += m * (m / std::max(1.0, alignment.gt_count[i]));
      ass_pr[a] += m * (m / std::max(1.0, alignment.tracker_count[j]));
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
