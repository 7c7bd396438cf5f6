#include "core/geometry/rect_grid.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace motbench {

namespace {

// Cell indices stay far from the int64 range and exact in a double.
constexpr double kMaxCellIndex = 1e15;

bool cell_index(double coordinate, double cell, std::int64_t& out) {
  const double c = std::floor(coordinate / cell);
  if (!(std::abs(c) < kMaxCellIndex)) return false;
  out = static_cast<std::int64_t>(c);
  return true;
}

}  // namespace

void RectGrid::build(std::span<const Rect> rects, double typical_query_extent) {
  rects_.assign(rects.begin(), rects.end());
  entries_.clear();
  max_width_ = max_height_ = 0;
  scan_only_ = false;
  for (const Rect& r : rects_) {
    max_width_ = std::max(max_width_, r.x_hi - r.x_lo);
    max_height_ = std::max(max_height_, r.y_hi - r.y_lo);
  }
  cell_ = std::max({max_width_, max_height_, typical_query_extent});
  if (!(cell_ > 0) || !std::isfinite(cell_)) cell_ = 1;
  entries_.reserve(rects_.size());
  for (std::size_t k = 0; k < rects_.size(); ++k) {
    Entry e{0, 0, static_cast<int>(k)};
    if (!cell_index(rects_[k].x_lo, cell_, e.cx) || !cell_index(rects_[k].y_lo, cell_, e.cy) ||
        !std::isfinite(rects_[k].x_hi) || !std::isfinite(rects_[k].y_hi)) {
      scan_only_ = true;
      return;
    }
    entries_.push_back(e);
  }
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.cx, a.cy, a.index) < std::tie(b.cx, b.cy, b.index);
  });
}

void RectGrid::scan_all(const Rect& q, std::vector<int>& out) const {
  for (std::size_t k = 0; k < rects_.size(); ++k)
    if (rects_[k].meets(q)) out.push_back(static_cast<int>(k));
}

void RectGrid::query(const Rect& q, std::vector<int>& out) const {
  // A rectangle meeting q has its low corner in [q.lo - largest extent, q.hi].
  std::int64_t cx_lo = 0, cx_hi = 0, cy_lo = 0, cy_hi = 0;
  if (scan_only_ || !cell_index(q.x_lo - max_width_, cell_, cx_lo) ||
      !cell_index(q.x_hi, cell_, cx_hi) || !cell_index(q.y_lo - max_height_, cell_, cy_lo) ||
      !cell_index(q.y_hi, cell_, cy_hi) ||
      cx_hi - cx_lo >= static_cast<std::int64_t>(entries_.size())) {
    scan_all(q, out);
    return;
  }
  for (std::int64_t cx = cx_lo; cx <= cx_hi; ++cx) {
    auto it = std::lower_bound(
        entries_.begin(), entries_.end(), Entry{cx, cy_lo, 0},
        [](const Entry& a, const Entry& b) { return std::tie(a.cx, a.cy) < std::tie(b.cx, b.cy); });
    for (; it != entries_.end() && it->cx == cx && it->cy <= cy_hi; ++it)
      if (rects_[static_cast<std::size_t>(it->index)].meets(q)) out.push_back(it->index);
  }
}

}  // namespace motbench
