#include "core/eval/similarity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "core/geometry/overlap.hpp"

namespace motbench {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

double intersection_area(const ImageBox& a, const ImageBox& b) {
  const double w = std::max(std::min(a.x2, b.x2) - std::max(a.x1, b.x1), 0.0);
  const double h = std::max(std::min(a.y2, b.y2) - std::max(a.y1, b.y1), 0.0);
  return w * h;
}

template <class T>
const ImageBox& image_box_of(const T& object, const char* side) {
  if (!object.image_box)
    throw std::invalid_argument(std::string("2d-iou similarity needs image boxes, but a ") + side +
                                " object has none");
  return *object.image_box;
}

// BEV centre distance computed as sqrt(dx^2 + dy^2), the way numpy's norm does (not hypot), so
// that distances near a threshold round the same way.
double center_similarity(const Box& a, const Box& b, double zero_distance) {
  const double d[2] = {a.x, a.y};
  const double e[2] = {b.x, b.y};
  return euclidean_similarity(d, e, 2, zero_distance);
}

}  // namespace

std::string_view similarity_name(SimilarityKind kind) {
  switch (kind) {
    case SimilarityKind::ImageIou:
      return "2d-iou";
    case SimilarityKind::BevIou:
      return "bev-iou";
    case SimilarityKind::Iou3d:
      return "3d-iou";
    case SimilarityKind::CenterDistance:
      return "center-dist";
  }
  return "2d-iou";
}

std::optional<SimilarityKind> parse_similarity(std::string_view name) {
  for (SimilarityKind k : {SimilarityKind::ImageIou, SimilarityKind::BevIou, SimilarityKind::Iou3d,
                           SimilarityKind::CenterDistance})
    if (similarity_name(k) == name) return k;
  return std::nullopt;
}

double image_box_iou(const ImageBox& a, const ImageBox& b) {
  const double inter = intersection_area(a, b);
  const double area_a = a.area(), area_b = b.area();
  const double uni = area_a + area_b - inter;
  if (area_a <= kEps || area_b <= kEps || uni <= kEps) return 0.0;
  return inter / uni;
}

double image_box_ioa(const ImageBox& a, const ImageBox& region) {
  const double area_a = a.area();
  if (!(area_a > kEps)) return 0.0;
  return intersection_area(a, region) / area_a;
}

double euclidean_similarity(const double* a, const double* b, int n, double zero_distance) {
  double sq = 0;
  for (int k = 0; k < n; ++k) sq += (a[k] - b[k]) * (a[k] - b[k]);
  return std::max(0.0, 1.0 - std::sqrt(sq) / zero_distance);
}

