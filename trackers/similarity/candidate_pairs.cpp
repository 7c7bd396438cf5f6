#include "trackers/similarity/candidate_pairs.hpp"

#include <algorithm>
#include <cmath>

namespace motbench {

void CandidatePairs::collect(const Similarity& similarity, std::span<const Track* const> tracks,
                             std::span<const Detection> detections, bool gate, bool all_pairs,
                             std::vector<PairCost>& out) {
  out.clear();
  const std::size_t n = tracks.size();
  const double max_cost = similarity.max_cost();
  if (all_pairs || !gate) {
    for (std::size_t t = 0; t < n; ++t)
      for (std::size_t d = 0; d < detections.size(); ++d) {
        const double cost = all_pairs ? similarity.full_cost(t, d) : similarity.cost(t, d);
        if (all_pairs || cost <= max_cost)
          out.push_back({static_cast<int>(t), static_cast<int>(d), cost});
      }
    return;
  }
  // Gate sweep: detections sorted by x; each track looks only at the x window its gate allows.
  by_x_.resize(detections.size());
  for (std::size_t d = 0; d < detections.size(); ++d) by_x_[d] = static_cast<int>(d);
  std::sort(by_x_.begin(), by_x_.end(), [&](int a, int b) {
    return detections[a].box.x < detections[b].box.x ||
           (detections[a].box.x == detections[b].box.x && a < b);
  });
  double max_detection_gate = 0;
  for (std::size_t d = 0; d < detections.size(); ++d)
    max_detection_gate = std::max(max_detection_gate, similarity.detection_gate(d));
  for (std::size_t t = 0; t < n; ++t) {
    const Box& tb = tracks[t]->box;
    const double tg = similarity.track_gate(t);
    const double reach = tg + max_detection_gate;
    auto first = by_x_.begin(), last = by_x_.end();
    if (std::isfinite(reach)) {
      first = std::lower_bound(first, last, tb.x - reach,
                               [&](int d, double x) { return detections[d].box.x < x; });
      last = std::upper_bound(first, last, tb.x + reach,
                              [&](double x, int d) { return x < detections[d].box.x; });
    }
    for (auto it = first; it != last; ++it) {
      const int d = *it;
      const double r = tg + similarity.detection_gate(d);
      const double dx = detections[d].box.x - tb.x, dy = detections[d].box.y - tb.y;
      if (std::isfinite(r) && dx * dx + dy * dy > r * r) continue;
      const double cost = similarity.cost(t, d);
      if (cost <= max_cost) out.push_back({static_cast<int>(t), d, cost});
    }
  }
  std::sort(out.begin(), out.end(), [](const PairCost& a, const PairCost& b) {
    return a.track < b.track || (a.track == b.track && a.detection < b.detection);
  });
}

bool CandidatePairs::can_collect_cheapest(const Similarity& similarity,
                                          std::span<const Track* const> tracks,
                                          std::span<const Detection> detections) const {
  if (!similarity.has_cost_bound()) return false;
  for (std::size_t d = 0; d < detections.size(); ++d)
    if (similarity.detection_gate(d) != 0 || !std::isfinite(detections[d].box.x) ||
        !std::isfinite(detections[d].box.y))
      return false;
  return std::all_of(tracks.begin(), tracks.end(), [](const Track* t) {
    return std::isfinite(t->box.x) && std::isfinite(t->box.y);
  });
}

void CandidatePairs::index(std::span<const Detection> detections) {
  detections_ = detections;
  const auto [min_x, max_x] =
      std::minmax_element(detections.begin(), detections.end(),
                          [](const Detection& a, const Detection& b) { return a.box.x < b.box.x; });
  const auto [min_y, max_y] =
      std::minmax_element(detections.begin(), detections.end(),
                          [](const Detection& a, const Detection& b) { return a.box.y < b.box.y; });
  x0_ = min_x->box.x;
  y0_ = min_y->box.y;
  const double ex = max_x->box.x - x0_, ey = max_y->box.y - y0_;
  const double n = static_cast<double>(detections.size());
  // About four detections a cell where they spread over an area; at most n cells along a line.
  cell_ = std::max(2 * std::sqrt(ex * ey / n), std::max(ex, ey) / n);
  if (!(cell_ > 0) || !std::isfinite(cell_)) cell_ = 1;
  nx_ = static_cast<long long>(ex / cell_) + 1;
  ny_ = static_cast<long long>(ey / cell_) + 1;
  const auto cell_of = [&](const Detection& d) {
    const long long i = std::min(nx_ - 1, static_cast<long long>((d.box.x - x0_) / cell_));
    const long long j = std::min(ny_ - 1, static_cast<long long>((d.box.y - y0_) / cell_));
    return j * nx_ + i;
  };
  cell_start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  for (const Detection& d : detections) ++cell_start_[cell_of(d) + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_detections_.resize(detections.size());
  std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t d = 0; d < detections.size(); ++d)
    cell_detections_[next[cell_of(detections[d])]++] = static_cast<int>(d);
}

void CandidatePairs::collect_cheapest(const Similarity& similarity,
                                      std::span<const Track* const> tracks,
                                      std::span<const int> wanted, std::vector<PairCost>& out,
                                      std::vector<char>& cut) {
  cut.assign(tracks.size(), 0);
  for (std::size_t t = 0; t < tracks.size(); ++t)
    if (wanted[t] > 0)
      cut[t] = collect_track(similarity, static_cast<int>(t), tracks[t]->box, wanted[t], out);
}

namespace {

// The cell coordinate of `v`, kept far from overflow for centres far off the grid.
long long cell_coordinate(double v, double origin, double cell) {
  return static_cast<long long>(std::clamp(std::floor((v - origin) / cell), -1e15, 1e15));
}

}  // namespace

bool CandidatePairs::collect_track(const Similarity& similarity, int t, const Box& box, int wanted,
                                   std::vector<PairCost>& out) {
  const double max_cost = similarity.max_cost();
  const double gate = similarity.track_gate(t);
  const long long cx = cell_coordinate(box.x, x0_, cell_);
  const long long cy = cell_coordinate(box.y, y0_, cell_);
  seen_.clear();
  const auto visit = [&](long long i, long long j) {
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
    const std::size_t c = static_cast<std::size_t>(j * nx_ + i);
    for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const int d = cell_detections_[k];
      const double dx = detections_[d].box.x - box.x, dy = detections_[d].box.y - box.y;
      if (std::isfinite(gate) && dx * dx + dy * dy > gate * gate) continue;
      const double least = similarity.pair_cost_bound(t, dx, dy);
      if (least <= max_cost) seen_.push_back({d, least, 0, false});
    }
  };
  // A pair's cost is computed only once some bound needs it.
  const auto cost_of = [&](Seen& p) {
    if (!p.known) p.cost = similarity.cost(t, p.detection), p.known = true;
    return p.cost;
  };
  // Rings of cells at Chebyshev distance r around the track's cell; before the first ring that
  // meets the grid there is nothing, after the last one everything has been seen.
  const long long first_ring = std::max({0LL, -cx, cx - (nx_ - 1), -cy, cy - (ny_ - 1)});
  const long long last_ring =
      std::max({std::abs(cx), std::abs(cx - (nx_ - 1)), std::abs(cy), std::abs(cy - (ny_ - 1))});
  for (long long r = first_ring; r <= last_ring; ++r) {
    if ((static_cast<double>(r) - 1 - 1e-3) * cell_ > gate) break;  // beyond the gate from here
    if (r == 0) visit(cx, cy);
    for (const long long j : {cy - r, cy + r})
      for (long long i = std::max(0LL, cx - r); r > 0 && i <= std::min(nx_ - 1, cx + r); ++i)
        visit(i, j);
    for (const long long i : {cx - r, cx + r})
      for (long long j = std::max(0LL, cy - r + 1); j <= std::min(ny_ - 1, cy + r - 1); ++j)
        visit(i, j);
    if (r == last_ring) break;
    // Every detection not yet seen is at least r cells away (less a margin for the rounding of
    // the cell coordinates), so no pair of it costs less than `bound`.
    const double radius = (static_cast<double>(r) - 1e-3) * cell_;
    if (radius > gate) break;
    const double bound = similarity.cost_bound(t, std::max(0.0, radius));
    if (bound > max_cost) break;
    // A pair whose own bound reaches `bound` costs at least that: it needs no cost.
    const auto cheaper = std::count_if(
        seen_.begin(), seen_.end(), [&](Seen& p) { return p.least < bound && cost_of(p) < bound; });
    if (cheaper >= wanted) {
      for (const Seen& p : seen_)
        if (p.least < bound && p.cost < bound) out.push_back({t, p.detection, p.cost});
      return true;
    }
  }
  for (Seen& p : seen_)
    if (cost_of(p) <= max_cost) out.push_back({t, p.detection, p.cost});
  return false;
}

}  // namespace motbench
