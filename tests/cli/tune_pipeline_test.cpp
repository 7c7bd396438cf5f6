// `motbench tune --search pipeline` end to end on a small dataset exported by `motbench
// simulate` (`motbench eval` needs label files, which the built-in synthetic dataset has not):
// tracker.json through `motbench track` and `motbench eval` gives exactly the study's held-out
// scores; the study does not depend on the thread count; --resume of a finished study evaluates
// nothing; a bad --selection exits 2 with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/run_motbench.hpp"
#include "support/similarity_catalogue.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using test::read_whole_file;
using test::run_motbench;

// 3 sequences of 60 frames: 0000 and 0001 train, 0002 val.
struct Fixture {
  std::unique_ptr<test::TempFolder> dir;  // removed at exit
  fs::path data, study;                   // study: --threads 2
  std::string error;                      // non-empty when the setup failed
};

// The KITTI protocol with the centre distance and no height rule: `motbench eval` reads a
// folder's files in its protocol's convention, and the exported files are in the KITTI camera
// convention (under the vod protocol, the dataset's own, eval would read them as radar-frame
// boxes while the study scores the boxes as loaded).
std::string study_command(const Fixture& f, int threads, const fs::path& out) {
  return "tune --search pipeline --dataset " + f.data.string() +
         " --detections radar --class pedestrian --train 0000,0001 --holdout 0002 --budget 40 "
         "--protocol kitti --similarity center-dist --d0 3 --min-height -1 --threads " +
         std::to_string(threads) + " --out " + out.string();
}

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture out;
    out.dir = std::make_unique<test::TempFolder>("tune_pipeline");
    out.data = *out.dir / "sim";
    out.study = *out.dir / "threads2";
    const auto sim = run_motbench("simulate --sequences 3 --val-sequences 1 --frames 60 --out " +
                                  out.data.string());
    if (sim.exit_code != 0) {
      out.error = "simulate: " + sim.err;
      return out;
    }
    const auto tuned = run_motbench(study_command(out, 2, out.study));
    if (tuned.exit_code != 0) out.error = "tune: " + tuned.err;
    return out;
  }();
  return f;
}

ordered_json read_json(const fs::path& p) {
  return ordered_json::parse(read_whole_file(p));
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// study.json without what measures time (and, for a resumed study, what counts new work).
ordered_json without(ordered_json j, bool fresh_evaluations) {
  j.erase("wall_seconds");
  for (auto& [cls, c] : j["classes"].items()) {
    c.erase("wall_seconds");
    if (fresh_evaluations) c.erase("fresh_evaluations");
  }
  return j;
}

TEST(TunePipeline, TrackerJsonThroughTrackAndEvalGivesTheHeldOutScore) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const ordered_json study = read_json(f.study / "study.json");
  EXPECT_EQ(study["search"], "pipeline");
  EXPECT_EQ(study["splits"]["train"], ordered_json({"0000", "0001"}));
  EXPECT_EQ(study["splits"]["holdout"], ordered_json({"0002"}));
  EXPECT_EQ(study["budget"]["evaluations"], 40);
  EXPECT_EQ(study["data"]["protocol"], "kitti");
  EXPECT_EQ(study["data"]["similarity"], "center-dist");
  EXPECT_EQ(study["data"]["zero_distance"], 3.0);
  const auto& cls = study["classes"]["pedestrian"];
  // tracker.json holds the chosen pipeline of the class, and only that class.
  const ordered_json tracker = read_json(f.study / "tracker.json");
  ASSERT_EQ(tracker["classes"].size(), 1u);
  EXPECT_EQ(tracker["classes"]["pedestrian"], cls["pipeline"]);
  // The journal: a header and one line per fresh evaluation.
  EXPECT_EQ(lines(read_whole_file(f.study / "journal-pedestrian.jsonl")),
            1 + cls["fresh_evaluations"].get<std::size_t>());

  const fs::path tracks = *f.dir / "tracks", eval = *f.dir / "eval.json";
  const auto tracked = run_motbench(
      "track --dataset " + f.data.string() + " --detections radar --preset " +
      (f.study / "tracker.json").string() + " --sequences 0002 --out " + tracks.string());
  ASSERT_EQ(tracked.exit_code, 0) << tracked.err;
  // Evaluated as the study evaluated: the protocol, similarity, d0 and height rule it records.
  const auto& data = study["data"];
  const auto evaluated = run_motbench(
      "eval --dataset " + f.data.string() + " --split val --tracker " + tracks.string() +
      " --classes pedestrian --protocol " + data["protocol"].get<std::string>() + " --sim " +
      data["similarity"].get<std::string>() + " --d0 " + data["zero_distance"].dump() +
      " --min-height " + data["min_height"].dump() + " --out " + eval.string());
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
  const ordered_json e = read_json(eval)["classes"]["pedestrian"];
  const auto& held_out = cls["holdout"]["tuned"];
  // Both are means over alpha printed with full precision: equal to the last bit.
  for (const char* m : {"HOTA", "DetA", "AssA", "MOTA", "IDF1"})
    EXPECT_EQ(e[m].get<double>(), held_out[m].get<double>()) << m;
  EXPECT_GT(held_out["HOTA"].get<double>(), 0.05);
}

