// `motbench eval` end to end: on reference cases (a KITTI one and a View-of-Delft one) the JSON
// it writes equals TrackEval's expected file in every field to 1e-9 and its table lists every
// class; bad input exits 2 with one line naming the file (and line).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_motbench.hpp"
#include "support/expect_json_near.hpp"
#include "support/paths.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

using test::read_whole_file;
using test::run_motbench;

// Runs `motbench eval` on reference case `name` and compares its JSON with expected/`file`.
void expect_reference(const std::string& name, const std::string& args, const std::string& file) {
  const std::string c = test::reference_dir() + "/eval/" + name;
  MOTBENCH_REQUIRE_DIR(c);
  const test::TempFolder dir("eval_" + name);
  const fs::path out = dir / "result.json";
  const test::CommandResult r =
      run_motbench("eval --gt " + c + "/gt --tracker " + c + "/tracker --seqmap " + c + "/seqmap " +
                   args + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* cls : {"car", "pedestrian", "cyclist"})
    EXPECT_NE(r.out.find(cls), std::string::npos);
  EXPECT_NE(r.out.find("HOTA"), std::string::npos);
  const nlohmann::json expected = nlohmann::json::parse(read_whole_file(c + "/expected/" + file));
  const nlohmann::ordered_json actual = nlohmann::ordered_json::parse(read_whole_file(out));
  int compared = 0;
  for (const auto& [cls, fields] : expected.at("results").at("tracker").items()) {
    ASSERT_TRUE(actual.at("classes").contains(cls)) << cls;
    test::expect_json_near(fields, actual.at("classes").at(cls), 1e-9, cls, compared);
  }
  // 3 classes x (combined + each sequence) x (52 fields + 11 curves of 19 values).
  EXPECT_EQ(compared, 3 * (1 + static_cast<int>(expected.at("sequences").size())) * (52 + 11 * 19));
  EXPECT_EQ(actual.at("similarity").get<std::string>(), expected.at("sim").get<std::string>());
}

TEST(EvalCommand, KittiCaseJsonEqualsTrackEval) {
  expect_reference("kitti-s2", "--sim 3d-iou", "3d-iou.json");
}

TEST(EvalCommand, KittiCaseWithoutHeightRuleEqualsTrackEval) {
  expect_reference("kitti-s1", "--sim 3d-iou --min-height -1", "3d-iou_no-min-height.json");
}

TEST(EvalCommand, VodCaseJsonEqualsTrackEval) {
  expect_reference("vod-s1", "--protocol vod --sim bev-iou", "vod-bev-iou.json");
}

