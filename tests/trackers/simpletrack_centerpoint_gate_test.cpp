// The gate changes nothing for the simpletrack and centerpoint presets as a whole (NMS, both
// association stages, the detection-velocity back-projection): outputs with "gate": true and
// false are identical, bit for bit — on the KITTI PointRCNN training split with the
// kitti-pointrcnn parameters and with the presets' own values, and on a dense moving scene
// whose detections carry velocities and probability scores.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/datasets/dataset_catalogue.hpp"
#include "support/dense_scene.hpp"
#include "support/paths.hpp"
#include "trackers/kitti_reference_run.hpp"
#include "trackers/scene_stepper.hpp"

namespace motbench {
namespace {

MultiClassTracker tracker(const std::string& preset, const std::string& params, bool gate) {
  return test::tracker_with(preset, {{"pipeline", {{"gate", gate}}}}, params);
}

// Number of rows, or -1 when the two outputs differ in any id, class, box entry or score.
long long rows_if_identical(const PerFrame<TrackedObject>& a, const PerFrame<TrackedObject>& b) {
  if (a.size() != b.size()) return -1;
  long long rows = 0;
  for (std::size_t f = 0; f < a.size(); ++f) {
    if (a[f].size() != b[f].size()) return -1;
    for (std::size_t i = 0; i < a[f].size(); ++i) {
      const TrackedObject &x = a[f][i], &y = b[f][i];
      const Box &p = x.box, &q = y.box;
      if (x.track_id != y.track_id || x.category != y.category || x.score != y.score ||
          p.x != q.x || p.y != q.y || p.z != q.z || p.l != q.l || p.w != q.w || p.h != q.h ||
          p.yaw != q.yaw)
        return -1;
      ++rows;
    }
  }
  return rows;
}

class PresetGate : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(PresetGate, SameResultsWithAndWithoutTheGateOnKittiPointRcnn) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  const auto [preset, params] = GetParam();
  const auto dataset = open_dataset("kitti", test::data_dir());
  MultiClassTracker gated = tracker(preset, params, true), ungated = tracker(preset, params, false);
  long long rows = 0;
  for (const std::string& s : test::kitti_training_split()) {
    const Sequence sequence = dataset->load(s, {"pointrcnn"});
    const long long n =
        rows_if_identical(gated.run(sequence, "pointrcnn"), ungated.run(sequence, "pointrcnn"));
    EXPECT_GE(n, 0) << "sequence " << s;
    rows += n;
  }
  EXPECT_GT(rows, 10000);
}

TEST_P(PresetGate, SameResultsWithAndWithoutTheGateOnADenseMovingScene) {
  const auto [preset, params] = GetParam();
  // 300 objects on a 100 m square up to 15 m/s, with noisy velocities and probability scores.
  test::DenseScene scene;
  scene.velocities = true;
  const PerFrame<Detection> detections = test::dense_scene(scene);
  const Sequence seq = test::dense_sequence(scene);
  MultiClassTracker gated = tracker(preset, params, true), ungated = tracker(preset, params, false);
  EXPECT_GT(rows_if_identical(gated.run(seq, detections), ungated.run(seq, detections)), 1000);
}

INSTANTIATE_TEST_SUITE_P(
    SimpleTrackAndCenterPoint, PresetGate,
    ::testing::Values(std::pair<std::string, std::string>{"simpletrack", ""},
                      std::pair<std::string, std::string>{"simpletrack", "kitti-pointrcnn"},
                      std::pair<std::string, std::string>{"simpletrack", "vod-smurf"},
                      std::pair<std::string, std::string>{"centerpoint", ""},
                      std::pair<std::string, std::string>{"centerpoint", "kitti-pointrcnn"},
                      std::pair<std::string, std::string>{"centerpoint", "vod-smurf"}),
    [](const auto& info) {
      std::string name =
          info.param.first + "_" + (info.param.second.empty() ? "preset" : info.param.second);
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

}  // namespace
}  // namespace motbench