TEST(TunePipeline, TheStudyDoesNotDependOnTheThreadCount) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const fs::path one = *f.dir / "threads1";
  const auto r = run_motbench(study_command(f, 1, one));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(without(read_json(one / "study.json"), false).dump(2),
            without(read_json(f.study / "study.json"), false).dump(2));
  EXPECT_EQ(read_whole_file(one / "tracker.json"), read_whole_file(f.study / "tracker.json"));
  EXPECT_EQ(read_whole_file(one / "summary.md"), read_whole_file(f.study / "summary.md"));
}

TEST(TunePipeline, ResumingAFinishedStudyEvaluatesNothing) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const fs::path resumed = *f.dir / "resumed";
  fs::remove_all(resumed);
  fs::copy(f.study, resumed, fs::copy_options::recursive);
  const std::string journal = read_whole_file(resumed / "journal-pedestrian.jsonl");
  const auto r = run_motbench(study_command(f, 2, resumed) + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_whole_file(resumed / "journal-pedestrian.jsonl"), journal);
  const ordered_json again = read_json(resumed / "study.json");
  const ordered_json first = read_json(f.study / "study.json");
  EXPECT_EQ(again["classes"]["pedestrian"]["fresh_evaluations"], 0);
  EXPECT_GT(first["classes"]["pedestrian"]["fresh_evaluations"].get<std::size_t>(), 0u);
  EXPECT_EQ(without(again, true).dump(2), without(first, true).dump(2));
}

TEST(TunePipeline, WithoutPresetsTheDefaultIsTheFirstCombination) {
  // No preset among the candidates: the held-out default and gain used to be read from empty
  // optionals (garbage in study.json); they are the first combination's own configuration.
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const fs::path out = *f.dir / "no_presets";
  const auto r = run_motbench(study_command(f, 2, out) + " --presets ''");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ordered_json cls = read_json(out / "study.json")["classes"]["pedestrian"];
  EXPECT_EQ(cls["default"], "threshold+cv+iou_3d+hungarian+count+every_row");
  EXPECT_EQ(cls["combinations"].size(), 2169u);  // vod-smurf's, nothing else
  const auto& h = cls["holdout"];
  EXPECT_TRUE(h["presets"].empty());
  EXPECT_FALSE(h.contains("gain_over_best_preset"));
  for (const char* m : {"HOTA", "DetA", "AssA", "IDF1"}) {
    EXPECT_GE(h["default"][m].get<double>(), 0.0) << m;
    EXPECT_LE(h["default"][m].get<double>(), 1.0) << m;
  }
  EXPECT_EQ(h["gain"]["estimate"].get<double>(),
            h["tuned"]["HOTA"].get<double>() - h["default"]["HOTA"].get<double>());
  EXPECT_EQ(h["gain"]["sequences"], 1);
  EXPECT_EQ(h["gain"]["resamples"], 2000);
}

TEST(TunePipeline, AnUnknownSelectionRuleExits2WithOneLine) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const fs::path out = *f.dir / "bad_selection";
  const auto r = run_motbench(study_command(f, 2, out) + " --selection worst");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("--selection"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'worst'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "study.json"));
}

// The three-similarity catalogue, for the tests that run whole studies again only to check how
// given candidates and the cv rule are handled.
fs::path small_catalogue(const Fixture& f) {
  const fs::path path = *f.dir / "small-catalogue.json";
  if (!fs::exists(path)) std::ofstream(path) << test::similarity_catalogue_json();
  return path;
}

std::string small_study_command(const Fixture& f, const fs::path& out) {
  return study_command(f, 2, out) + " --presets ab3dmot --pipeline-space " +
         small_catalogue(f).string();
}

TEST(TunePipeline, AnotherStudysTrackerIsAGivenCandidateScoredAsItIs) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const fs::path out = *f.dir / "given";
  const std::string given = (f.study / "tracker.json").string();
  const auto r = run_motbench(small_study_command(f, out) + " --candidates " + given);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ordered_json study = read_json(out / "study.json");
  const ordered_json first = read_json(f.study / "study.json");
  ASSERT_EQ(study["given"].size(), 1u);
  EXPECT_EQ(study["given"][0]["candidate"], "given:threads2");
  EXPECT_EQ(study["given"][0]["file"], given);
  EXPECT_EQ(study["given"][0]["tuned_on"], first["tuned_on"]);
  // In the one-se pool with the training score the first study found for it, to the bit.
  const auto& pool = study["classes"]["pedestrian"]["selection"]["pool"];
  const auto it = std::find_if(pool.begin(), pool.end(), [](const ordered_json& p) {
    return p["candidate"] == "given:threads2";
  });
  ASSERT_NE(it, pool.end());
  EXPECT_EQ((*it)["train"].get<double>(),
            first["classes"]["pedestrian"]["train"]["tuned"]["HOTA"].get<double>());
  const auto& combinations = study["classes"]["pedestrian"]["combinations"];
  const auto row =
      std::find_if(combinations.begin(), combinations.end(),
                   [](const ordered_json& c) { return c["candidate"] == "given:threads2"; });
  ASSERT_NE(row, combinations.end());
  EXPECT_EQ((*row)["evaluations"], 1);
  EXPECT_EQ((*row)["components"]["given"], given);
}

