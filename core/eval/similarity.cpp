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