namespace {

// Every pair: the reference computation, and what fill_similarity does for small frames or
// when the window's zeros are not guaranteed.
template <class Cell>
void fill_every_pair(Eigen::Index ng, Eigen::Index nt, std::vector<AssignedPair>& nonzero,
                     std::vector<double>& values, Cell cell) {
  for (Eigen::Index i = 0; i < ng; ++i)
    for (Eigen::Index j = 0; j < nt; ++j)
      if (const double v = cell(i, j); v != 0) {
        nonzero.push_back({static_cast<int>(i), static_cast<int>(j)});
        values.push_back(v);
      }
}

// Where a box sits for the search (a centre) and how far from it, along x and along y, the
// other side's centres can lie and still give a nonzero similarity (the gt side's reach; of a
// tracker box only the centre is read, and whether it is finite).
struct Reach {
  double x = 0, y = 0, reach_x = 0, reach_y = 0;
};

// One gt's cells, reused across rows and calls (one per thread: evaluation runs in parallel).
std::vector<std::pair<int, double>>& row_scratch() {
  thread_local std::vector<std::pair<int, double>> row;
  return row;
}

// Only the pairs whose tracker centre lies within the gt's reach (the others are 0, which the
// caller guarantees): tracker centres sorted by (column of width >= every reach_x, y), three
// columns and a y range searched per gt. False (nothing written) when a coordinate is too large
// for a column number.
template <class Cell>
bool fill_within_reach(const std::vector<Reach>& gt, const std::vector<Reach>& tracks,
                       std::vector<AssignedPair>& nonzero, std::vector<double>& values, Cell cell) {
  double width = 1e-9;
  for (const Reach& g : gt) width = std::max(width, g.reach_x);
  const auto column = [width](double x) { return std::floor(x / width); };
  for (const auto* side : {&gt, &tracks})
    for (const Reach& r : *side)
      if (!(std::abs(column(r.x)) < 1e15)) return false;
  std::vector<std::tuple<double, double, Eigen::Index>> sorted(tracks.size());
  for (std::size_t j = 0; j < tracks.size(); ++j)
    sorted[j] = {column(tracks[j].x), tracks[j].y, static_cast<Eigen::Index>(j)};
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::pair<int, double>>& row = row_scratch();
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const Reach& g = gt[i];
    row.clear();
    for (double c = column(g.x) - 1; c <= column(g.x) + 1; ++c) {
      auto it = std::lower_bound(sorted.begin(), sorted.end(),
                                 std::tuple{c, g.y - g.reach_y, Eigen::Index{-1}});
      for (; it != sorted.end() && std::get<0>(*it) == c && std::get<1>(*it) <= g.y + g.reach_y;
           ++it) {
        const Eigen::Index j = std::get<2>(*it);
        if (std::abs(tracks[static_cast<std::size_t>(j)].x - g.x) > g.reach_x) continue;
        if (const double v = cell(static_cast<Eigen::Index>(i), j); v != 0)
          row.emplace_back(static_cast<int>(j), v);
      }
    }
    std::sort(row.begin(), row.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [j, v] : row) {
      nonzero.push_back({static_cast<int>(i), j});
      values.push_back(v);
    }
  }
  return true;
}

// A margin far above the rounding of the window's bounds, so no pair of non-zero similarity
// falls outside: the window only needs to hold them, extra pairs are computed exactly.
double widened(double reach, double position) {
  return reach + 1e-9 * (std::abs(reach) + std::abs(position)) + 1e-12;
}

}  // namespace

void fill_similarity(const EvalSimilarity& sim, const std::vector<const GroundTruthObject*>& gt,
                     const std::vector<const TrackedObject*>& tracks, ScoreMatrix& out,
                     std::vector<AssignedPair>& nonzero) {
  std::vector<double> values;
  fill_similarity_cells(sim, gt, tracks, nonzero, values);
  out.setZero(static_cast<Eigen::Index>(gt.size()), static_cast<Eigen::Index>(tracks.size()));
  for (std::size_t k = 0; k < nonzero.size(); ++k) out(nonzero[k].row, nonzero[k].col) = values[k];
}

