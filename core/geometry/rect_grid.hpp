#pragma once
// RectGrid: a static index of axis-aligned rectangles in the plane (BEV extents of boxes, image
// boxes, points), answering "which rectangles meet this one" in time proportional to the cells
// visited and the rectangles found rather than to how many are indexed. It is what keeps the
// evaluator's similarities and the trackers' gates linear in the number of objects of a frame.

#include <cstdint>
#include <span>
#include <vector>

namespace motbench {

// Closed: a rectangle with lo == hi is a segment or a point, and touching rectangles meet.
struct Rect {
  double x_lo = 0, y_lo = 0, x_hi = 0, y_hi = 0;

  bool meets(const Rect& o) const {
    return x_lo <= o.x_hi && o.x_lo <= x_hi && y_lo <= o.y_hi && o.y_lo <= y_hi;
  }
};

class RectGrid {
 public:
  // Indexes `rects` (their indices 0 … n-1). `typical_query_extent` is the usual width of a
  // query; the cell side is the larger of it and the largest indexed extent, so that a query
  // visits a few cells. Non-finite or astronomically large coordinates make every query a scan
  // of all rectangles (still exact).
  void build(std::span<const Rect> rects, double typical_query_extent);

  // Appends to `out` the index of every indexed rectangle that meets `q`, each once, in no
  // particular order. A non-finite `q` is allowed (an infinite one meets everything finite).
  void query(const Rect& q, std::vector<int>& out) const;

 private:
  struct Entry {
    std::int64_t cx = 0, cy = 0;  // cell of the rectangle's low corner
    int index = 0;
  };
  void scan_all(const Rect& q, std::vector<int>& out) const;

  std::vector<Rect> rects_;
  std::vector<Entry> entries_;  // by (cx, cy, index)
  double cell_ = 1;
  double max_width_ = 0, max_height_ = 0;
  bool scan_only_ = false;
};

}  // namespace motbench
