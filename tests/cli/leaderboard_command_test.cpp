// `motbench leaderboard --ego-motion-board`: the seed paper's Table 3 written beside the boards,
// its stationary row the leaderboard's own cell, and bad noise values refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_motbench.hpp"

namespace motbench {
namespace {

using nlohmann::json;
using test::read_whole_file;
using test::run_motbench;

TEST(LeaderboardCommand, EgoMotionBoardBesideTheBoards) {
  const test::TempFolder dir("ego_motion_board");
  const auto r = run_motbench(
      "leaderboard --datasets synthetic --presets ab3dmot --ego-motion-board "
      "--threads 2 --out " +
      dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::contains(r.out, "| ab3dmot: estimated ego motion |")) << r.out;
  const json board = json::parse(read_whole_file(dir.path() / "ego_motion.json"));
  ASSERT_EQ(board["rows"].size(), 3u);
  EXPECT_EQ(board["rows"][1]["tracker: ego motion"], "ab3dmot: stationary ego");
  const json lb = json::parse(read_whole_file(dir.path() / "leaderboard.json"));
  int found = 0;
  for (const json& b : lb["boards"])
    if (b["source"] == "labels" && b["evaluation"] == "center-dist") {
      EXPECT_EQ(board["rows"][1]["HOTA"], b["rows"][0]["classes"]["average"]["HOTA"]);
      ++found;
    }
  EXPECT_EQ(found, 1);
  EXPECT_TRUE(test::contains(read_whole_file(dir.path() / "ego_motion.md"), "Table 3"));
}

TEST(LeaderboardCommand, NegativeEgoNoiseIsRefused) {
  const auto r = run_motbench(
      "leaderboard --datasets synthetic --presets ab3dmot --ego-motion-board --ego-yaw-noise -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(test::contains(r.err, "--ego-yaw-noise")) << r.err;
}

}  // namespace
}  // namespace motbench
