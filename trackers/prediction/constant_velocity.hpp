#pragma once
// ConstantVelocityMotion: the constant-velocity Kalman motion model (AB3DMOT, SimpleTrack,
// Chiu) on core/filters/constant_velocity_kf, state [x y z yaw l w h vx vy vz (w)].
//
// Configuration (JSON, type "constant_velocity"):
//   reference_point      "centre" | "bottom": which point of the box the filter's z tracks.
//                        AB3DMOT filters KITTI's bottom-centre location (height enters the
//                        position otherwise), so its preset says "bottom".
//   time_unit            seconds per filter time unit: F uses dt / time_unit. 0.1 keeps the
//                        reference's "one frame" meaning at 10 Hz. Q is added once per step.
//   yaw_rate             add the yaw rate w as an 11th state (default false).
//   heading_correction   turn the track's heading by pi before an update when it differs from
//                        the detection's by more than pi/2 (AB3DMOT); otherwise the residual is
//                        only wrapped.
//   initial_variance     P0 diagonal (10 or 11 numbers, or one number for all)
//   process_variance     Q diagonal (idem)
//   measurement_variance R diagonal (7 numbers or one)
//   process_noise        "per_frame" (default): Q is added at every prediction;
//                        "per_update": a track that coasts is predicted from its last corrected
//                        state over the whole gap, so Q enters once per correction (SimpleTrack
//                        never advances an unmatched track's filter: its next prediction spans
//                        the gap with one F and one Q). Same mean; the covariance differs.
//   doppler              the radar's radial velocity as a measurement (doppler_measurement.hpp)

#include "core/filters/constant_velocity_kf.hpp"
#include "trackers/config/config_node.hpp"
#include "trackers/prediction/doppler_measurement.hpp"
#include "trackers/prediction/motion_model.hpp"

namespace motbench {

enum class ReferencePoint { Centre, Bottom };

class ConstantVelocityMotion : public MotionModel {
 public:
  ConstantVelocityMotion(const ConstantVelocityKf& filter, ReferencePoint reference,
                         double time_unit, bool heading_correction,
                         bool process_noise_per_update = false,
                         std::optional<DopplerMeasurement> doppler = std::nullopt);

  void init(Track& track, const Detection& detection) const override;
  void predict(Track& track, double dt) const override;
  void update(Track& track, const Detection& detection) const override;
  void confirm_prediction(Track& track) const override;
  // Moves the mean only (position, velocity, heading), as AB3DMOT does; the covariance keeps
  // its block structure.
  void transform(Track& track, const Eigen::Matrix4d& current_from_previous) const override;

  bool has_innovation() const override { return true; }
  Innovation innovation(const Track& track) const override;
  MeasurementVector measurement(const Detection& detection) const override;
  MeasurementVector measurement_variance() const override {
    return Eigen::Map<const MeasurementVector>(filter_.noise().measurement.data());
  }
  std::optional<double> doppler(const Detection& detection) const override;

  const ConstantVelocityKf& filter() const { return filter_; }
  // Where Doppler reads the state: [x y z yaw l w h vx vy vz (w)].
  static constexpr DopplerStateLayout kDopplerLayout{0, 1, 7, 8, {0, 1, 2, 3, 4, 5, 6}};

 private:
  void refresh_box(Track& track) const;

  // Track::x entry (beyond the filter's 11) that is 1 while the state is an uncorrected
  // prediction, for process_noise "per_update".
  static constexpr int kPredictedFlag = kMaxStateDim - 1;

  ConstantVelocityKf filter_;
  ReferencePoint reference_;
  double time_unit_;
  bool heading_correction_;
  bool process_noise_per_update_;
  std::optional<DopplerMeasurement> doppler_;
};

std::unique_ptr<MotionModel> make_constant_velocity_motion(const ConfigNode& node);

}  // namespace motbench
