#pragma once
// ConstantAccelerationMotion: CasTrack's motion model on core/filters/constant_acceleration_kf,
// state [x y z vx vy vz ax ay az l w h yaw] of the box centre, Δt = the frame's real time step.
//
// Configuration (JSON, type "constant_acceleration"); CasTrack's values are the defaults:
//   initial_variance     P0 diagonal (13 numbers or one; 0.01)
//   process_variance     Q diagonal (13 or one; 100)
//   measurement_variance R diagonal in the order x y z l w h yaw (7 or one; 0.001)
//   velocity_reinit      true (default, CasTrack): the update in the frame right after the
//                        birth overwrites the state with the detection, velocity
//                        velocity_reinit_factor·Δp (Δp = detection − birth position) and zero
//                        acceleration; the covariance keeps the KF's posterior. false: the
//                        plain Kalman update.
//   velocity_reinit_factor  0.1 (default): the original's quirk — Δp *multiplied* by its Δt of
//                        0.1 s instead of divided, i.e. 1/100 of the finite difference in m/s;
//                        10 gives the finite difference at 10 Hz.
//   heading_residual     "raw" (default, CasTrack: z − x, never wrapped, so the heading must stay
//                        on one branch; see trackers/castrack/kitti_lidar_tracking.hpp) or
//                        "wrapped" (to [−π, π)).
//   doppler              the radar's radial velocity as a measurement (doppler_measurement.hpp),
//                        applied after the box update (and after velocity_reinit)
// The state heading is never wrapped (CasTrack); track.box carries it wrapped to [−π, π).

#include <memory>

#include "core/filters/constant_acceleration_kf.hpp"
#include "trackers/config/config_node.hpp"
#include "trackers/prediction/doppler_measurement.hpp"
#include "trackers/prediction/motion_model.hpp"

namespace motbench {

// The state set on the update right after the birth; disabled when `enabled` is false.
struct VelocityReinit {
  bool enabled = true;
  double factor = 0.1;  // velocity = factor · Δp
};

class ConstantAccelerationMotion : public MotionModel {
 public:
  ConstantAccelerationMotion(const ConstantAccelerationKf& filter, VelocityReinit reinit,
                             bool wrap_heading_residual,
                             std::optional<DopplerMeasurement> doppler = std::nullopt);

  void init(Track& track, const Detection& detection) const override;
  void predict(Track& track, double dt) const override;
  void update(Track& track, const Detection& detection) const override;
  void confirm_prediction(Track& track) const override;
  // Moves position, velocity and acceleration (rotated) and the heading.
  void transform(Track& track, const Eigen::Matrix4d& current_from_previous) const override;

  bool has_innovation() const override { return true; }
  // In the interface's order [x y z yaw l w h].
  Innovation innovation(const Track& track) const override;
  MeasurementVector measurement(const Detection& detection) const override;
  MeasurementVector measurement_variance() const override;
  std::optional<double> doppler(const Detection& detection) const override;

  const ConstantAccelerationKf& filter() const { return filter_; }
  // Where Doppler reads the state: [x y z vx vy vz ax ay az l w h yaw].
  static constexpr DopplerStateLayout kDopplerLayout{0, 1, 3, 4, {0, 1, 2, 12, 9, 10, 11}};

 private:
  void refresh_box(Track& track) const;

  ConstantAccelerationKf filter_;
  VelocityReinit reinit_;
  bool wrap_heading_residual_;
  std::optional<DopplerMeasurement> doppler_;
};

std::unique_ptr<MotionModel> make_constant_acceleration_motion(const ConfigNode& node);

}  // namespace motbench
