// Every reference case of ../shared/reference/eval (TrackEval's own numbers on real KITTI and
// View-of-Delft ground truth with faulty tracker files) must be reproduced in every field, per
// class, combined and per sequence, to 1e-9.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/eval/results_json.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "support/expect_json_near.hpp"
#include "support/paths.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

struct ReferenceCase {
  std::string dir;       // case folder
  std::string expected;  // expected/NAME.json
};

std::string case_label(const ReferenceCase& c) {
  std::string s = fs::path(c.dir).filename().string() + "_" + fs::path(c.expected).stem().string();
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

std::vector<ReferenceCase> reference_cases() {
  std::vector<ReferenceCase> out;
  const fs::path root = fs::path(test::reference_dir()) / "eval";
  if (!fs::is_directory(root)) return {ReferenceCase{"absent", "absent"}};
  for (const auto& d : fs::directory_iterator(root)) {
    if (!d.is_directory() || !fs::is_directory(d.path() / "expected")) continue;
    for (const auto& f : fs::directory_iterator(d.path() / "expected"))
      if (f.path().extension() == ".json") out.push_back({d.path().string(), f.path().string()});
  }
  std::sort(out.begin(), out.end(), [](const ReferenceCase& a, const ReferenceCase& b) {
    return case_label(a) < case_label(b);
  });
  return out;
}

// The settings a reference file was computed with: its protocol (by case name), similarity and
// height rule.
EvalSettings settings_of(const ReferenceCase& c, const nlohmann::json& expected) {
  const bool vod = fs::path(c.dir).filename().string().rfind("vod", 0) == 0;
  EvalSettings s = default_settings(vod ? vod_protocol() : kitti_protocol());
  s.similarity.kind = *parse_similarity(expected.at("sim").get<std::string>());
  s.min_height = expected.at("preprocessing").at("min_height").get<double>();
  return s;
}

class ReferenceCaseTest : public testing::TestWithParam<ReferenceCase> {};

TEST_P(ReferenceCaseTest, MatchesTrackEvalInEveryField) {
  const ReferenceCase& c = GetParam();
  MOTBENCH_REQUIRE_DIR(c.dir);
  std::ifstream in(c.expected);
  const nlohmann::json expected = nlohmann::json::parse(in);
  const EvalSettings settings = settings_of(c, expected);
  const FileEvaluation result =
      evaluate_files(EvalInputs{c.dir + "/gt", c.dir + "/tracker", c.dir + "/seqmap"}, settings);
  EXPECT_TRUE(result.warnings.empty());
  const nlohmann::ordered_json actual = evaluation_to_json(result.evaluation);
  int compared = 0;
  const nlohmann::json& classes = expected.at("results").at("tracker");
  ASSERT_EQ(classes.size(), 3u);
  for (const auto& [cls, fields] : classes.items()) {
    ASSERT_TRUE(actual.at("classes").contains(cls)) << cls;
    // Every sequence of the case has its per_sequence block (so all of them are compared).
    ASSERT_EQ(fields.at("per_sequence").size(), expected.at("sequences").size()) << cls;
    for (const auto& [seq, frames] : expected.at("sequences").items())
      ASSERT_TRUE(fields.at("per_sequence").contains(seq)) << cls << " " << seq;
    test::expect_json_near(fields, actual.at("classes").at(cls), 1e-9, cls, compared);
  }
  // 3 classes x (1 + sequences) x (52 fields + 11 curves x 19).
  const int per_block = 52 + 11 * 19;
  EXPECT_EQ(compared, 3 * (1 + static_cast<int>(expected.at("sequences").size())) * per_block);
}

// Computing only the pairs that can be nonzero (the search of fill_similarity, from a frame's
// first cell) and computing every pair give the same bytes on every case.
TEST_P(ReferenceCaseTest, CandidatePairsAndEveryPairGiveTheSameResults) {
  const ReferenceCase& c = GetParam();
  MOTBENCH_REQUIRE_DIR(c.dir);
  std::ifstream in(c.expected);
  EvalSettings settings = settings_of(c, nlohmann::json::parse(in));
  const EvalInputs inputs{c.dir + "/gt", c.dir + "/tracker", c.dir + "/seqmap"};
  settings.similarity.windowed_from_cells = 0;
  const std::string windowed =
      evaluation_to_json(evaluate_files(inputs, settings).evaluation).dump();
  settings.similarity.windowed_from_cells = std::numeric_limits<std::size_t>::max();
  const std::string every_pair =
      evaluation_to_json(evaluate_files(inputs, settings).evaluation).dump();
  EXPECT_EQ(windowed, every_pair);
  EXPECT_GT(windowed.size(), 1000u);
}

// The parameterised test above covers every case folder and every expected file.
TEST(ReferenceCases, EveryFolderAndExpectedFileIsTested) {
  const fs::path root = fs::path(test::reference_dir()) / "eval";
  MOTBENCH_REQUIRE_DIR(root.string());
  std::vector<std::string> labels;
  for (const ReferenceCase& c : reference_cases()) labels.push_back(case_label(c));
  std::vector<std::string> expected;
  for (const char* k : {"kitti_s1", "kitti_s2", "kitti_s3"})
    for (const char* sim : {"2d_iou", "3d_iou", "3d_iou_no_min_height", "bev_iou", "center_dist"})
      expected.push_back(std::string(k) + "_" + sim);
  for (const char* v : {"vod_s1", "vod_s2"})
    for (const char* sim : {"vod_3d_iou", "vod_bev_iou", "vod_center_dist"})
      expected.push_back(std::string(v) + "_" + sim);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(labels, expected);
  std::size_t folders = 0;
  for (const auto& d : fs::directory_iterator(root)) folders += d.is_directory();
  EXPECT_EQ(folders, 5u);
}

INSTANTIATE_TEST_SUITE_P(AllCases, ReferenceCaseTest, testing::ValuesIn(reference_cases()),
                         [](const testing::TestParamInfo<ReferenceCase>& info) {
                           return case_label(info.param);
                         });

}  // namespace
}  // namespace motbench