TEST(EvalCommand, DatasetSplitWithMissingTrackerFilesWarnsAndCountsThemEmpty) {
  // The View-of-Delft val split (0000 0008 0012 0018) with tracker files for 0000 and 0012 only.
  const std::string c = test::reference_dir() + "/eval/vod-s1";
  MOTBENCH_REQUIRE_DIR(c);
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod");
  const test::TempFolder dir("eval_dataset");
  const fs::path out = dir / "result.json";
  const test::CommandResult r =
      run_motbench("eval --dataset vod --data " + test::data_dir() + " --split val --tracker " + c +
                   "/tracker --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("0008.txt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0018.txt"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_whole_file(out));
  EXPECT_EQ(j.at("protocol").get<std::string>(), "vod");
  EXPECT_EQ(j.at("similarity").get<std::string>(), "center-dist");
  EXPECT_EQ(j.at("sequences").size(), 4u);
  EXPECT_EQ(j.at("warnings").size(), 2u);
  // An absent tracker file: every ground-truth box of the sequence is a false negative.
  const auto& seq = j.at("classes").at("car").at("per_sequence").at("0008");
  EXPECT_EQ(seq.at("CLR_TP").get<double>(), 0);
  EXPECT_EQ(seq.at("CLR_FN").get<double>(), seq.at("num_gt_dets").get<double>());
}

TEST(EvalCommand, MalformedTrackerLineExitsTwoNamingFileAndLine) {
  const std::string c = test::reference_dir() + "/eval/kitti-s2";
  MOTBENCH_REQUIRE_DIR(c);
  const test::TempFolder dir("eval_bad");
  fs::create_directories(dir / "tracker");
  fs::copy_file(c + "/tracker/0005.txt", dir / "tracker" / "0005.txt");
  {
    std::ofstream f(dir / "tracker" / "0007.txt");
    f << "0 1 Car 0 0 -10 100 100 200 200 1.5 1.6 4.0 1.0 1.5 20.0 0.1 0.9\n"
      << "1 1 Car 0 0 -10 100 100 200 two 1.5 1.6 4.0 1.0 1.5 20.0 0.1 0.9\n";
  }
  const test::CommandResult r = run_motbench("eval --gt " + c + "/gt --seqmap " + c +
                                             "/seqmap --tracker " + (dir / "tracker").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("0007.txt:2: field '"), std::string::npos) << r.err;  // file, line, field
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(EvalCommand, UnknownSimilarityExitsTwo) {
  const test::TempFolder dir("eval_usage");
  const test::CommandResult r =
      run_motbench("eval --gt " + dir.string() + " --tracker " + dir.string() + " --sim 4d-iou");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("4d-iou"), std::string::npos) << r.err;
}

// Bad sAMOTA options and metric names: one line naming the option, exit 2, before any file is read.
TEST(EvalCommand, BadSamotaOptionsAndMetricNamesExitTwo) {
  const test::TempFolder dir("eval_samota_usage");
  const std::string base = "eval --gt " + dir.string() + " --tracker " + dir.string();
  const std::pair<const char*, const char*> cases[] = {
      {" --metrics hota,clear,samota --samota-iou 0", "--samota-iou: 0 is outside (0, 1]"},
      {" --metrics samota --samota-iou 1.5", "--samota-iou: 1.5 is outside (0, 1]"},
      {" --metrics samota --samota-iou -0.25", "--samota-iou: -0.25 is outside (0, 1]"},
      {" --metrics samota --samota-dim 4d", "--samota-dim: unknown dimension '4d'"},
      {" --metrics hota,mota", "unknown metric 'mota' (expected hota, clear, identity or samota)"},
      {" --metrics hota,hota", "metric 'hota' listed twice"},
  };
  for (const auto& [args, message] : cases) {
    const test::CommandResult r = run_motbench(base + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

// --metrics samota: AB3DMOT's table on the terminal and per class an "sAMOTA" object in the
// JSON, with its recall rows; the TrackEval fields are not written.
TEST(EvalCommand, SamotaIsReportedWhenAskedFor) {
  const std::string c = test::reference_dir() + "/eval/kitti-s1";
  MOTBENCH_REQUIRE_DIR(c);
  const test::TempFolder dir("eval_samota");
  const fs::path out = dir / "result.json";
  const test::CommandResult r =
      run_motbench("eval --gt " + c + "/gt --tracker " + c + "/tracker --seqmap " + c +
                   "/seqmap --metrics samota --samota-dim 2d --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("AB3DMOT evaluate.py, 2D IoU 0.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sAMOTA"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_whole_file(out));
  EXPECT_EQ(j.at("samota").at("dim"), "2d");
  EXPECT_EQ(j.at("samota").at("min_overlap"), 0.5);
  for (const char* cls : {"car", "pedestrian", "cyclist"}) {
    const nlohmann::json& m = j.at("classes").at(cls);
    EXPECT_FALSE(m.contains("HOTA")) << cls;
    const nlohmann::json& s = m.at("sAMOTA");
    for (const char* key : {"sAMOTA", "AMOTA", "AMOTP", "MOTA", "tp", "id_switches", "curves"})
      EXPECT_TRUE(s.contains(key)) << cls << " " << key;
    ASSERT_FALSE(s.at("curves").empty()) << cls;
    EXPECT_NEAR(s.at("curves")[0].at("recall_point").get<double>(), 0.025, 1e-15) << cls;
    EXPECT_GE(s.at("sAMOTA").get<double>(), 0.0) << cls;
  }
}

}  // namespace
}  // namespace motbench