TEST(TunePipeline, AGivenConfigurationTunedOnAHeldOutSequenceIsRefused) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const fs::path out = *f.dir / "given_on_holdout";
  std::string command = study_command(f, 2, out);
  command.replace(command.find("--train 0000,0001 --holdout 0002"),
                  std::string("--train 0000,0001 --holdout 0002").size(),
                  "--train 0002 --holdout 0000,0001");
  const auto r = run_motbench(command + " --candidates " + (f.study / "tracker.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("tracker.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("tuned on sequence 0000"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "study.json"));
}

TEST(TunePipeline, TheCvRuleNeedsFoldsAndFoldsOtherwiseExcludeAHoldout) {
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const auto no_folds = run_motbench(study_command(f, 2, *f.dir / "cv0") + " --selection cv");
  EXPECT_EQ(no_folds.exit_code, 2);
  EXPECT_EQ(lines(no_folds.err), 1u) << no_folds.err;
  EXPECT_NE(no_folds.err.find("--selection cv needs --folds"), std::string::npos) << no_folds.err;
  const auto both = run_motbench(study_command(f, 2, *f.dir / "folds") + " --folds 2");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--folds excludes --holdout"), std::string::npos) << both.err;
  // With cv both: the search is cross-validated on 0000, 0001 and its choice scored on 0002.
  const fs::path out = *f.dir / "cv";
  const auto cv = run_motbench(small_study_command(f, out) + " --folds 2 --selection cv");
  ASSERT_EQ(cv.exit_code, 0) << cv.err;
  const ordered_json cls = read_json(out / "study.json")["classes"]["pedestrian"];
  const auto& rule = cls["selection"]["cross_validated"];
  EXPECT_EQ(rule["search_pooled"], cls["cross_validation"]["pooled"]["tuned"]["HOTA"]);
  const bool fixed = rule["chosen"] == "fixed";
  EXPECT_EQ(fixed, rule["best_fixed_train"].get<double>() >= rule["search_pooled"].get<double>());
  if (fixed) {
    EXPECT_EQ(cls["candidate"], rule["best_fixed"]);
  }
  EXPECT_TRUE(cls["holdout"].contains("tuned"));
}

TEST(TunePipeline, APresetInTheKittiLidarFrameIsRejectedWithoutACalibration) {
  // The simulated folder declared in logits, so that castrack gets kitti-pointrcnn's parameter
  // set, which tracks in the lidar frame of the sequence's KITTI calibration; the folder has no
  // calib/ (before the check, the search died on castrack's first evaluation).
  const Fixture& f = fixture();
  ASSERT_TRUE(f.error.empty()) << f.error;
  const fs::path data = *f.dir / "sim_logits";
  fs::copy(f.data, data, fs::copy_options::recursive);
  ASSERT_FALSE(fs::exists(data / "calib"));
  std::ofstream(data / "dataset.json")
      << R"({"sources": {"radar": {"score_units": "logits", "sensor": "radar"}}})";
  const fs::path out = *f.dir / "uncalibrated";
  std::string command = small_study_command(f, out);
  command.replace(command.find(f.data.string()), f.data.string().size(), data.string());
  command.replace(command.find("--presets ab3dmot"), std::string("--presets ab3dmot").size(),
                  "--presets ab3dmot,castrack");
  const auto r = run_motbench(command);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ordered_json cls = read_json(out / "study.json")["classes"]["pedestrian"];
  const auto& rejected = cls["rejected"];
  const auto it = std::find_if(rejected.begin(), rejected.end(), [](const ordered_json& c) {
    return c["candidate"] == "preset:castrack";
  });
  ASSERT_NE(it, rejected.end()) << rejected.dump();
  EXPECT_EQ((*it)["reason"],
            "tracks in the KITTI lidar frame, which needs the KITTI calibration that sequence "
            "0000 has not (a layer {\"pipeline\": {\"frame\": \"dataset\"}} tracks in the "
            "folder's own frame)");
  for (const auto& c : cls["combinations"]) EXPECT_NE(c["candidate"], "preset:castrack");
  EXPECT_EQ(cls["combinations"].size(), 4u);  // preset:ab3dmot and the three combinations
}

}  // namespace
}  // namespace motbench
