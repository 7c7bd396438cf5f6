// External trackers end to end: the test suite's own tracker program
// (tests/programs/external_tracker.cpp) wraps the ab3dmot preset, so `motbench track` through it
// must write exactly the files the preset writes, and a study through it must score exactly
// what the same study of the preset scores. Each way of failing is reported with the command,
// the sequence and the program's stderr; failed evaluations of a study are journaled as failed
// and the study goes on.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/run_motbench.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::read_whole_file;
using test::run_motbench;

// An external definition running the fixture with `config`.
json definition(const json& config, double timeout_s = 60) {
  return {{"name", "fixture"},
          {"command",
           {test::external_tracker_exe(), "--config", "{config}", "--detections", "{detections}",
            "--output", "{output}", "--frames", "{frames}", "--convention", "{convention}"}},
          {"config", config},
          {"timeout_s", timeout_s}};
}

json ab3dmot_config() {
  return {{"preset", "ab3dmot"}, {"params", "vod-smurf"}, {"layer", json::object()}};
}

fs::path write_json(const fs::path& path, const json& j) {
  std::ofstream(path) << j.dump(2);
  return path;
}

const std::string kData = "--dataset synthetic --detections radar ";

TEST(ExternalTracker, TrackWritesExactlyWhatThePresetItWrapsWrites) {
  const test::TempFolder dir("external_track");
  const fs::path ext = write_json(dir / "fixture.json", definition(ab3dmot_config()));
  const auto a = run_motbench("track --preset " + ext.string() + " " + kData +
                              "--sequences 0000,0001 --out " + (dir / "external").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_motbench("track --preset ab3dmot --params vod-smurf " + kData +
                              "--sequences 0000,0001 --out " + (dir / "preset").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  for (const char* seq : {"0000.txt", "0001.txt"}) {
    const std::string preset = read_whole_file(dir / "preset" / seq);
    EXPECT_GT(preset.size(), 1000u) << seq;
    EXPECT_EQ(read_whole_file(dir / "external" / seq), preset) << seq;
  }
}

TEST(ExternalTracker, AStudyScoresWhatTheSameStudyOfThePresetScores) {
  const test::TempFolder dir("external_tune");
  const fs::path ext = write_json(dir / "fixture.json", definition(ab3dmot_config()));
  // The same two parameters, once in the preset's configuration, once in the fixture's.
  const auto space = [](const std::string& prefix) {
    return json{{"parameters",
                 {{{"name", "max_age"},
                   {"path", prefix + "/classes/{class}/life/max_age"},
                   {"type", "integer"},
                   {"bounds", {1, 6}}},
                  {{"name", "min_hits"},
                   {"path", prefix + "/classes/{class}/life/min_hits"},
                   {"type", "integer"},
                   {"bounds", {1, 4}}}}}};
  };
  // The fixture's layer must hold the paths the space points at, with the preset's values.
  const auto printed = run_motbench("track --preset ab3dmot --params vod-smurf --print-config");
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  const json life = json::parse(printed.out)["classes"]["pedestrian"]["life"];
  json config = ab3dmot_config();
  config["layer"] = {
      {"classes",
       {{"pedestrian",
         {{"life", {{"max_age", life["max_age"]}, {"min_hits", life["min_hits"]}}}}}}}};
  write_json(ext, definition(config));
  write_json(dir / "external_space.json", space("/config/layer"));
  write_json(dir / "preset_space.json", space(""));
  const std::string study = kData +
                            "--class pedestrian --train 0000 --holdout 0008 --algo SOBOL "
                            "--budget 6 --seed 3 --threads 2 --no-baseline ";
  const auto a = run_motbench("tune --preset " + ext.string() + " --space " +
                              (dir / "external_space.json").string() + " " + study + "--out " +
                              (dir / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_motbench("tune --preset ab3dmot --params vod-smurf --space " +
                              (dir / "preset_space.json").string() + " " + study + "--out " +
                              (dir / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const json sa = json::parse(read_whole_file(dir / "a" / "study.json"));
  const json sb = json::parse(read_whole_file(dir / "b" / "study.json"));
  ASSERT_EQ(sa["evaluations"], 6);
  EXPECT_EQ(sa["failed_evaluations"], 0);
  for (const char* split : {"train", "holdout"})
    for (const char* which : {"default", "tuned"})
      for (const char* m : {"HOTA", "DetA", "AssA", "MOTA", "IDF1"})
        EXPECT_NEAR(sa[split][which][m].get<double>(), sb[split][which][m].get<double>(), 1e-12)
            << split << " " << which << " " << m;
  EXPECT_EQ(sa["best_parameters"], sb["best_parameters"]);
  // tracker.json is the fixture's definition with the tuned values: it runs as it is.
  const json tuned = json::parse(read_whole_file(dir / "a" / "tracker.json"));
  EXPECT_EQ(tuned["command"], definition(config)["command"]);
  EXPECT_EQ(tuned["config"]["layer"]["classes"]["pedestrian"]["life"]["max_age"],
            sa["best_parameters"]["max_age"]);
}

// The rows of one board of leaderboard.json by tracker name.
std::map<std::string, json> board_rows(const json& leaderboard, const std::string& source,
                                       const std::string& evaluation) {
  std::map<std::string, json> out;
  for (const json& b : leaderboard["boards"])
    if (b["source"] == source && b["evaluation"] == evaluation)
      for (const json& row : b["rows"]) out[row["tracker"].get<std::string>()] = row["classes"];
  return out;
}

TEST(ExternalTracker, LeaderboardRowsOfAnExternalTrackerAndOfAResultsFolder) {
  const test::TempFolder dir("external_leaderboard");
  const fs::path ext = write_json(dir / "fixture.json", definition(ab3dmot_config()));
  const auto t = run_motbench("track --preset ab3dmot --params vod-smurf " + kData +
                              "--split val --out " + (dir / "files").string());
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto r = run_motbench("leaderboard --datasets synthetic --presets ab3dmot," + ext.string() +
                              " --results files=" + (dir / "files").string() +
                              "@synthetic/radar --threads 2 --out " + (dir / "lb").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json lb = json::parse(read_whole_file(dir / "lb" / "leaderboard.json"));
  for (const char* evaluation : {"3d-iou", "center-dist"}) {
    const auto radar = board_rows(lb, "radar", evaluation);
    ASSERT_EQ(radar.size(), 3u) << evaluation;
    // Same tracker three ways: built in, as a command, as files (six decimals).
    EXPECT_EQ(radar.at(ext.string()), radar.at("ab3dmot")) << evaluation;
    for (const char* cls : {"car", "pedestrian", "cyclist"}) {
      EXPECT_GT(radar.at("ab3dmot")[cls]["HOTA"].get<double>(), 0.05) << evaluation << cls;
      EXPECT_NEAR(radar.at("files")[cls]["HOTA"].get<double>(),
                  radar.at("ab3dmot")[cls]["HOTA"].get<double>(), 1e-6)
          << evaluation << cls;
    }
    // The folder was written from radar detections: it is only on the radar board.
    EXPECT_EQ(board_rows(lb, "lidar", evaluation).count("files"), 0u);
    EXPECT_EQ(board_rows(lb, "lidar", evaluation).count(ext.string()), 1u);
  }
  const auto bad = run_motbench("leaderboard --datasets synthetic --results files --out " +
                                (dir / "bad").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("expected NAME=DIR"), std::string::npos) << bad.err;
}

TEST(ExternalTracker, EvalRunsATrackerFileAsTheLeaderboardDoes) {
  const test::TempFolder dir("external_eval");
  const fs::path ext = write_json(dir / "fixture.json", definition(ab3dmot_config()));
  const auto e = run_motbench("eval --tracker " + ext.string() + " " + kData +
                              "--split val --sim 3d-iou --out " + (dir / "eval.json").string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto lb = run_motbench("leaderboard --datasets synthetic --presets ab3dmot --out " +
                               (dir / "lb").string());
  ASSERT_EQ(lb.exit_code, 0) << lb.err;
  const json eval = json::parse(read_whole_file(dir / "eval.json"));
  const auto rows =
      board_rows(json::parse(read_whole_file(dir / "lb" / "leaderboard.json")), "radar", "3d-iou");
  for (const char* cls : {"car", "pedestrian", "cyclist"})
    for (const char* m : {"HOTA", "DetA", "AssA", "MOTA", "IDF1"})
      EXPECT_NEAR(eval["classes"][cls][m].get<double>(), rows.at("ab3dmot")[cls][m].get<double>(),
                  1e-12)
          << cls << " " << m;
  const auto missing = run_motbench("eval --tracker " + ext.string() + " --dataset synthetic");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("give --dataset and --detections"), std::string::npos) << missing.err;
}

TEST(ExternalTracker, FailedEvaluationsAreJournaledAndTheStudyGoesOn) {
  const test::TempFolder dir("external_fail_study");
  json config = ab3dmot_config();
  config["layer"] = {{"classes", {{"pedestrian", {{"life", {{"max_age", 2}}}}}}}};
  // Every point with max_age above 3 fails: 3 of the 6 integers of the bounds.
  config["fail_above"] = {{"path", "/classes/pedestrian/life/max_age"}, {"value", 3}};
  const fs::path ext = write_json(dir / "fixture.json", definition(config));
  write_json(dir / "space.json", json{{"parameters",
                                       {{{"name", "max_age"},
                                         {"path", "/config/layer/classes/{class}/life/max_age"},
                                         {"type", "integer"},
                                         {"bounds", {1, 6}}}}}});
  const auto r = run_motbench("tune --preset " + ext.string() + " --space " +
                              (dir / "space.json").string() + " " + kData +
                              "--class pedestrian --train 0000 --holdout 0008 --algo SOBOL "
                              "--budget 6 --threads 2 --no-baseline --out " +
                              (dir / "study").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json study = json::parse(read_whole_file(dir / "study" / "study.json"));
  ASSERT_EQ(study["evaluations"], 6);  // SOBOL on one integer of 6 values visits all six
  EXPECT_EQ(study["failed_evaluations"], 3);
  EXPECT_LE(study["best_parameters"]["max_age"].get<double>(), 3);
  EXPECT_NE(r.out.find("3 failed"), std::string::npos) << r.out;
  // The journal holds the failures with their message, not a score.
  std::ifstream journal(dir / "study" / "journal-pedestrian.jsonl");
  std::size_t failed = 0;
  for (std::string line; std::getline(journal, line);)
    if (line.find("\"failed\"") != std::string::npos) {
      ++failed;
      EXPECT_NE(line.find("failing on purpose"), std::string::npos) << line;
    }
  EXPECT_EQ(failed, 3u);
}

// `motbench track` with a fixture that fails in one way: exit 1 and the message.
std::string track_failure(const std::string& name, const json& config, double timeout_s = 60) {
  const test::TempFolder dir("external_" + name);
  const fs::path ext = write_json(dir / "fixture.json", definition(config, timeout_s));
  const auto r = run_motbench("track --preset " + ext.string() + " " + kData +
                              "--sequences 0000 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << name << ": " << r.err;
  EXPECT_NE(r.err.find("external tracker fixture on sequence 0000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("command: " + test::external_tracker_exe() + " --config "),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "0000.txt")) << name;
  return r.err;
}

TEST(ExternalTracker, ANonZeroExitIsReportedWithTheFirstLinesOfStderr) {
  json config = ab3dmot_config();
  config["behaviour"] = "exit";
  const std::string err = track_failure("exit", config);
  EXPECT_NE(err.find("exit code 3"), std::string::npos) << err;
  EXPECT_NE(err.find("stderr: fixture: failing on purpose\nsecond line of stderr"),
            std::string::npos)
      << err;
}

TEST(ExternalTracker, ATimeoutKillsTheProgramAndIsReported) {
  json config = ab3dmot_config();
  config["behaviour"] = "hang";
  const auto started = std::chrono::steady_clock::now();
  const std::string err = track_failure("hang", config, 0.5);
  EXPECT_NE(err.find("timed out after 0.5 s"), std::string::npos) << err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 20);
}

TEST(ExternalTracker, MissingAndMalformedOutputAreReported) {
  json config = ab3dmot_config();
  config["behaviour"] = "silent";
  EXPECT_NE(track_failure("silent", config).find("wrote no output file"), std::string::npos);
  config["behaviour"] = "garbage";
  const std::string err = track_failure("garbage", config);
  EXPECT_NE(err.find("malformed output: "), std::string::npos) << err;
  EXPECT_NE(err.find("output.txt:1"), std::string::npos) << err;
}

TEST(ExternalTracker, StandardOutputIsTheResultsWhenTheCommandHasNoOutputPlaceholder) {
  const test::TempFolder dir("external_stdout");
  json def = definition(ab3dmot_config());
  def["command"] = {test::external_tracker_exe(),
                    "--config",
                    "{config}",
                    "--detections",
                    "{detections}",
                    "--frames",
                    "{frames}",
                    "--convention",
                    "{convention}"};
  const fs::path ext = write_json(dir / "fixture.json", def);
  const auto a = run_motbench("track --preset " + ext.string() + " " + kData +
                              "--sequences 0000 --out " + (dir / "external").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_motbench("track --preset ab3dmot --params vod-smurf " + kData +
                              "--sequences 0000 --out " + (dir / "preset").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(read_whole_file(dir / "external" / "0000.txt"),
            read_whole_file(dir / "preset" / "0000.txt"));
}

TEST(ExternalTracker, BadDefinitionsExitTwoNamingTheJsonPath) {
  const test::TempFolder dir("external_bad");
  json def = definition(ab3dmot_config());
  def["command"][2] = "{configuration}";
  const fs::path ext = write_json(dir / "bad.json", def);
  const auto r = run_motbench("track --preset " + ext.string() + " " + kData +
                              "--sequences 0000 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/command/2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown placeholder {configuration}"), std::string::npos) << r.err;

  def = definition(ab3dmot_config());
  def["command"][2] = "{class}";
  write_json(ext, def);
  const auto c = run_motbench("track --preset " + ext.string() + " " + kData +
                              "--sequences 0000 --out " + (dir / "out").string());
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find("needs \"per_class\": true"), std::string::npos) << c.err;

  def = definition(ab3dmot_config(), -1);
  write_json(ext, def);
  const auto t = run_motbench("track --preset " + ext.string() + " " + kData +
                              "--sequences 0000 --out " + (dir / "out").string());
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("/timeout_s"), std::string::npos) << t.err;
}

}  // namespace
}  // namespace motbench
