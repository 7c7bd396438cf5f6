// `motbench track` end to end: one KITTI-format file per sequence with every class and ids
// unique across classes, byte-identical to the library's own run and whatever the thread count;
// --print-config shows the layered configuration; configuration errors exit 2 naming the JSON
// path.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/run_motbench.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "trackers/kitti_reference_run.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using test::run_motbench;

TEST(TrackCommand, WritesTheLibrarysResultsForEverySequence) {
  const test::TempFolder dir("track_synthetic");
  const auto r = run_motbench("track --dataset synthetic --preset ab3dmot --threads 2 --out " +
                              (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto dataset = open_dataset("synthetic", find_data_root());
  const auto names = dataset->sequences("val");
  ASSERT_FALSE(names.empty());
  std::set<std::string> classes_seen;
  for (const std::string& name : names) {
    const fs::path file = dir / "out" / (name + ".txt");
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    const std::string written = test::read_whole_file(file);
    // The same as tracking the sequence through the library: the command adds nothing.
    const Sequence sequence = dataset->load(name, {"radar"});
    MultiClassTracker tracker = build_tracker("ab3dmot");
    EXPECT_EQ(written,
              format_tracking_results(tracker.run(sequence, "radar"), dataset->convention()))
        << name;
    // Every class in one file, each id belonging to one class only.
    std::map<int, std::string> class_of_id;
    std::istringstream lines(written);
    std::string line;
    while (std::getline(lines, line)) {
      std::istringstream row(line);
      int frame = 0, id = 0;
      std::string type;
      row >> frame >> id >> type;
      const auto [it, fresh] = class_of_id.emplace(id, type);
      EXPECT_EQ(it->second, type) << name << ": id " << id << " used by two classes";
      classes_seen.insert(type);
    }
    EXPECT_FALSE(class_of_id.empty()) << name;
  }
  EXPECT_GE(classes_seen.size(), 2u);
}

TEST(TrackCommand, OutputDoesNotDependOnTheThreadCount) {
  const test::TempFolder dir("track_threads");
  for (const char* threads : {"1", "2"}) {
    const auto r = run_motbench(std::string("track --preset ab3dmot-mh --threads ") + threads +
                                " --out " + (dir / threads).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "1")) {
    ++files;
    EXPECT_EQ(test::read_whole_file(e.path()),
              test::read_whole_file(dir / "2" / e.path().filename()));
  }
  EXPECT_GT(files, 0u);
}

TEST(TrackCommand, SequencesOptionTracksOnlyThose) {
  const auto dataset = open_dataset("synthetic", find_data_root());
  const std::string first = dataset->sequences("all").front();
  const test::TempFolder dir("track_sequences");
  const auto r = run_motbench("track --preset ab3dmot-all --sequences " + first + " --out " +
                              (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "out")) {
    ++files;
    EXPECT_EQ(e.path().filename().string(), first + ".txt");
  }
  EXPECT_EQ(files, 1u);
}

TEST(TrackCommand, PrintConfigShowsTheLayeredPipelinePerClass) {
  const test::TempFolder dir("track_print");
  std::ofstream(dir / "mine.json") << R"({"classes": {"car": {"life": {"max_age": 5}}}})";
  const auto r = run_motbench("track --preset ab3dmot --params kitti-pointrcnn --config " +
                              (dir / "mine.json").string() + " --print-config");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // preset: bottom reference point; params: the 2022 per-class settings; config file: max_age.
  EXPECT_EQ(j["classes"]["car"]["prediction"]["reference_point"], "bottom");
  EXPECT_EQ(j["classes"]["car"]["similarity"]["type"], "giou_3d");
  EXPECT_EQ(j["classes"]["car"]["similarity"]["threshold"], -0.2);
  EXPECT_EQ(j["classes"]["car"]["life"]["max_age"], 5);
  EXPECT_EQ(j["classes"]["pedestrian"]["association"]["type"], "greedy");
  EXPECT_EQ(j["classes"]["pedestrian"]["life"]["min_hits"], 1);
  EXPECT_EQ(j["classes"]["cyclist"]["similarity"]["type"], "center_distance_3d");
}

TEST(TrackCommand, ListPresetsNamesEveryPresetWithItsParameterSets) {
  const auto r = run_motbench("track --list-presets");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"ab3dmot ", "ab3dmot-mh ", "ab3dmot-all ", "kitti-pointrcnn"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

// The acceptance run through the command: `ab3dmot` + `kitti-pointrcnn` on two KITTI training
// sequences gives the original AB3DMOT's rows (six decimals, 1e-4) in the same tracks, class by
// class, from the one file per sequence it writes.
TEST(TrackCommand, ReproducesTheOriginalAb3dmotOnKitti) {
  const std::string reference = test::reference_dir() + "/trackers/ab3dmot-kitti-pointrcnn";
  MOTBENCH_REQUIRE_DIR(reference);
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  const test::TempFolder dir("track_kitti");
  const auto r = run_motbench("track --dataset " + test::data_dir() +
                              "/kitti --detections pointrcnn --preset ab3dmot --params "
                              "kitti-pointrcnn --sequences 0000,0011 --out " +
                              (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto dataset = open_dataset(test::data_dir() + "/kitti", find_data_root());
  for (const std::string seq : {"0000", "0011"}) {
    const std::size_t frames = dataset->num_frames(seq);
    const std::string written = test::read_whole_file(dir / "out" / (seq + ".txt"));
    for (const std::string cls : {"Car", "Pedestrian", "Cyclist"}) {
      // Our rows of one class as a file of their own.
      std::ostringstream rows;
      std::istringstream lines(written);
      std::string line;
      while (std::getline(lines, line)) {
        std::istringstream row(line);
        std::string frame, id, type;
        row >> frame >> id >> type;
        if (type == cls) rows << line << "\n";
      }
      const fs::path mine = dir / (seq + "_" + cls + ".txt");
      std::ofstream(mine) << rows.str();
      EXPECT_EQ(test::compare_with_reference(
                    test::read_reference_rows(reference + "/" + cls + "/" + seq + ".txt", frames),
                    test::read_reference_rows(mine.string(), frames), 1e-4),
                "")
          << seq << " " << cls;
    }
  }
}

struct BadConfig {
  const char* json;
  const char* path;  // the JSON path the error must name
};

TEST(TrackCommand, ConfigurationErrorsExitTwoNamingTheJsonPath) {
  const BadConfig cases[] = {
      {R"({"pipeline": {"similarity": {"type": "iou_4d"}}})", "/classes/car/similarity/type"},
      {R"({"classes": {"cyclist": {"life": {"max_age": -3}}}})", "/classes/cyclist/life/max_age"},
      {R"({"classes": {"car": {"life": {"min_hits": "three"}}}})", "/classes/car/life/min_hits"},
      {R"({"pipeline": {"similarity": {"treshold": 3}}})", "/classes/car/similarity/treshold"},
  };
  const test::TempFolder dir("track_errors");
  for (const BadConfig& c : cases) {
    std::ofstream(dir / "bad.json") << c.json;
    const auto r = run_motbench("track --preset ab3dmot --config " + (dir / "bad.json").string() +
                                " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << c.json;
    EXPECT_NE(r.err.find(c.path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing is written for a bad configuration";
  }
}

TEST(TrackCommand, UnknownPresetExitsTwo) {
  const test::TempFolder dir("track_unknown");
  const auto r = run_motbench("track --preset nosuch --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nosuch"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace motbench
