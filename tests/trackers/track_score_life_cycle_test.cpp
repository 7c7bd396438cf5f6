// The track-score life cycle (life type "track_score"), hook by hook against scores worked out
// by hand: L adds log P_D + w·ℓ(d) + c per hit (the birth included) and log(1 − P_D) per miss; a
// track is confirmed once L reaches confirm_score and dies when L falls more than drop_score
// below its peak; confirmed tracks are reported when matched (and, with report_coasted, while
// coasting). Then through a whole tracker, and bad values naming their JSON path.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "trackers/life/track_score_life_cycle.hpp"
#include "trackers/life_cycle_case.hpp"
#include "trackers/scene_stepper.hpp"

namespace motbench {
namespace {

using test::frame;
using test::scored;

// P_D 0.8: a hit adds log 0.8 = -0.22314355 plus the score, a miss log 0.2 = -1.60943791.
TrackScoreLifeCycleParams hand_case(bool report_coasted = false) {
  TrackScoreLifeCycleParams p;
  p.detection_probability = 0.8;
  p.confirm_score = 3;
  p.drop_score = 4;
  p.report_coasted = report_coasted;
  return p;
}

TEST(TrackScoreLifeCycle, EvidenceAddsUpConfirmsAndDropsAsWorkedOutByHand) {
  const TrackScoreLifeCycle life(hand_case());
  TrackedObject out;
  Track t;
  life.on_birth(t, scored(2), frame(10));
  EXPECT_NEAR(t.life_score, 1.77685645, 1e-8);  // 2 - 0.22314355
  EXPECT_EQ(t.life_state, TrackScoreLifeCycle::Tentative);
  EXPECT_FALSE(life.report(t, frame(10), out));

  life.on_predicted(t, frame(11));
  life.on_matched(t, scored(1.5), frame(11));
  EXPECT_NEAR(t.life_score, 3.05371290, 1e-8);  // + 1.5 - 0.22314355 >= 3: confirmed
  EXPECT_EQ(t.life_state, TrackScoreLifeCycle::Confirmed);
  ASSERT_TRUE(life.report(t, frame(11), out));
  EXPECT_EQ(out.score, 1.5);

  // Misses: 1.44427499, -0.16516292 (above the peak 3.05371290 - 4), then -1.77460083, dead.
  const double after_misses[] = {1.44427499, -0.16516292, -1.77460083};
  for (int k = 0; k < 3; ++k) {
    life.on_predicted(t, frame(12 + k));
    life.on_missed(t, frame(12 + k));
    EXPECT_NEAR(t.life_score, after_misses[k], 1e-8) << k;
    EXPECT_EQ(life.is_dead(t, frame(12 + k)), k == 2) << k;
    EXPECT_FALSE(life.report(t, frame(12 + k), out)) << k;  // coasted: not reported
  }
  EXPECT_EQ(t.life_state, TrackScoreLifeCycle::Confirmed);  // confirmation is for good
}

TEST(TrackScoreLifeCycle, AStrongDetectionConfirmsAtBirthAndCoastedRowsAreReportedWhenAsked) {
  const TrackScoreLifeCycle life(hand_case(true));
  TrackedObject out;
  Track t;
  life.on_birth(t, scored(4), frame(0));  // 4 - 0.22314355 >= 3
  EXPECT_EQ(t.life_state, TrackScoreLifeCycle::Confirmed);
  EXPECT_TRUE(life.report(t, frame(0), out));
  life.on_predicted(t, frame(1));
  life.on_missed(t, frame(1));  // 3.77685645 - 1.60943791 = 2.16741854: alive, coasting
  EXPECT_NEAR(t.life_score, 2.16741854, 1e-8);
  ASSERT_TRUE(life.report(t, frame(1), out));
  EXPECT_EQ(out.score, 4);  // the last matched detection's
  life.on_predicted(t, frame(2));
  life.on_missed(t, frame(2));  // 0.55798063 > -0.22314355: alive
  EXPECT_TRUE(life.report(t, frame(2), out));
  life.on_predicted(t, frame(3));
  life.on_missed(t, frame(3));  // -1.05145728 < -0.22314355: dead, and not reported
  EXPECT_TRUE(life.is_dead(t, frame(3)));
  EXPECT_FALSE(life.report(t, frame(3), out));
}

TEST(TrackScoreLifeCycle, ProbabilityScoresEnterAsTheirLogitWeightedAndOffset) {
  TrackScoreLifeCycleParams p = hand_case();
  p.score_is_probability = true;
  p.score_weight = 0.5;
  p.score_offset = 1;
  const TrackScoreLifeCycle life(p);
  // log 0.8 + 0.5 log(0.9 / 0.1) + 1 = -0.22314355 + 1.09861229 + 1.
  EXPECT_NEAR(life.hit_gain(scored(0.9)), 1.87546874, 1e-8);
  // 1 is clamped to 1 - 1e-6: 0.5 log((1 - 1e-6) / 1e-6) = 6.90775478.
  EXPECT_NEAR(life.hit_gain(scored(1.0)), 7.68461123, 1e-7);
  EXPECT_TRUE(std::isfinite(life.hit_gain(scored(0.0))));
}

TEST(TrackScoreLifeCycle, ATrackerConfirmsAStrongTrackAtOnceAndAWeakOneAfterTwoHits) {
  using nlohmann::json;
  // null removes the count life cycle's keys (the layers merge as RFC 7386 patches).
  const json life = {{"type", "track_score"}, {"min_hits", nullptr},
                     {"max_age", nullptr},    {"confirm_score", 3},
                     {"drop_score", 4},       {"detection_probability", 0.8}};
  test::SceneStepper scene(test::tracker_with(
      "ab3dmot", {{"pipeline", {{"preprocessing", json::array()}, {"life", life}}}}));
  const auto car = [](double x, double score) {
    Detection d;
    d.category = Category::Car;
    d.box = Box{x, 0, 0.8, 4.0, 1.8, 1.6, 0.0};
    d.score = score;
    return d;
  };
  // Two cars 20 m apart: one scored 4 (confirmed at birth), one 2 (confirmed by its second hit).
  const auto first = scene.step({car(0, 4), car(20, 2)});
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].box.x, 0);
  const auto second = scene.step({car(0, 4), car(20, 2)});
  EXPECT_EQ(second.size(), 2u);
  // Then nothing: both coast unreported. Death looks at the fall from the peak (3.55 and 7.55),
  // not at the score itself: two misses (-3.22) leave both alive, the third (-4.83) ends both.
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(scene.step().empty());
  EXPECT_EQ(scene.tracks(Category::Car).size(), 2u);
  EXPECT_TRUE(scene.step().empty());
  EXPECT_TRUE(scene.tracks(Category::Car).empty());
}

TEST(TrackScoreLifeCycle, BadValuesNameTheirJsonPath) {
  const auto life = [](const char* key, double value) {
    return nlohmann::json{
        {"pipeline",
         {{"life",
           {{"type", "track_score"}, {"min_hits", nullptr}, {"max_age", nullptr}, {key, value}}}}}};
  };
  test::expect_rejected(
      "ab3dmot", {{life("detection_probability", 1), "/classes/car/life/detection_probability"},
                  {life("detection_probability", 0), "/classes/car/life/detection_probability"},
                  {life("score_weight", -1), "/classes/car/life/score_weight"},
                  {life("drop_score", 0), "/classes/car/life/drop_score"}});
}

}  // namespace
}  // namespace motbench
