// Hand-computed cases on one small sequence (one class, centre-distance similarity, boxes placed
// exactly on the ground truth so every match has similarity 1): a perfect tracker, one ID
// switch, one false positive, an empty tracker.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/eval/evaluation.hpp"
#include "core/eval/results_json.hpp"

namespace motbench {
namespace {

constexpr int kFrames = 4;

GroundTruthObject gt_at(int id, double x) {
  GroundTruthObject g;
  g.track_id = id;
  g.category = Category::Car;
  g.box = Box{x, 0, 0, 4, 2, 1.5, 0};
  return g;
}

TrackedObject track_at(int id, double x) {
  TrackedObject t;
  t.track_id = id;
  t.category = Category::Car;
  t.box = Box{x, 0, 0, 4, 2, 1.5, 0};
  return t;
}

struct Case {
  PerFrame<GroundTruthObject> gt = PerFrame<GroundTruthObject>(kFrames);
  PerFrame<TrackedObject> tracks = PerFrame<TrackedObject>(kFrames);

  nlohmann::ordered_json evaluate() const {
    EvalSettings s = default_settings(kitti_protocol());
    s.similarity.kind = SimilarityKind::CenterDistance;
    return class_metrics_to_json(
        evaluate_sequence_class(SequenceView{"s", gt, tracks}, Category::Car, s));
  }
};

double field(const nlohmann::ordered_json& j, const char* name) {
  return j.at(name).get<double>();
}

TEST(SmallCases, PerfectTrackerScoresOneEverywhere) {
  Case c;
  for (int t = 0; t < kFrames; ++t) {
    c.gt[t] = {gt_at(1, 10), gt_at(2, 30)};
    c.tracks[t] = {track_at(10, 10), track_at(20, 30)};
  }
  const auto j = c.evaluate();
  for (const char* f : {"HOTA", "DetA", "AssA", "LocA", "DetRe", "DetPr", "AssRe", "AssPr", "MOTA",
                        "MOTP", "MODA", "IDF1", "IDR", "IDP", "CLR_Re", "CLR_Pr", "MTR"})
    EXPECT_DOUBLE_EQ(field(j, f), 1.0) << f;
  EXPECT_EQ(field(j, "IDSW"), 0);
  EXPECT_EQ(field(j, "CLR_TP"), 8);
  EXPECT_EQ(field(j, "CLR_FP"), 0);
  EXPECT_EQ(field(j, "CLR_FN"), 0);
}

TEST(SmallCases, OneIdSwitch) {
  // One object for four frames; the tracker calls it 1, then 2 from frame 2 on.
  Case c;
  for (int t = 0; t < kFrames; ++t) {
    c.gt[t] = {gt_at(1, 10)};
    c.tracks[t] = {track_at(t < 2 ? 1 : 2, 10)};
  }
  const auto j = c.evaluate();
  EXPECT_EQ(field(j, "IDSW"), 1);
  EXPECT_DOUBLE_EQ(field(j, "MOTA"), 0.75);  // (4 TP - 0 FP - 1 IDSW) / 4 GT
  EXPECT_DOUBLE_EQ(field(j, "DetA"), 1.0);
  // Each matched pair's track covers 2 of the object's 4 frames: A = 2 / (2 + 2 + 0).
  EXPECT_DOUBLE_EQ(field(j, "AssA"), 0.5);
  EXPECT_NEAR(field(j, "HOTA"), std::sqrt(0.5), 1e-15);
  // Identity: the object maps to one track id for 2 frames: IDTP 2, IDFN 2, IDFP 2.
  EXPECT_EQ(field(j, "IDTP"), 2);
  EXPECT_EQ(field(j, "IDFN"), 2);
  EXPECT_EQ(field(j, "IDFP"), 2);
  EXPECT_DOUBLE_EQ(field(j, "IDF1"), 0.5);
}

TEST(SmallCases, OneFalsePositive) {
  Case c;
  for (int t = 0; t < kFrames; ++t) {
    c.gt[t] = {gt_at(1, 10)};
    c.tracks[t] = {track_at(1, 10)};
  }
  c.tracks[0].push_back(track_at(9, 100));  // far from everything: similarity 0
  const auto j = c.evaluate();
  EXPECT_EQ(field(j, "CLR_FP"), 1);
  EXPECT_DOUBLE_EQ(field(j, "MOTA"), 0.75);
  EXPECT_DOUBLE_EQ(field(j, "DetA"), 0.8);  // 4 / (4 + 0 + 1)
  EXPECT_DOUBLE_EQ(field(j, "AssA"), 1.0);
  EXPECT_NEAR(field(j, "HOTA"), std::sqrt(0.8), 1e-15);
  EXPECT_NEAR(field(j, "IDF1"), 8.0 / 9.0, 1e-15);  // 2 IDTP / (2 IDTP + IDFN + IDFP)
  EXPECT_EQ(field(j, "num_tracker_ids"), 2);
}

TEST(SmallCases, EmptyTrackerIsAllFalseNegatives) {
  Case c;
  for (int t = 0; t < kFrames; ++t) c.gt[t] = {gt_at(1, 10), gt_at(2, 30)};
  const auto j = c.evaluate();
  EXPECT_EQ(field(j, "CLR_FN"), 8);
  EXPECT_EQ(field(j, "CLR_TP"), 0);
  EXPECT_DOUBLE_EQ(field(j, "HOTA"), 0.0);
  EXPECT_DOUBLE_EQ(field(j, "DetA"), 0.0);
  EXPECT_DOUBLE_EQ(field(j, "MOTA"), 0.0);
  EXPECT_DOUBLE_EQ(field(j, "IDF1"), 0.0);
  EXPECT_EQ(field(j, "ML"), 2);
  EXPECT_EQ(field(j, "num_tracker_dets"), 0);
}

TEST(SmallCases, OnlyTheOrderOfIdsMatters) {
  // The same tracks under ids 1, 2, 9 and under far-apart ids in the same order (which the
  // relabelling sorts rather than tabulates): every field the same.
  auto tracker = [](int a, int b, int c, int d) {
    Case k;
    for (int t = 0; t < kFrames; ++t) {
      k.gt[t] = {gt_at(1, 10), gt_at(2, 30)};
      k.tracks[t] = {track_at(t < 2 ? a : b, 10), track_at(c, 30.2)};
    }
    k.tracks[1].push_back(track_at(d, 100));
    return k.evaluate();
  };
  const auto small = tracker(1, 2, 5, 9);
  EXPECT_EQ(small, tracker(1, 500000000, 1500000000, 2000000000));
  EXPECT_EQ(field(small, "IDSW"), 1);
  EXPECT_EQ(field(small, "num_tracker_ids"), 4);
}

}  // namespace
}  // namespace motbench
