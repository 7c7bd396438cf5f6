// A folder's profile end to end: `motbench simulate` writes dataset.json with its sensors' score
// units, and the leaderboard runs each preset with the parameter set of those units (the
// sim-to-real defect of issue 15: a simulated source of probabilities ran CasTrack with its
// PointRCNN birth score 4, HOTA 0); without dataset.json it says so; a preset without the set a
// source's units need is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_motbench.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::read_whole_file;
using test::run_motbench;

// A small radar of SMURF's kind: scores are probabilities in [0.1, 0.9], well below CasTrack's
// PointRCNN birth score (4), and no "score_units" in the model (simulate reads them off its
// score range).
constexpr const char* kSmurfLikeSensor = R"({
  "name": "smurf-like",
  "classes": {
    "car": {"detection_probability": [[0, 0.8]], "position_sigma": [0.2, 0.2, 0.1],
            "true_score": {"mean": 0.6, "sigma": 0.15, "min": 0.1, "max": 0.9},
            "false_score": {"mean": 0.2, "sigma": 0.1, "min": 0.1, "max": 0.9},
            "false_positives": {"rate": 0.5}},
    "pedestrian": {"detection_probability": [[0, 0.8]], "position_sigma": [0.2, 0.2, 0.1],
                   "true_score": {"mean": 0.6, "sigma": 0.15, "min": 0.1, "max": 0.9}},
    "cyclist": {"detection_probability": [[0, 0.8]], "position_sigma": [0.2, 0.2, 0.1],
                "true_score": {"mean": 0.6, "sigma": 0.15, "min": 0.1, "max": 0.9}}
  }
})";

class FolderProfileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_ / "smurf-like.json") << kSmurfLikeSensor;
    const auto sim =
        run_motbench("simulate --sensor " + (dir_ / "smurf-like.json").string() +
                     " --sequences 3 --frames 60 --objects 40 --out " + (dir_ / "sim").string());
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
  }

  // Runs castrack on the folder; returns run.json and leaderboard.json.
  std::pair<nlohmann::json, nlohmann::json> leaderboard(test::CommandResult* result = nullptr) {
    const fs::path out = dir_ / "lb";
    fs::remove_all(out);
    const auto r = run_motbench("leaderboard --datasets " + (dir_ / "sim").string() +
                                " --presets castrack --out " + out.string());
    if (result) *result = r;
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return {nlohmann::json::parse(read_whole_file(out / "run.json")),
            nlohmann::json::parse(read_whole_file(out / "leaderboard.json"))};
  }

  // CasTrack's HOTA per class on the simulated source.
  static std::vector<double> castrack_hota(const nlohmann::json& board) {
    std::vector<double> out;
    for (const auto& b : board["boards"])
      if (b["source"] == "smurf-like")
        for (const char* cls : {"car", "pedestrian", "cyclist"})
          out.push_back(b["rows"][0]["classes"][cls]["HOTA"].get<double>());
    return out;
  }

  const test::TempFolder dir_{"folder_profile"};
};

TEST_F(FolderProfileTest, SimulateDeclaresTheUnitsAndTheLeaderboardUsesTheirParameterSet) {
  EXPECT_EQ(
      nlohmann::json::parse(read_whole_file(dir_ / "sim/dataset.json")),
      nlohmann::json::parse(R"({"sources": {"smurf-like": {"score_units": "probabilities"}}})"));
  const auto [run, board] = leaderboard();
  const auto& source = run["datasets"][0]["sources"]["smurf-like"];
  EXPECT_EQ(source["params"], "vod-smurf");
  EXPECT_EQ(source["score_units"], "probabilities");
  EXPECT_EQ(source["configurations"]["castrack"]["classes"]["car"]["life"]["init_score"], 0.5);
  EXPECT_FALSE(run.contains("notes"));
  const std::vector<double> hota = castrack_hota(board);
  ASSERT_EQ(hota.size(), 3u);
  for (const double h : hota) EXPECT_GT(h, 0.3);
}

TEST_F(FolderProfileTest, WithoutDatasetJsonPresetsRunAsBeforeAndTheRunSaysSo) {
  fs::remove(dir_ / "sim/dataset.json");
  test::CommandResult r;
  const auto [run, board] = leaderboard(&r);
  EXPECT_EQ(run["datasets"][0]["sources"]["smurf-like"]["params"], "");
  EXPECT_EQ(run["datasets"][0]["sources"]["smurf-like"]["score_units"], "unknown");
  ASSERT_TRUE(run.contains("notes"));
  EXPECT_TRUE(contains(run["notes"][0].get<std::string>(), "score units of smurf-like"));
  EXPECT_TRUE(contains(r.err, "note: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "dataset.json")) << r.err;
  // Its own birth score (4, PointRCNN logits) is never reached by these scores: no track.
  for (const double h : castrack_hota(board)) EXPECT_EQ(h, 0.0);
}

TEST_F(FolderProfileTest, APresetWithoutTheSetOfTheUnitsIsRefused) {
  std::ofstream(dir_ / "sim/dataset.json")
      << R"({"sources": {"smurf-like": {"score_units": "logits", "params": "my-logits"}}})";
  const auto r = run_motbench("leaderboard --datasets " + (dir_ / "sim").string() +
                              " --presets castrack --out " + (dir_ / "lb").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err,
                       "preset castrack has no parameter set my-logits for the logits "
                       "scores of source smurf-like"))
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "lb/leaderboard.json"));
}

TEST_F(FolderProfileTest, ABadDatasetJsonIsOneLineExitTwo) {
  std::ofstream(dir_ / "sim/dataset.json")
      << R"({"sources": {"smurf-like": {"score_units": "percent"}}})";
  const auto r = run_motbench("leaderboard --datasets " + (dir_ / "sim").string() +
                              " --presets castrack --out " + (dir_ / "lb").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "/sources/smurf-like/score_units")) << r.err;
  EXPECT_TRUE(contains(r.err, "'percent' is not probabilities or logits")) << r.err;
}

}  // namespace
}  // namespace motbench
