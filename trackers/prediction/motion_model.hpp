#pragma once
// MotionModel: the second pipeline stage — starts a track's state from a detection, predicts it
// to the next frame, updates it with a matched detection, and (for probabilistic similarities)
// gives the predicted measurement with its innovation covariance S = H P H^T + R.

#include <optional>

#include <Eigen/Core>

#include "core/data/sequence.hpp"
#include "trackers/track.hpp"

namespace motbench {

// A box as a measurement vector: [x y z yaw l w h], position at the model's reference point.
using MeasurementVector = Eigen::Matrix<double, 7, 1>;
using MeasurementCovariance = Eigen::Matrix<double, 7, 7>;

// A track's predicted Doppler (trackers/prediction/doppler_measurement.hpp), for a similarity's
// residual: with the box residual y and S, the joint residual [y; vr − predicted] has the
// covariance [[S, cross], [crossᵀ, variance]].
struct DopplerInnovation {
  double predicted = 0;                                 // h(x)
  MeasurementVector cross = MeasurementVector::Zero();  // H P h'ᵀ
  double variance = 1;                                  // h' P h'ᵀ + R
};

struct Innovation {
  MeasurementVector predicted = MeasurementVector::Zero();      // H x of the predicted state
  MeasurementCovariance S = MeasurementCovariance::Identity();  // H P H^T + R
  std::optional<DopplerInnovation> doppler;                     // when the model measures Doppler
};

class MotionModel {
 public:
  virtual ~MotionModel() = default;

  // Sets x, P, state_dim and box of a new track from its first detection.
  virtual void init(Track& track, const Detection& detection) const = 0;
  // Moves the state `dt` seconds ahead and refreshes track.box.
  virtual void predict(Track& track, double dt) const = 0;
  // Corrects the state with a matched detection and refreshes track.box.
  virtual void update(Track& track, const Detection& detection) const = 0;
  // Keeps a track alive without evidence: an update with its own predicted box
  // (SimpleTrack's second stage). The default leaves the prediction as it is.
  virtual void confirm_prediction(Track& track) const { (void)track; }
  // Moves the state from the previous ego frame into the current one: p' = T p (ego-motion
  // compensation). The default moves the box only.
  virtual void transform(Track& track, const Eigen::Matrix4d& current_from_previous) const;

  // Whether innovation() and measurement() are available (Kalman models).
  virtual bool has_innovation() const { return false; }
  virtual Innovation innovation(const Track& track) const;
  virtual MeasurementVector measurement(const Detection& detection) const;
  // The diagonal of the measurement covariance R in innovation() (zero without a filter).
  virtual MeasurementVector measurement_variance() const { return MeasurementVector::Zero(); }
  // The detection's radial velocity as the model measures it (none without Doppler).
  virtual std::optional<double> doppler(const Detection& detection) const {
    (void)detection;
    return std::nullopt;
  }
};

}  // namespace motbench
