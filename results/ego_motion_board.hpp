#pragma once
// EgoMotionBoard: the seed paper's Table 3 on the synthetic benchmark — trackers on its perfect
// detections (the labels source) with the ego motion taken three ways: the true poses, a
// stationary ego (no compensation: "ego_motion": false) and an estimate of the poses with
// random-walk noise (what `motbench simulate --ego-translation-noise/--ego-yaw-noise` writes).
// Ground truth is always relative to the true pose.

#include <optional>
#include <string>
#include <vector>

#include "optim/parallel_runner.hpp"
#include "results/table.hpp"

namespace motbench {

struct EgoMotionBoardOptions {
  std::vector<std::string> presets{"ab3dmot"};
  std::string split = "val";
  double translation_noise = 0.05;  // m per frame, of the estimated poses
  double yaw_noise = 0.002;         // rad per frame
};

// Rows "PRESET: true ego motion", "PRESET: stationary ego", "PRESET: estimated ego motion" per
// preset (with its parameter set for the labels' units); columns HOTA DetA AssA MOTA MOTP of the
// class average (car, pedestrian, cyclist) under the benchmark's BEV centre distance (d0 = 4 m).
// Nothing when stopped.
std::optional<Table> run_ego_motion_board(const EgoMotionBoardOptions& options,
                                          const RunControl& control);

}  // namespace motbench
