// Hand-computed cases of AB3DMOT's sAMOTA (core/eval/samota.hpp): its recall sampling, a class
// without tracker rows and a sequence without ground truth.
#include <gtest/gtest.h>

#include <vector>

#include "core/eval/samota.hpp"

namespace motbench {
namespace {

constexpr Box kCarBox{10, 0, 0.75, 4, 1.8, 1.5, 0};
constexpr ImageBox kImageBox{100, 100, 200, 200};  // 100 px tall: never "too small"

GroundTruthObject gt_car(int id) {
  GroundTruthObject g;
  g.track_id = id;
  g.category = Category::Car;
  g.type = "Car";
  g.box = kCarBox;
  g.image_box = kImageBox;
  return g;
}

TrackedObject tracked_car(int id, double score) {
  TrackedObject t;
  t.track_id = id;
  t.category = Category::Car;
  t.box = kCarBox;
  t.score = score;
  t.image_box = kImageBox;
  return t;
}

struct Frames {
  PerFrame<GroundTruthObject> gt;
  PerFrame<TrackedObject> tracks;
  SequenceView view() const { return {"seq", gt, tracks}; }
};

Samota evaluate_all(const std::vector<Frames>& sequences) {
  std::vector<Samota> parts;
  for (const Frames& s : sequences)
    parts.push_back(evaluate_samota(s.view(), Category::Car, SamotaSettings{}));
  return combine_samota(parts);
}

// One gt car in ten frames, each frame matched by its own one-frame track of score 1 … 10. The
// ten matched scores are fewer than the 40 recall points, so getThresholds takes every score,
// giving the k-th kept row the recall point k / 40 (not its recall (k + 1) / 10): rows k = 1 … 9
// at thresholds 9 … 1, each with k + 1 matches, k id switches, MOTA 0.1 and
// sMOTA = min(1, 1 / (10 r)) = min(1, 4 / k).
TEST(SamotaSmallCases, RecallSamplingTakesEveryScoreWhenThereAreFewerThanTheRecallPoints) {
  Frames s;
  s.gt.resize(10);
  s.tracks.resize(10);
  for (int f = 0; f < 10; ++f) {
    s.gt[f].push_back(gt_car(1));
    s.tracks[f].push_back(tracked_car(100 + f, f + 1.0));
  }
  const Samota r = evaluate_all({s});
  ASSERT_EQ(r.summary.per_recall.size(), 9u);
  double smota_sum = 0;
  for (int k = 1; k <= 9; ++k) {
    const SamotaValues& v = r.summary.per_recall[static_cast<std::size_t>(k - 1)];
    SCOPED_TRACE(k);
    EXPECT_EQ(v.threshold, 10.0 - k);
    EXPECT_NEAR(v.recall_point, 0.025 * k, 1e-12);
    EXPECT_EQ(v.tp, k + 1);
    EXPECT_EQ(v.fn, 9 - k);
    EXPECT_EQ(v.fp, 0);
    EXPECT_EQ(v.id_switches, k);
    EXPECT_EQ(v.fragments, k);
    EXPECT_NEAR(v.mota, 0.1, 1e-12);
    EXPECT_NEAR(v.motp, 1.0, 1e-12);
    EXPECT_NEAR(v.smota, std::min(1.0, 4.0 / k), 1e-12);
    smota_sum += std::min(1.0, 4.0 / k);
  }
  EXPECT_NEAR(r.summary.samota, smota_sum / 40, 1e-12);
  EXPECT_NEAR(r.summary.amota, 9 * 0.1 / 40, 1e-12);
  EXPECT_NEAR(r.summary.amotp, 9 * 1.0 / 40, 1e-12);
  // Every MOTA is 0.1: the first threshold is the best; its pass scales sMOTA by recall 1.
  EXPECT_EQ(r.summary.best.threshold, 9.0);
  EXPECT_EQ(r.summary.best.tp, 2);
  EXPECT_EQ(r.summary.best.id_switches, 1);
  EXPECT_NEAR(r.summary.best.smota, 0.1, 1e-12);
  EXPECT_EQ(r.summary.best.far, 0.0);
}

// evaluate.py skips a class without tracker rows; its formulas give 0, no recall row, and at the
// "best" threshold (its -10000: nothing deleted) every gt box missed.
TEST(SamotaSmallCases, ClassWithoutTrackerRows) {
  Frames s;
  s.gt.resize(3);
  s.tracks.resize(3);
  for (auto& frame : s.gt) frame.push_back(gt_car(4));
  const Samota r = evaluate_all({s});
  EXPECT_EQ(r.summary.samota, 0.0);
  EXPECT_EQ(r.summary.amota, 0.0);
  EXPECT_EQ(r.summary.amotp, 0.0);
  EXPECT_TRUE(r.summary.per_recall.empty());
  EXPECT_EQ(r.summary.best.threshold, -10000.0);
  EXPECT_EQ(r.summary.best.tp, 0);
  EXPECT_EQ(r.summary.best.fn, 3);
  EXPECT_EQ(r.summary.best.mota, 0.0);
  EXPECT_EQ(r.summary.best.recall, 0.0);
  EXPECT_EQ(r.summary.best.ml, 1.0);
  EXPECT_EQ(r.summary.best.n_tr_trajectories, 0);
}

// A sequence without ground truth adds only false positives (and its frames, plus evaluate.py's
// extra frame, to FAR's denominator): track 7 (score 9) is never below the thresholds, which come
// from the matched score 5 of the other sequence, so every row has MOTA 0 and no best threshold.
TEST(SamotaSmallCases, SequenceWithoutGroundTruth) {
  Frames matched, unlabelled;
  matched.gt.resize(4);
  matched.tracks.resize(4);
  unlabelled.gt.resize(4);
  unlabelled.tracks.resize(4);
  for (int f = 0; f < 4; ++f) {
    matched.gt[f].push_back(gt_car(1));
    matched.tracks[f].push_back(tracked_car(1, 5));
    unlabelled.tracks[f].push_back(tracked_car(7, 9));
  }
  const Samota r = evaluate_all({matched, unlabelled});
  ASSERT_EQ(r.summary.per_recall.size(), 3u);
  for (const SamotaValues& v : r.summary.per_recall) {
    EXPECT_EQ(v.threshold, 5.0);
    EXPECT_EQ(v.tp, 4);
    EXPECT_EQ(v.fp, 4);
    EXPECT_EQ(v.mota, 0.0);
  }
  EXPECT_EQ(r.summary.best.threshold, -10000.0);
  EXPECT_EQ(r.summary.best.fp, 4);
  EXPECT_EQ(r.summary.best.n_gt, 4);
  EXPECT_EQ(r.summary.best.n_tr, 8);
  EXPECT_EQ(r.summary.best.n_gt_trajectories, 1);
  EXPECT_EQ(r.summary.best.n_tr_trajectories, 2);
  EXPECT_NEAR(r.summary.best.far, 4.0 / (5 + 5), 1e-15);
  EXPECT_NEAR(r.summary.amota, 0.0, 1e-15);
  // The unlabelled sequence alone: no match, so no recall row.
  const Samota alone = evaluate_samota(unlabelled.view(), Category::Car, SamotaSettings{});
  EXPECT_TRUE(alone.summary.per_recall.empty());
  EXPECT_EQ(alone.summary.best.fp, 4);
}

}  // namespace
}  // namespace motbench
