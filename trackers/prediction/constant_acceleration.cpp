#include "trackers/prediction/constant_acceleration.hpp"

#include <cmath>

namespace motbench {

namespace {

using Kf = ConstantAccelerationKf;
constexpr int kYaw = 12;

// The filter's measurement order x y z l w h yaw.
Kf::Measurement filter_measurement(const Box& b) {
  Kf::Measurement z;
  z << b.x, b.y, b.z, b.l, b.w, b.h, b.yaw;
  return z;
}

// Interface order [x y z yaw l w h] from the filter's [x y z l w h yaw].
constexpr int kInterfaceFromFilter[7] = {0, 1, 2, 6, 3, 4, 5};

}  // namespace

ConstantAccelerationMotion::ConstantAccelerationMotion(const ConstantAccelerationKf& filter,
                                                       VelocityReinit reinit,
                                                       bool wrap_heading_residual,
                                                       std::optional<DopplerMeasurement> doppler)
    : filter_(filter),
      reinit_(reinit),
      wrap_heading_residual_(wrap_heading_residual),
      doppler_(std::move(doppler)) {}

std::optional<double> ConstantAccelerationMotion::doppler(const Detection& detection) const {
  return doppler_ ? doppler_->of(detection) : std::nullopt;
}

void ConstantAccelerationMotion::refresh_box(Track& track) const {
  const auto& x = track.x;
  track.box = Box{x(0), x(1), x(2), x(9), x(10), x(11), wrap_angle(x(kYaw))};
}

void ConstantAccelerationMotion::init(Track& track, const Detection& detection) const {
  filter_.init(track.x, track.P, filter_measurement(detection.box));
  track.state_dim = Kf::kStateSize;
  if (doppler_) doppler_->init_velocity(track, detection);
  refresh_box(track);
}

void ConstantAccelerationMotion::predict(Track& track, double dt) const {
  // Doppler couples the axes, so the filter's block structure no longer holds.
  if (doppler_)
    filter_.predict_dense(track.x, track.P, dt);
  else
    filter_.predict(track.x, track.P, dt);
  refresh_box(track);
}

void ConstantAccelerationMotion::update(Track& track, const Detection& detection) const {
  const Kf::Measurement z = filter_measurement(detection.box);
  Kf::Measurement y = z - Kf::measured(track.x);
  if (wrap_heading_residual_) y(6) = wrap_angle(y(6));
  // The birth state had zero velocity and acceleration, so its position is the predicted one.
  const Eigen::Vector3d birth_position = track.x.head<3>();
  if (doppler_)
    filter_.update_dense(track.x, track.P, y);
  else
    filter_.update(track.x, track.P, y);
  // age 1: the update in the frame right after the birth (CasTrack's len(trajectory) == 2).
  if (track.age == 1 && reinit_.enabled) {
    const Eigen::Vector3d dp = z.head<3>() - birth_position;
    track.x.setZero();
    for (int m = 0; m < Kf::kMeasurementSize; ++m) track.x(Kf::kMeasuredIndex[m]) = z(m);
    track.x.segment<3>(3) = reinit_.factor * dp;
  }
  if (doppler_) doppler_->update(track, detection);
  refresh_box(track);
}

void ConstantAccelerationMotion::confirm_prediction(Track& track) const {
  if (doppler_)
    filter_.update_dense(track.x, track.P, Kf::Measurement::Zero());
  else
    filter_.update(track.x, track.P, Kf::Measurement::Zero());
  refresh_box(track);
}

void ConstantAccelerationMotion::transform(Track& track,
                                           const Eigen::Matrix4d& current_from_previous) const {
  const Eigen::Matrix3d R = current_from_previous.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = current_from_previous.topRightCorner<3, 1>();
  track.x.head<3>() = R * track.x.head<3>() + t;
  track.x.segment<3>(3) = R * track.x.segment<3>(3);
  track.x.segment<3>(6) = R * track.x.segment<3>(6);
  track.x(kYaw) += std::atan2(R(1, 0), R(0, 0));
  refresh_box(track);
}

Innovation ConstantAccelerationMotion::innovation(const Track& track) const {
  const Kf::Measurement z = Kf::measured(track.x);
  const Kf::MeasurementCovariance s = filter_.innovation_covariance(track.P);
  Innovation inn;
  for (int i = 0; i < 7; ++i) {
    inn.predicted(i) = z(kInterfaceFromFilter[i]);
    for (int j = 0; j < 7; ++j) inn.S(i, j) = s(kInterfaceFromFilter[i], kInterfaceFromFilter[j]);
  }
  if (doppler_) inn.doppler = doppler_->innovation(track);
  return inn;
}

MeasurementVector ConstantAccelerationMotion::measurement_variance() const {
  MeasurementVector r;
  for (int i = 0; i < 7; ++i) r(i) = filter_.noise().measurement[kInterfaceFromFilter[i]];
  return r;
}

MeasurementVector ConstantAccelerationMotion::measurement(const Detection& detection) const {
  const Box& b = detection.box;
  MeasurementVector m;
  m << b.x, b.y, b.z, b.yaw, b.l, b.w, b.h;
  return m;
}

std::unique_ptr<MotionModel> make_constant_acceleration_motion(const ConfigNode& node) {
  const auto p0 =
      node.numbers("initial_variance", Kf::kStateSize, std::vector<double>(Kf::kStateSize, 0.01));
  const auto q =
      node.numbers("process_variance", Kf::kStateSize, std::vector<double>(Kf::kStateSize, 100));
  const auto r = node.numbers("measurement_variance", Kf::kMeasurementSize,
                              std::vector<double>(Kf::kMeasurementSize, 0.001));
  VelocityReinit reinit;
  reinit.enabled = node.boolean("velocity_reinit", true);
  reinit.factor = node.number("velocity_reinit_factor", 0.1, -1e6, 1e6);
  const std::string residual = node.choice("heading_residual", {"raw", "wrapped"}, "raw");
  Kf::Noise noise;
  for (int i = 0; i < Kf::kStateSize; ++i) {
    if (!(p0[i] > 0)) node.fail("initial_variance", "entries must be positive");
    if (!(q[i] >= 0)) node.fail("process_variance", "entries must not be negative");
    noise.initial[i] = p0[i];
    noise.process[i] = q[i];
  }
  for (int m = 0; m < Kf::kMeasurementSize; ++m) {
    if (!(r[m] > 0)) node.fail("measurement_variance", "entries must be positive");
    noise.measurement[m] = r[m];
  }
  return std::make_unique<ConstantAccelerationMotion>(
      ConstantAccelerationKf(noise), reinit, residual == "wrapped",
      doppler_of(node, ConstantAccelerationMotion::kDopplerLayout));
}

}  // namespace motbench
