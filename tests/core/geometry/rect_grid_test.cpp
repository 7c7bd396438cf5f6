// RectGrid against testing every rectangle: random rectangles of mixed sizes (points, slivers,
// a few large ones), queries of every size, an infinite query and coordinates too large for
// cell indices; every meeting rectangle found exactly once.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "core/geometry/rect_grid.hpp"

namespace motbench {
namespace {

std::vector<int> brute_force(const std::vector<Rect>& rects, const Rect& q) {
  std::vector<int> out;
  for (std::size_t k = 0; k < rects.size(); ++k)
    if (rects[k].meets(q)) out.push_back(static_cast<int>(k));
  return out;
}

Rect random_rect(std::mt19937& rng, double span, double max_size) {
  std::uniform_real_distribution<double> u(0, 1);
  const double x = span * u(rng), y = span * u(rng);
  const double w = u(rng) < 0.2 ? 0 : max_size * u(rng) * u(rng);
  const double h = u(rng) < 0.2 ? 0 : max_size * u(rng) * u(rng);
  return {x, y, x + w, y + h};
}

TEST(RectGrid, FindsExactlyTheRectanglesThatMeetTheQuery) {
  std::mt19937 rng(7);
  RectGrid grid;
  std::vector<int> found;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 200; ++trial) {
    const int n = static_cast<int>(rng() % 300);
    const double span = trial % 10 == 0 ? 1e17 : 200.0;  // 1e17: beyond the cell indices
    std::vector<Rect> rects;
    for (int k = 0; k < n; ++k) rects.push_back(random_rect(rng, span, trial % 3 == 0 ? 60 : 6));
    grid.build(rects, static_cast<double>(rng() % 20));
    for (int q = 0; q < 30; ++q) {
      Rect query = random_rect(rng, span, q % 5 == 0 ? 100 : 8);
      if (q == 0) query = Rect{-kInf, -kInf, kInf, kInf};
      found.clear();
      grid.query(query, found);
      std::sort(found.begin(), found.end());
      ASSERT_EQ(found, brute_force(rects, query)) << "trial " << trial << " query " << q;
    }
  }
}

TEST(RectGrid, TouchingRectanglesMeet) {
  RectGrid grid;
  const std::vector<Rect> rects{{0, 0, 1, 1}, {2, 2, 2, 2}};
  grid.build(rects, 1);
  std::vector<int> found;
  grid.query(Rect{1, 1, 2, 2}, found);
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<int>{0, 1}));
  found.clear();
  grid.query(Rect{1.5, 0, 1.9, 1.9}, found);
  EXPECT_TRUE(found.empty());
}

}  // namespace
}  // namespace motbench
