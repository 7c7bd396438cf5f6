#pragma once
// Sensor fit: measures how real detections relate to ground truth, per class — recall by range,
// miss bursts, box errors, false-positive rate, persistence and placement, score distributions —
// and turns the measurement into a SensorModel that reproduces it.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/data/sequence.hpp"
#include "core/sim/sensor_model.hpp"

namespace motbench::sim {

// A false box whose compensated radial velocity is within this of zero stands still (m/s).
inline constexpr double kStaticRadialSpeed = 0.25;

struct SensorFitOptions {
  // A detection matches a ground-truth object of its class within this BEV centre distance
  // (greedy, nearest pairs first): the View-of-Delft tracking convention, alpha = 0.5 of
  // max(0, 1 - d / 4 m).
  double match_distance = 2.0;
  double range_bin = 10.0;               // m, steps of the detection-probability table
  std::size_t min_objects_per_bin = 20;  // sparser bins are merged into the previous one
  double persistence_distance = 1.0;     // m: a false detection this close to one of the previous
                                         // frame continues it
  double near_object_distance = 6.0;     // m: false detections nearer a real object are "near"
};

// What the detections of one class did on a set of sequences.
struct ClassDetectionStatistics {
  std::size_t frames = 0, ground_truth = 0, matched = 0, false_positives = 0;
  double mean_miss_burst = 0;  // mean observed run of misses between two detections (0: none)
  double mean_true_score = 0, mean_false_score = 0;  // of matched / unmatched detections
  // Share of the false detections near an object (within near_object_distance) whose nearest
  // object is detected in the same frame.
  double near_false_detected_share = 0;
  // Share of the near false detections that move with their object (follow_fraction).
  double near_false_follow_share = 0;
  // How detections of one object hang together (tracks with at least 10 labelled frames):
  std::size_t tracks = 0;
  double track_recall_variance = 0;  // population variance of the tracks' recalls
  // Pearson correlation of those tracks' recalls with their mean true score (tracks with two
  // hits or more; 0 with fewer than five): the objects seen most often score highest.
  double recall_score_correlation = 0;
  // Lag-1 correlation of the centre errors (x and y pooled) of an object's hits in consecutive
  // frames, robust: 1 - (1.4826 MAD of the frame-to-frame change)^2 / (2 (1.4826 MAD)^2).
  double position_error_correlation = 0;
  double recall() const { return ground_truth ? double(matched) / double(ground_truth) : 0.0; }
  double false_positives_per_frame() const {
    return frames ? double(false_positives) / double(frames) : 0.0;
  }
};

struct DetectionStatistics {
  ClassDetectionStatistics car, pedestrian, cyclist;
  const ClassDetectionStatistics& for_category(Category c) const;
};

// Counts over every frame of `sequences`, against `sequence.detections.at(source)`; throws
// InputError when a sequence lacks the source.
DetectionStatistics measure_detections(std::span<const Sequence> sequences,
                                       const std::string& source,
                                       const SensorFitOptions& options = {});

struct SensorFit {
  SensorModel model;
  DetectionStatistics measured;
};

// The model named `name` that reproduces the detections of `source` on `sequences`. Error
// spreads are robust (median absolute deviation), so that the few gated matches that are really
// another object or a false box do not inflate them; detection probabilities and false-positive
// rates are then rescaled by simulating the model on the same ground truth until it re-measures
// the measured recall and false-positive rate (the gate's own bias removed).
SensorFit fit_sensor_model(std::span<const Sequence> sequences, const std::string& source,
                           const std::string& name, const SensorFitOptions& options = {});

// Runs `model` over the ground truth of `sequences` (with `seed`) and measures the simulated
// detections the same way: the check that a fitted model reproduces what it was fitted on.
// With `replicas` > 1 the counts pool that many independent simulations, so that recall and
// false-positive rate are the model's expected values rather than one noisy draw.
DetectionStatistics measure_simulated(std::span<const Sequence> sequences, const SensorModel& model,
                                      std::uint64_t seed, const SensorFitOptions& options = {},
                                      std::size_t replicas = 1);

}  // namespace motbench::sim
