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
  spans_.resize(static_cast<std::size_t>(ny_));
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

// A track's ellipses {f(dx, dy) <= q} of its pair-cost form f, q the level. A form that is not
// positive definite (or not finite) bounds nothing: its one "ellipse" is the whole plane.
struct CandidatePairs::Ellipses {
  explicit Ellipses(const BevForm& form)
      : f(form),
        det(f.xx * f.yy - f.xy * f.xy),
        bounded(f.xx > 0 && det > 0 && std::isfinite(f.xx) && std::isfinite(f.yy) &&
                std::isfinite(det)) {}

  // The level whose ellipse has the area of a disc of radius r: growing r by a cell adds about
  // a ring of cells, whatever the ellipse's elongation.
  double level(double r) const { return r * r * std::sqrt(det); }
  double half_width(double q) const { return bounded ? std::sqrt(q * f.yy / det) : kInfiniteCost; }
  double half_height(double q) const { return bounded ? std::sqrt(q * f.xx / det) : kInfiniteCost; }
  // The ellipse's x range over the offsets dy in [y_lo, y_hi]: its left boundary is convex and
  // its right one concave in dy, so each is extreme at the leftmost / rightmost point of the
  // ellipse or, when that lies outside the strip, at the strip's nearer edge.
  std::pair<double, double> x_range(double q, double y_lo, double y_hi) const {
    if (!bounded || !std::isfinite(q)) return {-kInfiniteCost, kInfiniteCost};
    const double extreme = f.xy * std::sqrt(q / (det * f.yy));  // dy of the leftmost point
    const auto x_at = [&](double dy, double side) {
      return (-f.xy * dy + side * std::sqrt(std::max(0.0, f.xx * q - det * dy * dy))) / f.xx;
    };
    return {x_at(std::clamp(extreme, y_lo, y_hi), -1), x_at(std::clamp(-extreme, y_lo, y_hi), 1)};
  }
  // The ellipse of level q lies in the disc of radius sqrt(q / smallest eigenvalue of f) and
  // holds the disc of radius sqrt(q / largest). Whether it holds the disc of radius `gate`:
  bool holds_disc(double q, double gate) const {
    return bounded && q >= gate * gate * eigenvalue(f, 1);
  }
  // The radius (of level()) below which the ellipses stay further than `distance` away.
  double radius_reaching(double distance) const {
    if (!bounded) return 0;
    return distance * std::sqrt(std::max(0.0, eigenvalue(f, -1))) / std::sqrt(std::sqrt(det));
  }

  BevForm f;
  double det;
  bool bounded;
};

bool CandidatePairs::collect_track(const Similarity& similarity, int t, const Box& box, int wanted,
                                   std::vector<PairCost>& out) {
  const double max_cost = similarity.max_cost();
  searched_ = {&similarity, t, box.x, box.y, similarity.track_gate(t), max_cost};
  seen_.clear();
  row_lo_ = 0, row_hi_ = -1, visited_cells_ = 0;
  // A pair's cost is computed only once some bound needs it.
  const auto cost_of = [&](Seen& p) {
    if (!p.known) p.cost = similarity.cost(t, p.detection), p.known = true;
    return p.cost;
  };
  const Ellipses e(similarity.pair_cost_form(t));
  // Before its ellipses meet the grid's rectangle there is nothing to visit.
  const double x1 = x0_ + cell_ * static_cast<double>(nx_);
  const double y1 = y0_ + cell_ * static_cast<double>(ny_);
  const double out_x = std::max({0.0, x0_ - box.x, box.x - x1});
  const double out_y = std::max({0.0, y0_ - box.y, box.y - y1});
  // A ring of cells a level while the ellipses are small, then a quarter more each: a few
  // levels to any extent (an ellipse holds every cell only once its short axis spans the grid).
  for (double r = e.radius_reaching(std::hypot(out_x, out_y));; r += std::max(cell_, r / 4)) {
    const double q = e.level(r);
    // A little more than the ellipse, for the rounding of it and of the cells' coordinates.
    visit_ellipse(e, q * (1 + 1e-6));
    if (!e.bounded || visited_cells_ == nx_ * ny_ || e.holds_disc(q, searched_.gate)) break;
    // No detection outside the ellipse has a bound, and so a cost, below its bound on the edge.
    const double bound = similarity.pair_cost_bound(t, std::sqrt(q / e.f.xx), 0);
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

void CandidatePairs::visit_ellipse(const Ellipses& e, double q) {
  const Searched& s = searched_;
  const double gate = std::isnan(s.gate) ? kInfiniteCost : s.gate;
  // The ellipse within the gate's square, and margins for rounding.
  const double w = std::min(e.half_width(q), gate), h = std::min(e.half_height(q), gate);
  const double mx = 1e-3 * cell_ + 1e-6 * w, my = 1e-3 * cell_ + 1e-6 * h;
  const long long j_lo = std::max(0LL, cell_coordinate(s.y - h - my, y0_, cell_));
  const long long j_hi = std::min(ny_ - 1, cell_coordinate(s.y + h + my, y0_, cell_));
  for (long long j = j_lo; j <= j_hi; ++j) {
    // The row's offsets, within the ellipse's height (a margin beyond it only visits more).
    const double row_y = y0_ + cell_ * static_cast<double>(j) - s.y;
    const double y_lo = std::max(-h, row_y) - my, y_hi = std::min(h, row_y + cell_) + my;
    if (y_lo > y_hi) continue;
    const auto [x_lo, x_hi] = e.x_range(q, y_lo, y_hi);
    visit_row(j, std::max(0LL, cell_coordinate(s.x + std::max(x_lo, -w) - mx, x0_, cell_)),
              std::min(nx_ - 1, cell_coordinate(s.x + std::min(x_hi, w) + mx, x0_, cell_)));
  }
}

void CandidatePairs::visit_row(long long j, long long i_lo, long long i_hi) {
  if (i_lo > i_hi) return;
  // Rows first reached start empty.
  if (row_lo_ > row_hi_) row_lo_ = row_hi_ = j, spans_[j] = Span{};
  while (j < row_lo_) spans_[--row_lo_] = Span{};
  while (j > row_hi_) spans_[++row_hi_] = Span{};
  Span& span = spans_[j];
  if (span.lo > span.hi) span = {i_lo, i_lo - 1};
  // Everything from the new ends to the visited span: the span stays one run of cells.
  for (long long i = i_lo; i < span.lo; ++i) visit_cell(j * nx_ + i);
  for (long long i = span.hi + 1; i <= i_hi; ++i) visit_cell(j * nx_ + i);
  span = {std::min(span.lo, i_lo), std::max(span.hi, i_hi)};
}

void CandidatePairs::visit_cell(long long c) {
  const Searched& s = searched_;
  ++visited_cells_;
  for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
    const int d = cell_detections_[k];
    const double dx = detections_[d].box.x - s.x, dy = detections_[d].box.y - s.y;
    if (std::isfinite(s.gate) && dx * dx + dy * dy > s.gate * s.gate) continue;
    const double least = s.similarity->pair_cost_bound(s.t, dx, dy);
    if (least <= s.max_cost) seen_.push_back({d, least, 0, false});
  }
}

}  // namespace motbench
