// `motbench data info` end to end: the built-in benchmark, KITTI and View-of-Delft with the
// figures of shared/data/README.md, and errors that exit 2 naming file, line and field.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>

#include "core/io/text_file.hpp"
#include "core/sim/synthetic_dataset.hpp"
#include "run_motbench.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::run_motbench;

TEST(DataCommand, SyntheticBenchmarkByDefault) {
  const auto r = run_motbench("data info");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "dataset synthetic: convention kitti-camera, protocol vod")) << r.out;
  EXPECT_TRUE(
      contains(r.out, "splits: train (8 sequences), val (4 sequences), all (12 sequences)"));
  EXPECT_TRUE(contains(r.out, "split all: 12 sequences, 2400 frames"));
  // The counts of the library's own dataset, frame by frame.
  const auto ds = make_synthetic_dataset();
  std::size_t pedestrians = 0, labels = 0;
  for (const auto& seq : ds->sequences("all")) {
    const Sequence s = ds->load(seq, {"labels"});
    for (std::size_t f = 0; f < s.num_frames(); ++f) {
      for (const auto& g : s.ground_truth[f]) pedestrians += g.category == Category::Pedestrian;
      for (const auto& d : s.detections.at("labels")[f])
        labels += d.category == Category::Pedestrian;
    }
  }
  EXPECT_EQ(labels, pedestrians);  // the labels source is the perfect sensor
  EXPECT_TRUE(contains(r.out, fmt::format("  pedestrian{:>14}", pedestrians))) << r.out;
  for (const char* source : {"radar", "lidar", "labels"})
    EXPECT_TRUE(
        contains(r.out, fmt::format("detections {}: 12 of 12 sequences, 2400 frames", source)));
  // Scores of the labels are 1 at every quantile; radar scores are cut at 0.1 (sensor_model.cpp).
  EXPECT_TRUE(contains(r.out, "1.000   1.000   1.000   1.000   1.000"));
  const auto val = run_motbench("data info --split val --detections radar");
  EXPECT_TRUE(contains(val.out, "split val: 4 sequences, 800 frames: 0008 0009 0010 0011"))
      << val.out;
  EXPECT_FALSE(contains(val.out, "detections lidar"));
}

TEST(DataCommand, KittiFiguresOfTheDataReadme) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  const auto r =
      run_motbench("data info --dataset kitti --detections pointrcnn --data " + test::data_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(
      contains(r.out, "splits: all (21 sequences), train (10 sequences), val (11 sequences)"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "detections pointrcnn: 21 of 21 sequences"));
  // PointRCNN: Car 48,553 boxes, Pedestrian 23,462, Cyclist 8,456.
  EXPECT_TRUE(contains(r.out, "  car                 48553")) << r.out;
  EXPECT_TRUE(contains(r.out, "  pedestrian          23462"));
  EXPECT_TRUE(contains(r.out, "  cyclist              8456"));
  const auto val = run_motbench(
      "data info --dataset kitti --split val --detections labels --data " + test::data_dir());
  EXPECT_TRUE(
      contains(val.out,
               "split val: 11 sequences, 3908 frames: 0001 0006 0008 0010 0012 0013 0014 0015 "
               "0016 0018 0019"))
      << val.out;
  const auto train = run_motbench(
      "data info --dataset kitti --split train --detections labels "
      "--data " +
      test::data_dir());
  EXPECT_TRUE(contains(train.out, "0000 0002 0003 0004 0005 0007 0009 0011 0017 0020"))
      << train.out;
}

TEST(DataCommand, ViewOfDelftValWithSmurf) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod");
  const auto r = run_motbench("data info --dataset vod --split val --data " + test::data_dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "dataset vod: convention vod-radar, protocol vod")) << r.out;
  EXPECT_TRUE(contains(r.out, "split val: 4 sequences, 1296 frames: 0000 0008 0012 0018"));
  EXPECT_TRUE(
      contains(r.out, "splits: all (17 sequences), train (13 sequences), val (4 sequences)"));
  // SMURF covers clips 0008 (35 frames) and 0018 (283); scores in [0.1, 1].
  EXPECT_TRUE(contains(r.out, "detections smurf: 2 of 4 sequences, 318 frames")) << r.out;
  EXPECT_TRUE(contains(r.out, "0.100")) << r.out;
}

TEST(DataCommand, ErrorsExitTwoNamingFileLineAndField) {
  const auto unknown = run_motbench("data info --dataset nowhere_dataset");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(contains(unknown.err, "unknown dataset 'nowhere_dataset'")) << unknown.err;
  const auto split = run_motbench("data info --split test");
  EXPECT_EQ(split.exit_code, 2);
  EXPECT_TRUE(contains(split.err, "unknown split 'test'")) << split.err;
  const auto source = run_motbench("data info --detections sonar");
  EXPECT_EQ(source.exit_code, 2);
  EXPECT_TRUE(contains(source.err, "unknown detection source 'sonar'")) << source.err;
  // A value of the command line is named by its flag, as a file by its name.
  EXPECT_TRUE(contains(source.err, "motbench: --detections: field 'detections': unknown"))
      << source.err;

  // A KITTI-layout folder whose label file has a zero width on line 2.
  const test::TempFolder dir("data_info_bad");
  write_file_atomically((dir / "evaluate_tracking.seqmap").string(), "0000 empty 000000 000005\n");
  write_file_atomically((dir / "label_02/0000.txt").string(),
                        "0 0 Car 0 0 -1 1 2 3 4 1.5 1.6 4 1 1 10 0\n"
                        "1 0 Car 0 0 -1 1 2 3 4 1.5 0 4 1 1 10 0\n");
  const auto bad = run_motbench("data info --dataset " + dir.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "label_02/0000.txt")) << bad.err;
  EXPECT_TRUE(contains(bad.err, "2")) << bad.err;
  EXPECT_TRUE(contains(bad.err, "w")) << bad.err;
  EXPECT_TRUE(contains(bad.err, "not positive")) << bad.err;
  fs::remove_all(dir);
}

TEST(DataCommand, HelpDocumentsEveryOption) {
  const auto r = run_motbench("data info --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--dataset", "--detections", "--split", "--data"})
    EXPECT_TRUE(contains(r.out, option)) << option;
  EXPECT_EQ(run_motbench("data").exit_code, 2);  // a subcommand is required
}

}  // namespace
}  // namespace motbench
