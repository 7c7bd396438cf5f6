// `motbench tune` end to end on the built-in synthetic dataset: a small study writes study.json
// (fields present and consistent), params.json (reproducing the tuned scores), the journal, a
// convergence SVG and a summary; --resume after completion evaluates nothing new; a bad space
// file exits 2 naming the JSON path.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/run_motbench.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/protocol.hpp"
#include "optim/tracking_objective.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using test::read_whole_file;
using test::run_motbench;

// Pedestrians of synthetic radar: one training and one held-out sequence, a tiny budget.
std::string small_study(const fs::path& out) {
  return "tune --preset ab3dmot --params vod-smurf --dataset synthetic --detections radar "
         "--class pedestrian --train 0000 --holdout 0008 --algo LN_SBPLX --budget 10 --seed 3 "
         "--threads 2 --out " +
         out.string();
}

nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(read_whole_file(p));
}

void expect_scores(const nlohmann::json& s, const std::string& what) {
  for (const char* m : {"HOTA", "DetA", "AssA", "MOTA", "IDF1"}) {
    ASSERT_TRUE(s.contains(m)) << what << " " << m;
    if (std::string(m) != "MOTA") {
      EXPECT_GE(s[m].get<double>(), 0.0) << what << " " << m;
      EXPECT_LE(s[m].get<double>(), 1.0) << what << " " << m;
    }
  }
}

