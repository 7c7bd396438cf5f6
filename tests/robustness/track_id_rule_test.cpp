// The rules of core/data/kitti_object_file.hpp in every reader of KITTI-format tracking files.
// The one track-id rule (core/data/track_id_check.hpp): a track id at most once per frame and
// class. The same id in one frame for a car and a pedestrian is accepted; twice for one class it
// is an error naming the later line. The frame range and the class names: one message from
// every reader. Frame order: the dataset's files must ascend, the evaluator reads any order.
#include <gtest/gtest.h>

#include <functional>

#include "core/data/ground_truth_file.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/eval/protocol.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "robustness_support.hpp"

namespace motbench {
namespace {

// A row of `type` with track id `id` in `frame`, scored 0.9 (ground-truth readers take the
// score column too: View-of-Delft labels carry one).
std::string row(int frame, int id, const std::string& type) {
  return std::to_string(frame) + " " + std::to_string(id) + " " + type +
         " 0 0 -1.5 100 150 200 250 1.5 1.6 3.9 2.0 1.7 20.0 -1.57 0.9\n";
}

struct NamedReader {
  std::string name;
  std::function<void(const std::string& path)> read;
};

std::vector<NamedReader> readers() {
  static const Protocol protocol = kitti_protocol();
  return {
      {"dataset ground truth",
       [](const std::string& p) {
         (void)read_ground_truth_file(p, 3, FileConvention::KittiCamera);
       }},
      {"tracking results",
       [](const std::string& p) {
         (void)read_tracking_results(p, 3, FileConvention::KittiCamera);
       }},
      {"evaluator ground truth",
       [](const std::string& p) { (void)read_ground_truth_file(p, protocol, 3); }},
      {"evaluator tracker file",
       [](const std::string& p) { (void)read_tracker_file(p, protocol, 3); }},
  };
}

TEST(TrackIdRule, OneIdInOneFrameForTwoClassesIsAccepted) {
  test::TempFolder dir("track_id_rule");
  const std::string path =
      dir.write("seq.txt", row(0, 7, "Car") + row(0, 7, "Pedestrian") + row(1, 7, "Car"));
  for (const auto& r : readers()) EXPECT_NO_THROW(r.read(path)) << r.name;
}

TEST(TrackIdRule, OneIdTwiceInOneFrameForOneClassIsAnError) {
  test::TempFolder dir("track_id_rule");
  const std::string path = dir.write(
      "seq.txt", row(0, 7, "Car") + row(0, 7, "Pedestrian") + row(0, 3, "Car") + row(0, 7, "Car"));
  for (const auto& r : readers()) {
    SCOPED_TRACE(r.name);
    test::expect_named_error([&] { r.read(path); }, path, "4", "id",
                             "id 7 occurs twice in frame 0 for class car (first on line 1)");
  }
}

TEST(KittiObjectRules, EveryReaderNamesTheSameFrameAndClassErrors) {
  test::TempFolder dir("kitti_object_rules");
  const std::string beyond = dir.write("beyond.txt", row(0, 1, "Car") + row(3, 2, "Car"));
  const std::string unknown = dir.write("unknown.txt", row(0, 1, "Car") + row(1, 2, "Bus"));
  for (const auto& r : readers()) {
    SCOPED_TRACE(r.name);
    test::expect_named_error([&] { r.read(beyond); }, beyond, "2", "frame",
                             "frame 3 is beyond the sequence's 3 frames (0 to 2, from the seqmap)");
    test::expect_named_error([&] { r.read(unknown); }, unknown, "2", "type",
                             "unknown class 'Bus' for the kitti-camera convention");
  }
}

TEST(KittiObjectRules, AKittiTypeNameReadAsViewOfDelftSaysHowToReadTheFolder) {
  // A folder `simulate --from vod` writes holds KITTI names (`Misc`) in the KITTI camera frame;
  // read with the vod protocol's own convention (eval --gt DIR --protocol vod) it is refused with
  // the way that reads it. A name neither convention knows gets the plain message.
  test::TempFolder dir("kitti_object_rules");
  const std::string misc = dir.write("misc.txt", row(0, 1, "Car") + row(1, 2, "Misc"));
  const std::string bus = dir.write("bus.txt", row(0, 1, "Car") + row(1, 2, "Bus"));
  const Protocol vod = vod_protocol();
  test::expect_named_error([&] { (void)read_ground_truth_file(misc, vod, 3); }, misc, "2", "type",
                           "unknown class 'Misc' for the vod-radar convention (a KITTI type "
                           "name: a folder in KITTI layout, as motbench simulate writes, is read "
                           "in its own convention with --dataset FOLDER)");
  test::expect_named_error([&] { (void)read_ground_truth_file(bus, vod, 3); }, bus, "2", "type",
                           "unknown class 'Bus' for the vod-radar convention");
}

TEST(KittiObjectRules, DatasetFilesAscendTheEvaluatorReadsAnyOrder) {
  test::TempFolder dir("kitti_object_rules");
  const std::string unsorted =
      dir.write("unsorted.txt", row(1, 1, "Car") + row(0, 2, "Car") + row(1, 3, "Pedestrian"));
  const std::string sorted =
      dir.write("sorted.txt", row(0, 2, "Car") + row(1, 1, "Car") + row(1, 3, "Pedestrian"));
  const std::vector<NamedReader> all = readers();
  for (std::size_t i : {0u, 1u}) {
    SCOPED_TRACE(all[i].name);
    test::expect_named_error([&] { all[i].read(unsorted); }, unsorted, "2", "frame",
                             "frame 0 comes after frame 1 (frames out of order)");
  }
  const Protocol protocol = kitti_protocol();
  const auto a = read_tracker_file(unsorted, protocol, 3);
  const auto b = read_tracker_file(sorted, protocol, 3);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(a[0].size(), 1u);
  ASSERT_EQ(a[1].size(), 2u);
  EXPECT_EQ(a[0][0].track_id, b[0][0].track_id);
  EXPECT_EQ(a[1][0].track_id, 1);
  EXPECT_EQ(a[1][1].category, Category::Pedestrian);  // file order kept within a frame
  EXPECT_EQ(read_ground_truth_file(unsorted, protocol, 3)[1].size(), 2u);
}

TEST(KittiObjectRules, OnlyDatasetFilesRefuseNegativeIdsOnObjects) {
  test::TempFolder dir("kitti_object_rules");
  const std::string negative =
      dir.write("negative.txt", row(0, -1, "Car") + row(0, -1, "DontCare"));
  const std::vector<NamedReader> all = readers();
  for (std::size_t i : {0u, 1u}) {
    SCOPED_TRACE(all[i].name);
    test::expect_named_error([&] { all[i].read(negative); }, negative, "1", "id",
                             "track id -1 is negative on a 'Car' object");
  }
  const std::string dontcare = dir.write("dontcare.txt", row(0, -1, "DontCare"));
  for (const auto& r : readers()) EXPECT_NO_THROW(r.read(dontcare)) << r.name;
  for (std::size_t i : {2u, 3u}) EXPECT_NO_THROW(all[i].read(negative)) << all[i].name;
}

}  // namespace
}  // namespace motbench
