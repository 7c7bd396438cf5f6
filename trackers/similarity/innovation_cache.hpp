#pragma once
// InnovationCache: per track of one association, the predicted measurement, the inverse and
// log-determinant of its innovation covariance S = H P H^T + R and a BEV gate scale, so that
// Mahalanobis-type costs cost one 7 x 7 quadratic form per pair. With a Doppler-measuring model,
// a pair whose detection has a radial velocity adds it to the residual (8 dimensions) through
// the Schur complement of S, so the 7 x 7 form is still the only matrix work per pair. With a
// per-detection covariance (trackers/similarity/detection_noise.hpp) each pair has its own
// S = H P H^T + R_d: a 7 x 7 Cholesky factorisation per pair, and the per-track gate values
// become bounds over the frame's detections.

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/data/sequence.hpp"
#include "trackers/prediction/motion_model.hpp"
#include "trackers/similarity/bev_form.hpp"
#include "trackers/similarity/detection_noise.hpp"
#include "trackers/track.hpp"

namespace motbench {

class InnovationCache {
 public:
  // With `noise`, each detection's R_d replaces the model's R.
  void prepare(std::span<const Track* const> tracks, std::span<const Detection> detections,
               const MotionModel& motion, const DetectionNoise* noise = nullptr);

  // d^2 = y^T S^-1 y with y = z - H x, its heading entry folded into [-pi/2, pi/2]; with
  // Doppler, + (e - c^T S^-1 y)^2 / s with e the radial-velocity residual, c the cross
  // covariance and s = variance - c^T S^-1 c (the joint 8-dimensional form).
  double squared_distance(std::size_t t, std::size_t d) const {
    return general_ ? joint_squared_distance(t, d, nullptr) : box_squared_distance(t, d);
  }
  // The same, and the log-determinant of the pair's residual covariance: ln |S| (7 dimensions)
  // or, with Doppler, ln |S| + ln(2π s) (8 dimensions, the 8th 2π factor included).
  double squared_distance(std::size_t t, std::size_t d, double& log_det) const {
    if (general_) return joint_squared_distance(t, d, &log_det);
    log_det = entries_[t].log_det;
    return box_squared_distance(t, d);
  }
  // ln |S|, 7 dimensions (with per-detection R: a lower bound over the frame's detections).
  double log_det(std::size_t t) const { return entries_[t].log_det; }
  // Whether the pair's residual holds the radial velocity (8 dimensions).
  bool uses_doppler(std::size_t t, std::size_t d) const {
    return doppler_entries_[t] && dopplers_[d].has_value();
  }
  // ln(2π s) of the track's Doppler part (s its conditional variance), or 0 without one (with
  // per-detection R: a lower bound).
  double doppler_log_term(std::size_t t) const {
    return doppler_entries_[t] ? doppler_entries_[t]->log_term : 0.0;
  }
  // sqrt of the largest eigenvalue of S's (x, y) block: ||dxy|| <= d * gate_scale (with
  // per-detection R: of every pair's S).
  double gate_scale(std::size_t t) const { return entries_[t].gate_scale; }
  // A lower bound on d^2 of every pair of track t whose BEV centre offset (detection - track)
  // is (dx, dy): the (x, y) part of the residual alone, dxy^T S_xy^-1 dxy (with per-detection R:
  // of the widest S_xy), less a relative margin for rounding.
  double xy_squared_distance_bound(std::size_t t, double dx, double dy) const {
    const BevForm& m = entries_[t].xy_information;
    return (m.xx * dx * dx + 2 * m.xy * dx * dy + m.yy * dy * dy) * (1 - 1e-9);
  }
  // The form of that bound, before the margin.
  const BevForm& xy_form(std::size_t t) const { return entries_[t].xy_information; }
  const MeasurementVector& measurement(std::size_t d) const { return measurements_[d]; }

 private:
  struct DopplerEntry {
    double predicted = 0;
    MeasurementVector cross = MeasurementVector::Zero();  // c, for a per-pair S
    double variance = 1;
    MeasurementVector s_inverse_cross = MeasurementVector::Zero();  // S^-1 c
    double conditional_variance = 1;                                // s = variance - c^T S^-1 c
    double log_term = 0;                                            // ln(2π s)
  };
  struct Entry {
    MeasurementVector predicted;
    MeasurementCovariance s_inverse;
    double log_det = 0;
    double gate_scale = 0;
    BevForm xy_information{0, 0, 0};  // (S_xy + widest I)^-1
  };
  void fill_entry(const MeasurementCovariance& S, const std::optional<DopplerInnovation>& doppler,
                  Entry& e, std::optional<DopplerEntry>& de);
  // y^T S^-1 y alone: the whole cost when no track measures Doppler (the hot path).
  double box_squared_distance(std::size_t t, std::size_t d) const;
  double joint_squared_distance(std::size_t t, std::size_t d, double* log_det) const;
  // The joint form with the pair's own S = H P H^T + R_d.
  double pair_squared_distance(std::size_t t, std::size_t d, double* log_det) const;
  void prepare_per_detection(std::span<const Track* const> tracks,
                             std::span<const Detection> detections, const MotionModel& motion,
                             const DetectionNoise& noise);

  std::vector<Entry> entries_;
  // Per track, apart from entries_ so that the box-only path reads what it always read.
  std::vector<std::optional<DopplerEntry>> doppler_entries_;
  std::vector<MeasurementVector> measurements_;
  std::vector<std::optional<double>> dopplers_;
  bool any_doppler_ = false;  // some track of this association has a Doppler part
  // Per-detection R: per track H P H^T + R, per detection R_d - R.
  std::vector<MeasurementCovariance> track_covariances_, extra_noise_;
  bool per_detection_ = false;
  bool general_ = false;  // any_doppler_ or per_detection_: not the box-only hot path
};

// Folds an angle difference into [-pi/2, pi/2] (a heading and its reverse are one box).
double fold_half_turn(double a);

}  // namespace motbench