void fill_similarity_cells(const EvalSimilarity& sim,
                           const std::vector<const GroundTruthObject*>& gt,
                           const std::vector<const TrackedObject*>& tracks,
                           std::vector<AssignedPair>& nonzero, std::vector<double>& values) {
  const auto ng = static_cast<Eigen::Index>(gt.size()),
             nt = static_cast<Eigen::Index>(tracks.size());
  nonzero.clear();
  values.clear();
  if (ng == 0 || nt == 0) return;
  const bool windowed = static_cast<std::size_t>(ng * nt) >= sim.windowed_from_cells;
  // Each side's search points and reaches, or nullopt when one is not finite (then every pair).
  const auto reaches = [](const auto& objects, auto reach_of) -> std::optional<std::vector<Reach>> {
    std::vector<Reach> out;
    for (std::size_t k = 0; k < objects.size(); ++k) {
      const Reach r = reach_of(*objects[k], k);
      if (!std::isfinite(r.x + r.y + r.reach_x + r.reach_y)) return std::nullopt;
      out.push_back(r);
    }
    return out;
  };
  const auto fill = [&](auto cell, auto gt_reach, auto track_reach) {
    if (windowed) {
      const auto g = reaches(gt, gt_reach);
      const auto t = g ? reaches(tracks, track_reach) : std::nullopt;
      if (t && fill_within_reach(*g, *t, nonzero, values, cell)) return;
    }
    fill_every_pair(ng, nt, nonzero, values, cell);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  switch (sim.kind) {
    case SimilarityKind::ImageIou: {
      // The error every-pair order meets first: the first gt, then the trackers, then the rest.
      image_box_of(*gt[0], "ground-truth");
      for (const auto* t : tracks) image_box_of(*t, "tracker");
      for (const auto* g : gt) image_box_of(*g, "ground-truth");
      // Boxes whose centres are further apart than half their widths (heights) together do not
      // intersect: IoU 0 (and 0 for boxes without area). Inverted boxes: every pair.
      double half_w = 0, half_h = 0;
      for (const auto* t : tracks) {
        const ImageBox& b = *t->image_box;
        half_w = std::max(half_w, (b.x2 - b.x1) / 2), half_h = std::max(half_h, (b.y2 - b.y1) / 2);
      }
      const auto at = [&](const auto& o, double extra_w, double extra_h) {
        const ImageBox& b = *o.image_box;
        if (b.x2 < b.x1 || b.y2 < b.y1) return Reach{nan, nan, nan, nan};
        const double cx = (b.x1 + b.x2) / 2, cy = (b.y1 + b.y2) / 2;
        return Reach{cx, cy, widened((b.x2 - b.x1) / 2 + extra_w, cx),
                     widened((b.y2 - b.y1) / 2 + extra_h, cy)};
      };
      return fill(
          [&](Eigen::Index i, Eigen::Index j) {
            return image_box_iou(*gt[i]->image_box, *tracks[j]->image_box);
          },
          [&](const auto& o, std::size_t) { return at(o, half_w, half_h); },
          [&](const auto& o, std::size_t) { return at(o, 0, 0); });
    }
    case SimilarityKind::CenterDistance: {
      // Centres further apart along x or y than d0 are further apart than d0: similarity 0.
      const double d0 = sim.zero_distance > 0 ? sim.zero_distance : nan;
      const auto at = [&](const auto& o, std::size_t) {
        return Reach{o.box.x, o.box.y, widened(d0, o.box.x), widened(d0, o.box.y)};
      };
      return fill(
          [&](Eigen::Index i, Eigen::Index j) {
            return center_similarity(gt[i]->box, tracks[j]->box, sim.zero_distance);
          },
          at, at);
    }
    case SimilarityKind::BevIou:
    case SimilarityKind::Iou3d: {
      // Footprints whose centres are further apart than their half diagonals together do not
      // intersect: IoU 0 — when every box has a positive area and volume, else 0 / 0 stays
      // what every pair gives.
      std::vector<BevFootprint> tf(tracks.size());
      for (std::size_t j = 0; j < tracks.size(); ++j) tf[j] = BevFootprint::of(tracks[j]->box);
      std::vector<BevFootprint> gf(gt.size());
      for (std::size_t i = 0; i < gt.size(); ++i) gf[i] = BevFootprint::of(gt[i]->box);
      double widest = 0;
      for (const BevFootprint& f : tf) widest = std::max(widest, f.radius);
      const auto at = [&](const auto& o, double radius) {
        const Box& b = o.box;
        if (!(b.l * b.w > 0 && b.h > 0)) return Reach{nan, nan, nan, nan};
        return Reach{b.x, b.y, widened(radius, b.x), widened(radius, b.y)};
      };
      return fill(
          [&](Eigen::Index i, Eigen::Index j) {
            return sim.kind == SimilarityKind::BevIou
                       ? bev_iou(gf[i], tf[j])
                       : iou_3d(gt[i]->box, gf[i], tracks[j]->box, tf[j]);
          },
          [&](const auto& o, std::size_t i) { return at(o, gf[i].radius + widest); },
          [&](const auto& o, std::size_t) { return at(o, 0); });
    }
  }
}

}  // namespace motbench
