// `motbench leaderboard --ego-motion-board`: the seed paper's Table 3 written beside the boards,
// its stationary row the leaderboard's own cell, and bad noise values refused. And a study tuned
// on a simulation of a real source (a model fitted to it -> simulate --from -> tune) shown on that
// source's board, marked, unless the simulation came from the board's own sequences.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/sim/sensor_model.hpp"
#include "run_motbench.hpp"
#include "support/paths.hpp"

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

TEST(LeaderboardCommand, AStudyTunedOnASimulationJoinsTheRealSourcesBoard) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod/detections/smurf");
  const test::TempFolder dir("tuned_on_simulation");
  const std::string data = " --data " + test::data_dir() + " ";
  const auto at = [&](const char* name) { return (dir.path() / name).string(); };
  // A model fitted to vod / smurf as far as the chain cares: its name and `fitted_on`, which
  // sensor-fit writes (SensorFitCommand.FitsSmurfAndTheModelDrivesSimulate checks both); the
  // built-in radar model's numbers spare this test a minute of fitting under the sanitizers.
  sim::SensorModel model = sim::sensor_model_preset("radar");
  model.name = "vod-smurf-fit";
  model.fitted_on = sim::FittedOn{"vod", "smurf"};
  std::ofstream(at("fit.json")) << sim::sensor_model_to_json(model).dump(2);
  for (const char* split : {"train", "val"}) {
    const std::string sim = at(split), study = at((std::string("study-") + split).c_str());
    const auto s = run_motbench("simulate --from vod --split " + std::string(split) + data +
                                "--sensor " + at("fit.json") + " --out " + sim);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const auto t = run_motbench("tune --preset ab3dmot --params vod-smurf --dataset " + sim +
                                " --detections vod-smurf-fit --class pedestrian --train all "
                                "--folds 2 --budget 6 --out " +
                                study);
    ASSERT_EQ(t.exit_code, 0) << t.err;
  }
  const auto lb = run_motbench("leaderboard --datasets vod --presets ab3dmot --tuned " +
                               at("study-train") + data + "--out " + at("lb"));
  ASSERT_EQ(lb.exit_code, 0) << lb.err;
  EXPECT_TRUE(test::contains(lb.out, "(tuned on a simulation of vod 13 sequences)")) << lb.out;
  const json board = json::parse(read_whole_file(dir.path() / "lb" / "leaderboard.json"));
  int shown = 0;
  for (const json& b : board["boards"])
    for (const json& row : b["rows"])
      if (row["tracker"] == "tuned:study-train") {
        EXPECT_EQ(b["source"], "smurf");
        EXPECT_EQ(row["tuned_on"]["simulation_of"],
                  (json{{"dataset", "vod"}, {"detections", "smurf"}}));
        ++shown;
      }
  EXPECT_EQ(shown, 1);
  // A simulation of the val clips' labels holds 0008 and 0018: never scored on them.
  const auto refused = run_motbench("leaderboard --datasets vod --presets ab3dmot --tuned " +
                                    at("study-val") + data + "--out " + at("lb2"));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(test::contains(refused.err, "tuned on sequences 0008, 0018")) << refused.err;
}

}  // namespace
}  // namespace motbench