TEST(TuneCommand, ASmallStudyWritesConsistentOutputs) {
  const test::TempFolder dir("tune_small");
  const auto r = run_motbench(small_study(dir / "study"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir / "study";
  const nlohmann::json study = read_json(out / "study.json");
  EXPECT_EQ(study["preset"], "ab3dmot");
  EXPECT_EQ(study["class"], "pedestrian");
  EXPECT_EQ(study["algorithm"], "LN_SBPLX");
  EXPECT_EQ(study["budget"]["evaluations"], 10);
  EXPECT_EQ(study["data"]["dataset"], "synthetic");
  EXPECT_EQ(study["data"]["detections"], "radar");
  EXPECT_EQ(study["splits"]["train"], nlohmann::json({"0000"}));
  EXPECT_EQ(study["splits"]["holdout"], nlohmann::json({"0008"}));
  for (const char* split : {"train", "holdout"})
    for (const char* which : {"default", "tuned"})
      expect_scores(study[split][which], std::string(split) + "." + which);
  const std::size_t evaluations = study["evaluations"].get<std::size_t>();
  EXPECT_GE(evaluations, 2u);
  EXPECT_LE(evaluations, 10u);
  // The tuned point is the best evaluated one, never worse than the defaults on train.
  EXPECT_GE(study["train"]["tuned"]["HOTA"].get<double>(),
            study["train"]["default"]["HOTA"].get<double>());
  const auto& space = study["space"]["parameters"];
  ASSERT_EQ(study["best_parameters"].size(), space.size());
  for (const auto& p : space) {
    const double v = study["best_parameters"][p["name"].get<std::string>()].get<double>();
    EXPECT_GE(v, p["bounds"][0].get<double>()) << p["name"];
    EXPECT_LE(v, p["bounds"][1].get<double>()) << p["name"];
  }
  EXPECT_EQ(study["baseline"]["algorithm"], "SOBOL");

  // The journal: a header and one line per fresh evaluation.
  const std::string journal = read_whole_file(out / "journal-pedestrian.jsonl");
  const auto lines = static_cast<std::size_t>(std::count(journal.begin(), journal.end(), '\n'));
  EXPECT_EQ(lines, 1 + study["fresh_evaluations"].get<std::size_t>());
  EXPECT_TRUE(read_whole_file(out / "convergence.svg").starts_with("<svg"));
  EXPECT_NE(read_whole_file(out / "summary.md").find("| pedestrian | holdout |"),
            std::string::npos);

  // params.json on top of the preset is the tuned tracker: it reproduces the tuned scores.
  const TrackerConfig tuned(tracker_config_layers("ab3dmot", (out / "params.json").string()));
  const auto dataset = open_dataset("synthetic", "");
  const EvalSettings settings = default_settings(*find_protocol(dataset->protocol()));
  const auto data = *load_tracking_data(*dataset, {"0000", "0008"}, "radar", settings, {});
  const TrackingObjective objective(data, Category::Pedestrian, {});
  for (const auto& [split, seq] : {std::pair{"train", "0000"}, std::pair{"holdout", "0008"}}) {
    const Scores s = objective(tuned.resolved(), {seq});
    EXPECT_EQ(s.get(Metric::HOTA), study[split]["tuned"]["HOTA"].get<double>()) << split;
    EXPECT_EQ(s.get(Metric::IDF1), study[split]["tuned"]["IDF1"].get<double>()) << split;
  }

  // Resuming the finished study evaluates nothing and reports the same study.
  const auto again = run_motbench(small_study(out) + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const nlohmann::json resumed = read_json(out / "study.json");
  EXPECT_EQ(resumed["fresh_evaluations"], 0);
  EXPECT_EQ(resumed["evaluations"], study["evaluations"]);
  EXPECT_EQ(resumed["best_parameters"], study["best_parameters"]);
  EXPECT_EQ(resumed["holdout"], study["holdout"]);
  EXPECT_EQ(read_whole_file(out / "journal-pedestrian.jsonl"), journal);
}

// study.json without the timings: what must not depend on the thread count.
nlohmann::json without_timings(nlohmann::json j) {
  for (const char* key : {"wall_seconds", "evaluation_seconds"}) j.erase(key);
  for (auto& [cls, study] : j["classes"].items())
    for (const char* key : {"wall_seconds", "evaluation_seconds"}) study.erase(key);
  return j;
}

TEST(TuneCommand, AllClassesWithFoldsGiveTheSameStudyForAnyThreadCount) {
  const test::TempFolder dir("tune_folds");
  const auto study_with = [&](int threads) {
    const fs::path out = dir / ("threads" + std::to_string(threads));
    const auto r = run_motbench(
        "tune --preset ab3dmot-mh --params vod-smurf --dataset synthetic --all-classes "
        "--train 0000,0001 --folds 2 --algo LN_BOBYQA --budget 6 --no-baseline --threads " +
        std::to_string(threads) + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_json(out / "study.json");
  };
  const nlohmann::json one = study_with(1);
  ASSERT_TRUE(one.contains("classes"));
  ASSERT_EQ(one["classes"].size(), 3u);
  for (const char* cls : {"car", "pedestrian", "cyclist"}) {
    const auto& c = one["classes"][cls];
    EXPECT_EQ(c["class"], cls);
    EXPECT_FALSE(c.contains("holdout")) << cls;
    ASSERT_EQ(c["cross_validation"]["folds"].size(), 2u) << cls;
    // Sequence i is held out in fold i mod 2.
    EXPECT_EQ(c["cross_validation"]["folds"][0]["holdout"], nlohmann::json({"0000"})) << cls;
    EXPECT_EQ(c["cross_validation"]["folds"][1]["holdout"], nlohmann::json({"0001"})) << cls;
    expect_scores(c["cross_validation"]["holdout"]["default"], std::string(cls) + " cv default");
    expect_scores(c["cross_validation"]["holdout"]["tuned"], std::string(cls) + " cv tuned");
    EXPECT_TRUE(
        std::filesystem::exists(dir / "threads1" / ("journal-" + std::string(cls) + ".jsonl")));
  }
  EXPECT_EQ(without_timings(study_with(2)), without_timings(one));
}

// The whole loop through files: a dataset exported by `motbench simulate`, a study on it, then
// `motbench track --params params.json` and `motbench eval` of the held-out split give exactly
// the held-out scores of the tuned point in study.json.
TEST(TuneCommand, ParamsJsonThroughTrackAndEvalGivesTheTunedHoldoutScores) {
  const test::TempFolder dir("tune_track_eval");
  const std::string data = (dir / "sim").string(), study = (dir / "study").string();
  ASSERT_EQ(
      run_motbench("simulate --sequences 3 --val-sequences 1 --frames 100 --out " + data).exit_code,
      0);
  // 3D-only tracks: no image-height rule, in the study as in the evaluation.
  const std::string evaluation = " --protocol kitti --min-height -1";
  const auto tuned = run_motbench("tune --preset ab3dmot --params vod-smurf --dataset " + data +
                                  " --detections radar --class pedestrian --train 0000,0001 "
                                  "--holdout val --similarity center-dist --algo LN_SBPLX "
                                  "--budget 8 --no-baseline --out " +
                                  study + evaluation);
  ASSERT_EQ(tuned.exit_code, 0) << tuned.err;
  const auto tracked = run_motbench("track --dataset " + data + " --detections radar --preset " +
                                    "ab3dmot --params " + study +
                                    "/params.json --split val --out " + study + "/tracks");
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const auto evaluated = run_motbench("eval --dataset " + data + " --split val --tracker " + study +
                                      "/tracks --classes pedestrian --sim center-dist --out " +
                                      study + "/eval.json" + evaluation);
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
  const nlohmann::json e = read_json(dir / "study" / "eval.json")["classes"]["pedestrian"];
  const nlohmann::json s = read_json(dir / "study" / "study.json")["holdout"]["tuned"];
  for (const char* m : {"HOTA", "DetA", "AssA", "MOTA", "IDF1"})
    EXPECT_EQ(e[m].get<double>(), s[m].get<double>()) << m;
  EXPECT_GT(s["HOTA"].get<double>(), 0.05);
}

// --config layers a JSON file on the preset, as track's does, and the layered configuration is
// what is tuned: castrack with the KITTI parameter set tracks in KITTI's lidar frame, which a
// simulated folder (no calibration) cannot give, and runs with the layer {"frame": "dataset"};
// a layer's association is kept in tracker.json and params.json, and tracker.json through
// track and eval gives the study's held-out score exactly.
TEST(TuneCommand, AConfigLayerIsWhatIsTunedAndTheTunedFilesHoldIt) {
  const test::TempFolder dir("tune_config_layer");
  const std::string data = (dir / "sim").string(), study = (dir / "study").string();
  ASSERT_EQ(
      run_motbench("simulate --sequences 3 --val-sequences 1 --frames 100 --out " + data).exit_code,
      0);
  const std::string frame = (dir / "frame.json").string(), hungarian = (dir / "h.json").string();
  std::ofstream(frame) << R"({"pipeline": {"frame": "dataset"}})";
  std::ofstream(hungarian) << R"({"pipeline": {"association": {"type": "hungarian"}}})";
  const std::string evaluation = " --protocol kitti --min-height -1 --similarity center-dist";
  const std::string on_data = " --dataset " + data +
                              " --detections radar --class pedestrian --train 0000,0001 "
                              "--holdout val --algo LN_SBPLX --budget 6 --no-baseline" +
                              evaluation;
  const auto lidar_frame =
      run_motbench("tune --preset castrack --params kitti-pointrcnn" + on_data + " --out " + study);
  EXPECT_EQ(lidar_frame.exit_code, 2);
  EXPECT_NE(lidar_frame.err.find("sequence 0000: field 'calibration'"), std::string::npos)
      << lidar_frame.err;
  const auto own_frame = run_motbench("tune --preset castrack --params kitti-pointrcnn --config " +
                                      frame + on_data + " --out " + study + "-frame");
  ASSERT_EQ(own_frame.exit_code, 0) << own_frame.err;
  EXPECT_EQ(read_json(study + "-frame/tracker.json")["classes"]["pedestrian"]["frame"], "dataset");

  const auto tuned = run_motbench("tune --preset castrack --params vod-smurf --config " +
                                  hungarian + on_data + " --out " + study);
  ASSERT_EQ(tuned.exit_code, 0) << tuned.err;
  const nlohmann::json tracker = read_json(study + "/tracker.json");
  EXPECT_EQ(tracker["classes"]["pedestrian"]["association"]["type"], "hungarian");
  EXPECT_EQ(read_json(study + "/params.json")["classes"]["pedestrian"]["association"]["type"],
            "hungarian");
  EXPECT_NE(tracker["description"].get<std::string>().find("vod-smurf, config " + hungarian),
            std::string::npos)
      << tracker["description"];
  const auto tracked = run_motbench("track --dataset " + data + " --detections radar --preset " +
                                    study + "/tracker.json --split val --out " + study + "/tracks");
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  const auto evaluated =
      run_motbench("eval --dataset " + data + " --split val --tracker " + study +
                   "/tracks --classes pedestrian --out " + study + "/eval.json" + evaluation);
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
  const nlohmann::json e = read_json(study + "/eval.json")["classes"]["pedestrian"];
  const nlohmann::json s = read_json(study + "/study.json")["holdout"]["tuned"];
  for (const char* m : {"HOTA", "DetA", "AssA", "MOTA", "IDF1"})
    EXPECT_EQ(e[m].get<double>(), s[m].get<double>()) << m;
  EXPECT_GT(s["HOTA"].get<double>(), 0.05);
  // The pipeline search takes complete configurations instead.
  const auto pipeline = run_motbench("tune --search pipeline --config " + frame + " --dataset " +
                                     data + " --class pedestrian --out " + study + "-pipeline");
  EXPECT_EQ(pipeline.exit_code, 2);
  EXPECT_NE(pipeline.err.find("--candidates"), std::string::npos) << pipeline.err;
}

TEST(TuneCommand, BadSpaceFilesExit2NamingTheJsonPath) {
  const test::TempFolder dir("tune_bad_space");
  const auto run_with = [&](const std::string& space_json) {
    std::ofstream(dir / "space.json") << space_json;
    return run_motbench(small_study(dir / "study") + " --space " + (dir / "space.json").string());
  };
  const auto unknown = run_with(
      R"({"parameters": [{"path": "/classes/{class}/life/no_such_key", "type": "integer",
          "bounds": [1, 5]}]})");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("/classes/pedestrian/life/no_such_key"), std::string::npos)
      << unknown.err;
  const auto empty = run_with(
      R"({"parameters": [{"path": "/classes/{class}/life/max_age", "type": "integer",
          "bounds": [4, 4]}]})");
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("/parameters/0/bounds"), std::string::npos) << empty.err;
  // vod-smurf gives pedestrians a centre distance of 1.5 m: not an integer.
  const auto mismatch = run_with(
      R"({"parameters": [{"path": "/classes/{class}/similarity/threshold", "type": "integer",
          "bounds": [1, 5]}]})");
  EXPECT_EQ(mismatch.exit_code, 2);
  EXPECT_NE(mismatch.err.find("/classes/pedestrian/similarity/threshold"), std::string::npos)
      << mismatch.err;
  EXPECT_NE(mismatch.err.find("type mismatch"), std::string::npos) << mismatch.err;
  EXPECT_FALSE(fs::exists(dir / "study" / "study.json"));
}

// The library names the setting (field 'algorithm'); the command names its flag.
TEST(TuneCommand, AnUnknownAlgorithmNamesTheFlag) {
  const test::TempFolder dir("tune_bad_algo");
  std::string command = small_study(dir / "study");
  command.replace(command.find("LN_SBPLX"), 8, "NO_SUCH");
  const auto r = run_motbench(command);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--algo: field 'algorithm': unknown algorithm 'NO_SUCH'"), std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

TEST(TuneCommand, NoClassIsAUsageError) {
  const test::TempFolder dir("tune_no_class");
  const auto r =
      run_motbench("tune --preset ab3dmot --dataset synthetic --out " + (dir / "study").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--class"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace motbench
