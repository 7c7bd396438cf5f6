// Every file of ../shared/reference/samota (AB3DMOT evaluate.py's full-precision output for four
// trackers on the ten KITTI training sequences, 3D at 0.25 and 0.5, 2D at 0.5) must be matched:
// sAMOTA, AMOTA, AMOTP, the best-threshold values and every recall row, to 1e-9, counts exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/eval/samota.hpp"
#include "core/eval/samota_json.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "support/paths.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> reference_files() {
  std::vector<std::string> out;
  const fs::path root = fs::path(test::reference_dir()) / "samota";
  if (!fs::is_directory(root)) return {"absent"};
  for (const auto& f : fs::directory_iterator(root))
    if (f.path().extension() == ".json") out.push_back(f.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The tracker's three class files of one sequence, Car then Pedestrian then Cyclist, sorted
// stably by frame: the one file evaluate.py read.
PerFrame<TrackedObject> tracker_sequence(const fs::path& dir, const SeqmapEntry& s) {
  PerFrame<TrackedObject> out(s.num_frames);
  for (const char* cls : {"Car", "Pedestrian", "Cyclist"}) {
    const PerFrame<TrackedObject> part = read_tracker_file(
        (dir / cls / (s.sequence + ".txt")).string(), kitti_protocol(), s.num_frames);
    for (std::size_t f = 0; f < part.size(); ++f)
      out[f].insert(out[f].end(), part[f].begin(), part[f].end());
  }
  return out;
}

class SamotaReferenceTest : public testing::TestWithParam<std::string> {};

TEST_P(SamotaReferenceTest, MatchesEvaluatePy) {
  const fs::path root = fs::path(test::reference_dir()) / "samota";
  MOTBENCH_REQUIRE_DIR(root.string());
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti/label_02");
  const std::string file = GetParam();
  std::ifstream in(root / file);
  const nlohmann::json expected = nlohmann::json::parse(in);
  const std::string tracker = file.substr(0, file.find('-'));
  const fs::path tracker_dir =
      fs::path(test::reference_dir()) / "trackers" / (tracker + "-kitti-pointrcnn");
  MOTBENCH_REQUIRE_DIR(tracker_dir.string());
  const SamotaDimension dim = *parse_samota_dimension(expected.at("dim").get<std::string>());
  SamotaSettings settings = default_samota_settings(dim);
  settings.min_overlap = expected.at("thres").get<double>();

  std::vector<LoadedSequence> sequences;
  for (const SeqmapEntry& s : read_seqmap((root / "seqmap.train").string()))
    sequences.push_back(
        {s.sequence,
         read_ground_truth_file(test::data_dir() + "/kitti/label_02/" + s.sequence + ".txt",
                                kitti_protocol(), s.num_frames),
         tracker_sequence(tracker_dir, s)});
  for (const auto& [name, cls_expected] : expected.at("classes").items()) {
    SCOPED_TRACE(name);
    const Category cls = *parse_tracked_category(name);
    std::vector<Samota> parts;
    for (const LoadedSequence& s : sequences)
      parts.push_back(evaluate_samota(s.view(), cls, settings));
    const nlohmann::json got = samota_to_json(combine_samota(parts));
    for (const char* key : {"sAMOTA", "AMOTA", "AMOTP"})
      EXPECT_NEAR(got.at(key).get<double>(), cls_expected.at(key).get<double>(), 1e-9) << key;
    const auto expect_row = [](const nlohmann::json& want, const nlohmann::json& have,
                               const std::string& where) {
      for (const auto& [field, value] : want.items()) {
        SCOPED_TRACE(where + "/" + field);
        ASSERT_TRUE(have.contains(field));
        if (value.is_number_integer())
          EXPECT_EQ(have.at(field).get<long>(), value.get<long>());
        else if (value.is_null())
          EXPECT_TRUE(have.at(field).is_null());
        else
          EXPECT_NEAR(have.at(field).get<double>(), value.get<double>(), 1e-9);
      }
    };
    expect_row(cls_expected.at("best"), got, "best");
    const nlohmann::json& rows = cls_expected.at("per_recall");
    ASSERT_EQ(got.at("curves").size(), rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      expect_row(rows[r], got.at("curves")[r], "per_recall/" + std::to_string(r));
  }
}

INSTANTIATE_TEST_SUITE_P(AllFiles, SamotaReferenceTest, testing::ValuesIn(reference_files()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string s = fs::path(info.param).stem().string();
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

}  // namespace
}  // namespace motbench
