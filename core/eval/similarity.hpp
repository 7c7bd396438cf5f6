#pragma once
// The similarity between ground-truth and tracker boxes that every metric matches on: TrackEval's
// 2D image-box IoU, or the 3D ones added on top of it (BEV IoU, 3D IoU, BEV centre distance
// turned into max(0, 1 - d / d0)), computed in the tracking frame.

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "core/data/sequence.hpp"
#include "core/eval/score_matrix.hpp"

namespace motbench {

enum class SimilarityKind { ImageIou, BevIou, Iou3d, CenterDistance };

struct EvalSimilarity {
  SimilarityKind kind = SimilarityKind::ImageIou;
  double zero_distance = 2.0;  // metres, centre distance only: similarity 0 at this distance
  // Frames of at least this many cells compute only the pairs that can be nonzero (same
  // results; KITTI-sized frames keep every pair, which measured cheaper there: README "Dense
  // scenes"). 0: every frame; SIZE_MAX: none (tests).
  std::size_t windowed_from_cells = 1024;
};

// "2d-iou", "bev-iou", "3d-iou", "center-dist".
std::string_view similarity_name(SimilarityKind kind);
std::optional<SimilarityKind> parse_similarity(std::string_view name);

// TrackEval's `_calculate_box_ious` for one pair: 0 when either box or the union has no area.
double image_box_iou(const ImageBox& a, const ImageBox& b);
// Intersection over the area of `a` (0 when `a` has no area): how much of `a` lies in `region`.
double image_box_ioa(const ImageBox& a, const ImageBox& region);
// TrackEval's Euclidean similarity max(0, 1 - |a - b| / zero_distance) between two vectors.
double euclidean_similarity(const double* a, const double* b, int n, double zero_distance);

// gt.size() x tracks.size() similarities into `out`, and its cells that are not 0 (by row, then
// column) into `nonzero`. In a large frame only the pairs that can be nonzero are computed
// (boxes that can overlap, centres within d0: tracker centres sorted by column and y, searched
// around each gt); the others are exactly the 0 computing them gives. Image-box similarity
// needs the image box of every object and throws std::invalid_argument naming the side that
// lacks one.
void fill_similarity(const EvalSimilarity& sim, const std::vector<const GroundTruthObject*>& gt,
                     const std::vector<const TrackedObject*>& tracks, ScoreMatrix& out,
                     std::vector<AssignedPair>& nonzero);
// The same without the matrix: the nonzero cells (by row, then column) and their values.
void fill_similarity_cells(const EvalSimilarity& sim,
                           const std::vector<const GroundTruthObject*>& gt,
                           const std::vector<const TrackedObject*>& tracks,
                           std::vector<AssignedPair>& nonzero, std::vector<double>& values);

}  // namespace motbench
