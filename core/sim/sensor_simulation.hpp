#pragma once
// Detections from ground truth: runs a SensorModel over the ground truth of a sequence (a
// synthetic scenario, or real KITTI / View-of-Delft labels) with an explicit seed.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/data/sequence.hpp"
#include "core/sim/sensor_model.hpp"

namespace motbench::sim {

// Detections per frame, sorted by class (car, pedestrian, cyclist) and then by falling score.
// Object velocities come from finite differences of the ground truth over `ego_poses`
// (world <- ego per frame; empty = the ego frame does not move), expressed in the axes of each
// frame's ego frame (over ground). Randomness is split into independent streams — one per
// ground-truth track, one per class for false positives — so that changing the clutter of a
// model leaves its true detections unchanged, and the same seed gives the same detections.
PerFrame<Detection> simulate_detections(const Sequence& sequence, const SensorModel& model,
                                        std::uint64_t seed,
                                        const std::vector<Eigen::Matrix4d>& ego_poses);
// The same, with the sequence's own ego poses.
PerFrame<Detection> simulate_detections(const Sequence& sequence, const SensorModel& model,
                                        std::uint64_t seed);

// `model` for a scene of another density: each class's false-positive rate scaled by the
// scene's ground-truth boxes of the class per frame over the model's objects_per_frame (then
// set to the scene's), so that false boxes per object stay as fitted. A class the scene does
// not hold, or without false boxes, is left as it is. Throws InputError naming `source` when a
// class the scene holds has no density (a model not written by sensor-fit, or by an older one).
SensorModel with_false_positives_per_object(SensorModel model, std::span<const Sequence> scene,
                                            const std::string& source);

// The two-state miss chain of a class at detection probability p and mean miss burst L:
// P(detected -> missed) and P(missed -> detected). Its stationary share of detected frames is
// p; L is raised to (1 - p) / p where a shorter burst is impossible.
struct MissChain {
  double p_miss_after_detection = 0;
  double p_detection_after_miss = 1;
};
MissChain miss_chain(double p, double mean_miss_burst);

}  // namespace motbench::sim
