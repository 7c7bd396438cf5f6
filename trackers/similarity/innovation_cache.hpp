#pragma once
// InnovationCache: per track of one association, the predicted measurement, the inverse and
// log-determinant of its innovation covariance S = H P H^T + R and a BEV gate scale, so that
// Mahalanobis-type costs cost one 7 x 7 quadratic form per pair.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/data/sequence.hpp"
#include "trackers/prediction/motion_model.hpp"
#include "trackers/track.hpp"

namespace motbench {

class InnovationCache {
 public:
  void prepare(std::span<const Track* const> tracks, std::span<const Detection> detections,
               const MotionModel& motion);

  // d^2 = y^T S^-1 y with y = z - H x, its heading entry folded into [-pi/2, pi/2].
  double squared_distance(std::size_t t, std::size_t d) const;
  double log_det(std::size_t t) const { return entries_[t].log_det; }
  // sqrt of the largest eigenvalue of S's (x, y) block: ||dxy|| <= d * gate_scale.
  double gate_scale(std::size_t t) const { return entries_[t].gate_scale; }
  const MeasurementVector& measurement(std::size_t d) const { return measurements_[d]; }

 private:
  struct Entry {
    MeasurementVector predicted;
    MeasurementCovariance s_inverse;
    double log_det = 0;
    double gate_scale = 0;
  };
  std::vector<Entry> entries_;
  std::vector<MeasurementVector> measurements_;
};

// Folds an angle difference into [-pi/2, pi/2] (a heading and its reverse are one box).
double fold_half_turn(double a);

}  // namespace motbench
