// SimpleTrack's two-stage life cycle, hook by hook: birth phase, confirmation at min_hits
// (secondary matches count as hits), death at max_age without hits, and the output rule
// (tentative tracks always, confirmed ones only when matched in the main association).
#include <gtest/gtest.h>

#include "trackers/life/two_stage_life_cycle.hpp"
#include "trackers/life_cycle_case.hpp"

namespace motbench {
namespace {

using test::frame;
using test::scored;

class TwoStageLifeCycleTest : public ::testing::Test {
 protected:
  TwoStageLifeCycle life{TwoStageLifeCycleParams{3, 2, true}};
  TrackedObject out;

  bool reported(const Track& t, int f) { return life.report(t, frame(f), out); }
};

TEST_F(TwoStageLifeCycleTest, FirstFramesConfirmAtBirthLaterOnesAreTentative) {
  Track early, late;
  life.on_birth(early, scored(5), frame(2));  // frame 3 counting from 1 <= min_hits
  life.on_birth(late, scored(5), frame(3));
  EXPECT_EQ(early.life_state, TwoStageLifeCycle::Confirmed);
  EXPECT_EQ(late.life_state, TwoStageLifeCycle::Tentative);
  EXPECT_TRUE(reported(early, 2));
  EXPECT_TRUE(reported(late, 3));
}

TEST_F(TwoStageLifeCycleTest, SecondaryMatchesConfirmButAreNotReported) {
  Track t;
  life.on_birth(t, scored(5), frame(10));
  for (int f = 11; f <= 12; ++f) {
    life.on_predicted(t, frame(f));
    life.on_secondary_match(t, scored(-1), frame(f));
  }
  // Three hits: the birth and two secondary matches.
  EXPECT_EQ(t.hits, 3);
  EXPECT_EQ(t.time_since_update, 0);
  EXPECT_EQ(t.life_state, TwoStageLifeCycle::Confirmed);
  EXPECT_FALSE(reported(t, 12));
  // The reported detection is still the birth one: secondary matches do not replace it.
  EXPECT_EQ(t.detection.score, 5);

  life.on_predicted(t, frame(13));
  life.on_matched(t, scored(7), frame(13));
  ASSERT_TRUE(reported(t, 13));
  EXPECT_EQ(out.score, 7);
}

TEST_F(TwoStageLifeCycleTest, TentativeTracksAreReportedWhileCoastingWithDecayedScore) {
  Track t;
  life.on_birth(t, scored(5), frame(10));
  life.on_predicted(t, frame(11));
  life.on_missed(t, frame(11));
  ASSERT_TRUE(reported(t, 11));
  EXPECT_DOUBLE_EQ(out.score, 0.05);
  EXPECT_FALSE(life.is_dead(t, frame(11)));
  life.on_predicted(t, frame(12));
  life.on_missed(t, frame(12));  // time_since_update 2 = max_age
  EXPECT_TRUE(life.is_dead(t, frame(12)));
  EXPECT_FALSE(reported(t, 12));
}

TEST_F(TwoStageLifeCycleTest, ConfirmedTracksDieAfterMaxAgeMisses) {
  Track t;
  life.on_birth(t, scored(5), frame(0));
  life.on_predicted(t, frame(1));
  life.on_missed(t, frame(1));
  EXPECT_EQ(t.life_state, TwoStageLifeCycle::Confirmed);
  EXPECT_FALSE(reported(t, 1));  // confirmed but not matched
  life.on_predicted(t, frame(2));
  life.on_missed(t, frame(2));
  EXPECT_TRUE(life.is_dead(t, frame(2)));
}

TEST_F(TwoStageLifeCycleTest, TentativeReportingCanBeSwitchedOff) {
  TwoStageLifeCycle quiet(TwoStageLifeCycleParams{3, 2, false});
  Track t;
  quiet.on_birth(t, scored(5), frame(10));
  EXPECT_FALSE(quiet.report(t, frame(10), out));
}

}  // namespace
}  // namespace motbench
