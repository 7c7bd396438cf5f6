#pragma once
// Track: one tracked object of one class, as every pipeline stage sees it — its motion state
// (owned by the motion model), its current box and the bookkeeping the life cycles count with.

#include <Eigen/Core>

#include "core/data/category.hpp"
#include "core/data/sequence.hpp"
#include "core/geometry/box.hpp"

namespace motbench {

// Largest motion state: CasTrack's constant acceleration, [x y z vx vy vz ax ay az l w h yaw].
inline constexpr int kMaxStateDim = 13;
using StateVector = Eigen::Matrix<double, kMaxStateDim, 1>;
using StateCovariance = Eigen::Matrix<double, kMaxStateDim, kMaxStateDim>;

struct Track {
  int id = 0;  // unique across the classes of one MultiClassTracker
  Category category = Category::Other;

  // Motion state; the first `state_dim` entries are used, their meaning belongs to the motion
  // model that wrote them (see trackers/prediction/).
  StateVector x = StateVector::Zero();
  StateCovariance P = StateCovariance::Zero();
  int state_dim = 0;

  // The current box estimate in the tracking frame: after the prediction, and after the update
  // when matched. The motion model keeps it in step with `x`.
  Box box;

  // The last detection matched to this track (the birth detection at first): reported score,
  // alpha and image box come from it.
  Detection detection;

  bool matched = false;       // matched (updated) in the current frame
  int hits = 0;               // matched detections so far, the birth detection included
  int hit_streak = 0;         // consecutive frames with a match, this one included
  int time_since_update = 0;  // frames since the last match: 0 when matched this frame
  int age = 0;                // frames since birth: 0 in the birth frame

  // Scores of the detections matched in the main association (the birth detection included),
  // for the report rule's running mean.
  double score_sum = 0;
  int scored_hits = 0;

  double confidence = 1;  // prediction confidence (CasTrack); 1 when unused
  double life_score = 0;  // life-cycle score, meaning owned by the life-cycle component
  double life_peak = 0;   // its highest value so far, for life cycles that keep it
  int life_state = 0;     // life-cycle phase, meaning owned by the life-cycle component
};

}  // namespace motbench
