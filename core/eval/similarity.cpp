#include "core/eval/similarity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

void fill_similarity(const EvalSimilarity& sim, const std::vector<const GroundTruthObject*>& gt,
                     const std::vector<const TrackedObject*>& tracks, ScoreMatrix& out) {
  const auto ng = static_cast<Eigen::Index>(gt.size()),
             nt = static_cast<Eigen::Index>(tracks.size());
  out.resize(ng, nt);
  if (ng == 0 || nt == 0) return;
  switch (sim.kind) {
    case SimilarityKind::ImageIou:
      for (Eigen::Index i = 0; i < ng; ++i) {
        const ImageBox& g = image_box_of(*gt[i], "ground-truth");
        for (Eigen::Index j = 0; j < nt; ++j)
          out(i, j) = image_box_iou(g, image_box_of(*tracks[j], "tracker"));
      }
      return;
    case SimilarityKind::CenterDistance:
      for (Eigen::Index i = 0; i < ng; ++i)
        for (Eigen::Index j = 0; j < nt; ++j)
          out(i, j) = center_similarity(gt[i]->box, tracks[j]->box, sim.zero_distance);
      return;
    case SimilarityKind::BevIou:
    case SimilarityKind::Iou3d: {
      std::vector<BevFootprint> tf(tracks.size());
      for (std::size_t j = 0; j < tracks.size(); ++j) tf[j] = BevFootprint::of(tracks[j]->box);
      for (Eigen::Index i = 0; i < ng; ++i) {
        const Box& g = gt[i]->box;
        const BevFootprint gf = BevFootprint::of(g);
        for (Eigen::Index j = 0; j < nt; ++j)
          out(i, j) = sim.kind == SimilarityKind::BevIou ? bev_iou(gf, tf[j])
                                                         : iou_3d(g, gf, tracks[j]->box, tf[j]);
      }
      return;
    }
  }
}

}  // namespace motbench

namespace motbench {

namespace {

// Relative widening of the extents a candidate must meet: pairs outside them are apart by more
// than their kernel's zero test by far more than rounding.
constexpr double kWiden = 1e-9;

Rect around(double x, double y, double half_extent) {
  const double r = half_extent * (1 + kWiden);
  return {x - r, y - r, x + r, y + r};
}

const Rect kEverywhere{
    -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};

double mean_width(const std::vector<Rect>& rects) {
  double sum = 0;
  for (const Rect& r : rects) sum += r.x_hi - r.x_lo;
  return rects.empty() ? 0 : sum / static_cast<double>(rects.size());
}

// Every image box is needed, as the dense fill reads them: the first missing one, in the
// dense fill's order, names the side.
void require_image_boxes(const std::vector<const GroundTruthObject*>& gt,
                         const std::vector<const TrackedObject*>& tracks) {
  image_box_of(*gt.front(), "ground-truth");
  for (const TrackedObject* t : tracks) image_box_of(*t, "tracker");
  for (const GroundTruthObject* g : gt) image_box_of(*g, "ground-truth");
}

// Indexes the tracker boxes' extents and sets the ground truth's query extents.
void index_tracks(const EvalSimilarity& sim, const std::vector<const GroundTruthObject*>& gt,
                  const std::vector<const TrackedObject*>& tracks, SimilarityBuffers& b) {
  std::vector<Rect>& rects = b.track_rects;
  std::vector<Rect>& queries = b.gt_rects;
  rects.clear(), queries.clear();
  switch (sim.kind) {
    case SimilarityKind::ImageIou:
      for (const TrackedObject* t : tracks) {
        const ImageBox& i = *t->image_box;
        rects.push_back({i.x1, i.y1, i.x2, i.y2});
      }
      for (const GroundTruthObject* g : gt) {
        const ImageBox& i = *g->image_box;
        queries.push_back({i.x1, i.y1, i.x2, i.y2});
      }
      break;
    case SimilarityKind::CenterDistance: {
      const bool bounded = sim.zero_distance > 0 && std::isfinite(sim.zero_distance);
      for (const TrackedObject* t : tracks)
        rects.push_back({t->box.x, t->box.y, t->box.x, t->box.y});
      for (const GroundTruthObject* g : gt)
        queries.push_back(bounded ? around(g->box.x, g->box.y, sim.zero_distance) : kEverywhere);
      break;
    }
    case SimilarityKind::BevIou:
    case SimilarityKind::Iou3d:
      b.track_footprints.resize(tracks.size());
      for (std::size_t j = 0; j < tracks.size(); ++j) {
        const BevFootprint& f = b.track_footprints[j] = BevFootprint::of(tracks[j]->box);
        rects.push_back(around(f.cx, f.cy, f.radius));
      }
      b.gt_footprints.resize(gt.size());
      for (std::size_t i = 0; i < gt.size(); ++i) {
        const BevFootprint& f = b.gt_footprints[i] = BevFootprint::of(gt[i]->box);
        queries.push_back(around(f.cx, f.cy, f.radius));
      }
      break;
  }
  b.tracks.build(rects, mean_width(queries));
}

}  // namespace

void fill_similarity(const EvalSimilarity& sim, const std::vector<const GroundTruthObject*>& gt,
                     const std::vector<const TrackedObject*>& tracks, SparseScoreMatrix& out,
                     SimilarityBuffers& b) {
  out.reset(static_cast<int>(gt.size()), static_cast<int>(tracks.size()));
  if (gt.empty() || tracks.empty()) return;
  if (sim.kind == SimilarityKind::ImageIou) require_image_boxes(gt, tracks);
  index_tracks(sim, gt, tracks, b);
  for (std::size_t i = 0; i < gt.size(); ++i) {
    b.candidates.clear();
    b.tracks.query(b.gt_rects[i], b.candidates);
    std::sort(b.candidates.begin(), b.candidates.end());
    const Box& g = gt[i]->box;
    for (int j : b.candidates) {
      const TrackedObject& t = *tracks[static_cast<std::size_t>(j)];
      double value = 0;
      switch (sim.kind) {
        case SimilarityKind::ImageIou:
          value = image_box_iou(*gt[i]->image_box, *t.image_box);
          break;
        case SimilarityKind::CenterDistance:
          value = center_similarity(g, t.box, sim.zero_distance);
          break;
        case SimilarityKind::BevIou:
          value = bev_iou(b.gt_footprints[i], b.track_footprints[static_cast<std::size_t>(j)]);
          break;
        case SimilarityKind::Iou3d:
          value =
              iou_3d(g, b.gt_footprints[i], t.box, b.track_footprints[static_cast<std::size_t>(j)]);
          break;
      }
      out.push(static_cast<int>(i), j, value);
    }
  }
}

}  // namespace motbench
