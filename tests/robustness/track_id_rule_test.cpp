// The one track-id rule (core/data/track_id_check.hpp) in every reader of KITTI-format tracking
// files: a track id at most once per frame and class. The same id in one frame for a car and a
// pedestrian is accepted; twice for one class it is an error naming the later line.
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

}  // namespace
}  // namespace motbench
