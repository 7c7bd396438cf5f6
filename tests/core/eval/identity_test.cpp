// Identity against TrackEval's own formulation: one (ng + nt)^2 assignment with a dummy row
// per tracker id and a dummy column per gt id, its IDFN and IDFP summed over the chosen cells.
// evaluate_identity solves it over the overlapping id pairs alone instead; on random
// sequences (many ids that never overlap, ties, similarities exactly at the threshold; few ids,
// and many whose overlaps connect most of them) both must give the same counts.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/eval/identity.hpp"

namespace motbench {
namespace {

Identity dense_identity(const ClassSequenceData& data, double threshold) {
  const int ng = data.num_gt_ids, nt = data.num_tracker_ids, n = ng + nt;
  Eigen::MatrixXd potential = Eigen::MatrixXd::Zero(ng, nt);
  std::vector<double> gt_count(ng, 0), tracker_count(nt, 0);
  ScoreMatrix sim;
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    data.similarity(t, sim);
    for (Eigen::Index i = 0; i < sim.rows(); ++i)
      for (Eigen::Index j = 0; j < sim.cols(); ++j)
        if (sim(i, j) >= threshold) potential(data.gt_ids[t][i], data.tracker_ids[t][j]) += 1;
    for (int g : data.gt_ids[t]) gt_count[g] += 1;
    for (int k : data.tracker_ids[t]) tracker_count[k] += 1;
  }
  constexpr double kForbidden = 1e10;
  ScoreMatrix fn = ScoreMatrix::Zero(n, n), fp = ScoreMatrix::Zero(n, n);
  for (int g = 0; g < ng; ++g)
    for (int c = 0; c < n; ++c)
      fn(g, c) = c < nt ? gt_count[g] - potential(g, c) : (c == nt + g ? gt_count[g] : kForbidden);
  for (int k = 0; k < nt; ++k)
    for (int r = 0; r < n; ++r)
      fp(r, k) = r < ng ? tracker_count[k] - potential(r, k)
                        : (r == ng + k ? tracker_count[k] : kForbidden);
  const ScoreMatrix cost = fn + fp;
  Identity out;
  MinCostMatching matching;
  double total_gt = 0;
  for (const AssignedPair& m : matching.solve(cost)) {
    out.idfn += fn(m.row, m.col);
    out.idfp += fp(m.row, m.col);
  }
  for (double c : gt_count) total_gt += c;
  out.idtp = total_gt - out.idfn;
  return out;
}

// Frames with a random subset of `ng` gt ids and `nt` tracker ids; similarities from a small
// set of values (ties) including the threshold itself, mostly zero.
ClassSequenceData random_sequence(std::mt19937& rng, int ng, int nt, int frames) {
  ClassSequenceData d;
  d.num_gt_ids = ng, d.num_tracker_ids = nt;
  const double values[] = {0, 0, 0, 0, 0.3, 0.5, 0.5, 0.7, 1.0};
  for (int t = 0; t < frames; ++t) {
    std::vector<int> gids, tids;
    for (int g = 0; g < ng; ++g)
      if (rng() % 3 == 0) gids.push_back(g);
    for (int k = 0; k < nt; ++k)
      if (rng() % 4 == 0) tids.push_back(k);
    ScoreMatrix sim(static_cast<Eigen::Index>(gids.size()), static_cast<Eigen::Index>(tids.size()));
    for (Eigen::Index i = 0; i < sim.size(); ++i) sim.data()[i] = values[rng() % 9];
    d.num_gt_dets += static_cast<long>(gids.size());
    d.num_tracker_dets += static_cast<long>(tids.size());
    d.gt_ids.push_back(std::move(gids));
    d.tracker_ids.push_back(std::move(tids));
    d.push_frame(sim);
  }
  // Ids relabelled 0 … n-1 must all occur; make the last frame hold every id, unmatched.
  std::vector<int> all_gt(ng), all_tr(nt);
  for (int g = 0; g < ng; ++g) all_gt[g] = g;
  for (int k = 0; k < nt; ++k) all_tr[k] = k;
  d.push_frame(ScoreMatrix::Zero(ng, nt));
  d.gt_ids.push_back(all_gt);
  d.tracker_ids.push_back(all_tr);
  d.num_gt_dets += ng, d.num_tracker_dets += nt;
  return d;
}

TEST(Identity, PerGroupMaximumEqualsTheDenseAssignmentOnRandomSequences) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 330; ++trial) {
    const int many = trial < 300 ? 1 : 4;
    const int ng = 1 + static_cast<int>(rng() % (12 * many)),
              nt = 1 + static_cast<int>(rng() % (30 * many));
    const ClassSequenceData d = random_sequence(rng, ng, nt, 1 + static_cast<int>(rng() % 25));
    const Identity expected = dense_identity(d, 0.5);
    const Identity got = evaluate_identity(d, 0.5);
    ASSERT_EQ(got.idtp, expected.idtp) << "trial " << trial;
    ASSERT_EQ(got.idfn, expected.idfn) << "trial " << trial;
    ASSERT_EQ(got.idfp, expected.idfp) << "trial " << trial;
    EXPECT_DOUBLE_EQ(got.idf1,
                     expected.idtp / (expected.idtp + 0.5 * expected.idfn + 0.5 * expected.idfp));
  }
}

}  // namespace
}  // namespace motbench
