// fill_similarity's candidate pairs (a search by column and y) against every pair computed: on
// random dense scenes, with pairs exactly at the reach (centres d0 apart along x, footprints whose
// half diagonals just touch) and degenerate boxes, each similarity kind gives the same matrix,
// bit for bit, and lists exactly its nonzero cells.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/eval/similarity.hpp"

namespace motbench {
namespace {

struct Scene {
  std::vector<GroundTruthObject> gt;
  std::vector<TrackedObject> tracks;
};

template <class Object>
Object random_object(std::mt19937& rng, double extent) {
  std::uniform_real_distribution<double> pos(-extent, extent), size(0.3, 5.0), yaw(-3.2, 3.2);
  Object o;
  o.box = Box{pos(rng),        pos(rng),        pos(rng) * 0.05, size(rng),
              size(rng) * 0.5, size(rng) * 0.4, yaw(rng)};
  const double u = pos(rng) * 10, v = pos(rng) * 3;
  o.image_box = ImageBox{u, v, u + size(rng) * 20, v + size(rng) * 10};
  return o;
}

Scene random_scene(std::mt19937& rng, int ng, int nt, double extent) {
  Scene s;
  for (int i = 0; i < ng; ++i) s.gt.push_back(random_object<GroundTruthObject>(rng, extent));
  for (int j = 0; j < nt; ++j) s.tracks.push_back(random_object<TrackedObject>(rng, extent));
  return s;
}

// Both ways of one kind: the matrices' bytes equal, the nonzero list that of the matrix.
void expect_same_both_ways(const Scene& scene, EvalSimilarity sim) {
  std::vector<const GroundTruthObject*> gt;
  std::vector<const TrackedObject*> tracks;
  for (const auto& g : scene.gt) gt.push_back(&g);
  for (const auto& t : scene.tracks) tracks.push_back(&t);
  ScoreMatrix windowed, every;
  std::vector<AssignedPair> windowed_cells, every_cells;
  sim.windowed_from_cells = 0;
  fill_similarity(sim, gt, tracks, windowed, windowed_cells);
  sim.windowed_from_cells = std::numeric_limits<std::size_t>::max();
  fill_similarity(sim, gt, tracks, every, every_cells);
  ASSERT_EQ(windowed.rows(), every.rows());
  ASSERT_EQ(windowed.cols(), every.cols());
  EXPECT_EQ(0, std::memcmp(windowed.data(), every.data(),
                           sizeof(double) * static_cast<std::size_t>(every.size())))
      << similarity_name(sim.kind);
  const auto as_pairs = [](const std::vector<AssignedPair>& v) {
    std::vector<std::pair<int, int>> out;
    for (const AssignedPair& p : v) out.emplace_back(p.row, p.col);
    return out;
  };
  EXPECT_EQ(as_pairs(windowed_cells), as_pairs(nonzero_cells_of(every)));
  EXPECT_EQ(as_pairs(every_cells), as_pairs(nonzero_cells_of(every)));
}

const SimilarityKind kKinds[] = {SimilarityKind::ImageIou, SimilarityKind::BevIou,
                                 SimilarityKind::Iou3d, SimilarityKind::CenterDistance};

TEST(SimilarityWindow, RandomDenseScenesGiveEveryPairsMatrix) {
  std::mt19937 rng(5);
  int nonzero = 0, cells = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Scene scene = random_scene(rng, 1 + static_cast<int>(rng() % 120),
                                     1 + static_cast<int>(rng() % 120), 5.0 + trial);
    for (SimilarityKind kind : kKinds) expect_same_both_ways(scene, {kind, 4.0});
    std::vector<const GroundTruthObject*> gt;
    std::vector<const TrackedObject*> tracks;
    for (const auto& g : scene.gt) gt.push_back(&g);
    for (const auto& t : scene.tracks) tracks.push_back(&t);
    ScoreMatrix m;
    std::vector<AssignedPair> list;
    fill_similarity({SimilarityKind::CenterDistance, 4.0}, gt, tracks, m, list);
    nonzero += static_cast<int>(list.size()), cells += static_cast<int>(m.size());
  }
  // Dense enough that many pairs are nonzero, sparse enough that most are not.
  EXPECT_GT(nonzero, cells / 100);
  EXPECT_LT(nonzero, cells / 2);
}

TEST(SimilarityWindow, PairsExactlyAtTheReachAndDegenerateBoxes) {
  Scene s;
  GroundTruthObject g;
  g.box = Box{0, 0, 0, 2, 2, 2, 0};
  g.image_box = ImageBox{0, 0, 10, 10};
  s.gt.assign(9, g);
  for (int k = 0; k < 9; ++k) s.gt[k].box.x = 10.0 * k;
  TrackedObject t;
  t.box = g.box;
  t.image_box = ImageBox{10, 0, 20, 10};  // touches the gt's image box: IoU 0
  for (double dx : {4.0, -4.0, std::nextafter(4.0, 0.0), 2 * std::sqrt(2.0)}) {
    t.box.x = dx;  // d0 = 4 along x; half diagonals sqrt(2) + sqrt(2)
    s.tracks.push_back(t);
  }
  for (SimilarityKind kind : kKinds) expect_same_both_ways(s, {kind, 4.0});
  s.tracks[0].box.l = 0;  // no area: 0 / 0 stays what every pair gives
  for (SimilarityKind kind : kKinds) expect_same_both_ways(s, {kind, 4.0});
  s.tracks[1].image_box = ImageBox{5, 0, 3, 10};  // inverted
  expect_same_both_ways(s, {SimilarityKind::ImageIou, 4.0});
}

}  // namespace
}  // namespace motbench
