// The seed paper's Table 3 on the synthetic benchmark (results/ego_motion_board.hpp): its
// "stationary ego" row is the leaderboard's own cell (the presets do not compensate ego motion),
// poses estimated without noise give the true-ego-motion row exactly, and the board does not
// depend on the thread count.
#include "results/ego_motion_board.hpp"

#include <gtest/gtest.h>

#include "core/eval/hota.hpp"
#include "results/leaderboard_run.hpp"

namespace motbench {
namespace {

Table board(double translation_noise, double yaw_noise, int threads) {
  EgoMotionBoardOptions o;
  o.presets = {"ab3dmot", "ab3dmot-mh"};
  o.translation_noise = translation_noise;
  o.yaw_noise = yaw_noise;
  const auto t = run_ego_motion_board(o, RunControl{threads, nullptr, {}});
  EXPECT_TRUE(t.has_value());
  return *t;
}

TEST(EgoMotionBoard, StationaryRowsAreTheLeaderboardsCells) {
  const Table t = board(0.05, 0.002, 2);
  ASSERT_EQ(t.rows.size(), 6u);
  EXPECT_EQ(t.rows[1], "ab3dmot: stationary ego");
  LeaderboardPlan plan{{"synthetic"}, {"ab3dmot", "ab3dmot-mh"}, "val", "", {}, {}};
  nlohmann::ordered_json info;
  const auto lb = run_leaderboard(plan, RunControl{2, nullptr, {}}, {}, info);
  ASSERT_TRUE(lb.has_value());
  int checked = 0;
  for (const LeaderboardCell& c : lb->cells) {
    if (c.source != "labels" || c.evaluation != "center-dist") continue;
    const std::size_t row = c.tracker == "ab3dmot" ? 1 : 4;
    EXPECT_EQ(*t.values[row][0], curve_mean(c.result.class_averaged.hota.hota)) << c.tracker;
    EXPECT_EQ(*t.values[row][3], c.result.class_averaged.clear.mota) << c.tracker;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  // The synthetic ego drives at about 6 m/s: compensating it must change the tracks.
  EXPECT_NE(t.values[0][4], t.values[1][4]);
}

TEST(EgoMotionBoard, NoiselessEstimatesAreTheTruePosesAndThreadsChangeNothing) {
  const Table exact = board(0, 0, 1);
  for (std::size_t preset = 0; preset < 2; ++preset)
    EXPECT_EQ(exact.values[3 * preset + 2], exact.values[3 * preset]) << exact.rows[3 * preset];
  const Table one = board(0.3, 0.01, 1), two = board(0.3, 0.01, 2);
  EXPECT_EQ(one.values, two.values);
  EXPECT_NE(one.values[2], one.values[0]);  // noisy poses do move the tracks
}

}  // namespace
}  // namespace motbench
