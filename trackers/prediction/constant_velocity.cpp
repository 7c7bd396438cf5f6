#include "trackers/prediction/constant_velocity.hpp"

#include <cmath>
#include <limits>

namespace motbench {

namespace {

auto state_of(Track& t) {
  return t.x.head<ConstantVelocityKf::kMaxStateSize>();
}
auto covariance_of(Track& t) {
  return t.P.topLeftCorner<ConstantVelocityKf::kMaxStateSize, ConstantVelocityKf::kMaxStateSize>();
}
auto covariance_of(const Track& t) {
  return t.P.topLeftCorner<ConstantVelocityKf::kMaxStateSize, ConstantVelocityKf::kMaxStateSize>();
}

}  // namespace

ConstantVelocityMotion::ConstantVelocityMotion(const ConstantVelocityKf& filter,
                                               ReferencePoint reference, double time_unit,
                                               bool heading_correction,
                                               bool process_noise_per_update,
                                               std::optional<DopplerMeasurement> doppler)
    : filter_(filter),
      reference_(reference),
      time_unit_(time_unit),
      heading_correction_(heading_correction),
      process_noise_per_update_(process_noise_per_update),
      doppler_(std::move(doppler)) {}

std::optional<double> ConstantVelocityMotion::doppler(const Detection& detection) const {
  return doppler_ ? doppler_->of(detection) : std::nullopt;
}

MeasurementVector ConstantVelocityMotion::measurement(const Detection& detection) const {
  const Box& b = detection.box;
  const double z = reference_ == ReferencePoint::Bottom ? b.z - b.h / 2 : b.z;
  MeasurementVector m;
  m << b.x, b.y, z, b.yaw, b.l, b.w, b.h;
  return m;
}

void ConstantVelocityMotion::refresh_box(Track& track) const {
  const auto& x = track.x;
  const double h = x(6);
  track.box = Box{
      x(0), x(1), reference_ == ReferencePoint::Bottom ? x(2) + h / 2 : x(2), x(4), x(5), h, x(3)};
}

void ConstantVelocityMotion::init(Track& track, const Detection& detection) const {
  filter_.init(state_of(track), covariance_of(track), measurement(detection));
  track.x(kPredictedFlag) = 0;
  track.state_dim = filter_.state_size();
  if (doppler_) doppler_->init_velocity(track, detection);
  refresh_box(track);
}

void ConstantVelocityMotion::predict(Track& track, double dt) const {
  if (process_noise_per_update_) {
    // Still a prediction: F2 (F1 P F1^T + Q - Q) F2^T + Q = F(dt1 + dt2) P F^T + Q, so
    // taking Q out again predicts from the last correction (F1 F2 = F(dt1 + dt2)).
    if (track.x(kPredictedFlag) != 0)
      for (int i = 0; i < filter_.state_size(); ++i) track.P(i, i) -= filter_.noise().process[i];
    track.x(kPredictedFlag) = 1;
  }
  // Doppler couples x, y, vx, vy into one block of the covariance.
  if (doppler_)
    filter_.predict_bev_coupled(state_of(track), covariance_of(track), dt / time_unit_);
  else
    filter_.predict(state_of(track), covariance_of(track), dt / time_unit_);
  track.x(ConstantVelocityKf::kYaw) = wrap_angle(track.x(ConstantVelocityKf::kYaw));
  refresh_box(track);
}

void ConstantVelocityMotion::update(Track& track, const Detection& detection) const {
  const MeasurementVector z = measurement(detection);
  MeasurementVector y = z - track.x.head<7>();
  double& yaw = track.x(ConstantVelocityKf::kYaw);
  y(3) = heading_correction_ ? correct_heading(yaw, z(3)) : wrap_angle(z(3) - yaw);
  if (doppler_) {
    filter_.update_bev_coupled(state_of(track), covariance_of(track), y);
    doppler_->update(track, detection);
  } else {
    filter_.update(state_of(track), covariance_of(track), y);
  }
  yaw = wrap_angle(yaw);
  track.x(kPredictedFlag) = 0;
  refresh_box(track);
}

void ConstantVelocityMotion::confirm_prediction(Track& track) const {
  if (doppler_)
    filter_.update_bev_coupled(state_of(track), covariance_of(track), MeasurementVector::Zero());
  else
    filter_.update(state_of(track), covariance_of(track), MeasurementVector::Zero());
  track.x(kPredictedFlag) = 0;
  refresh_box(track);
}

void ConstantVelocityMotion::transform(Track& track,
                                       const Eigen::Matrix4d& current_from_previous) const {
  const Eigen::Matrix3d R = current_from_previous.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = current_from_previous.topRightCorner<3, 1>();
  track.x.head<3>() = R * track.x.head<3>() + t;
  track.x.segment<3>(7) = R * track.x.segment<3>(7);
  track.x(3) = wrap_angle(track.x(3) + std::atan2(R(1, 0), R(0, 0)));
  refresh_box(track);
}

Innovation ConstantVelocityMotion::innovation(const Track& track) const {
  Innovation inn;
  inn.predicted = track.x.head<7>();
  inn.S = filter_.innovation_covariance(covariance_of(track));
  if (doppler_) inn.doppler = doppler_->innovation(track);
  return inn;
}

std::unique_ptr<MotionModel> make_constant_velocity_motion(const ConfigNode& node) {
  const std::string ref = node.choice("reference_point", {"centre", "bottom"}, "centre");
  const double time_unit = node.number("time_unit", 0.1, 1e-9, std::numeric_limits<double>::max());
  const bool yaw_rate = node.boolean("yaw_rate", false);
  const bool heading = node.boolean("heading_correction", true);
  const std::size_t n = yaw_rate ? 11 : 10;
  // AB3DMOT's values: P0 = diag(10 x7, 10000 x3), Q = diag(1 x7, 0.01 x3), R = I.
  std::vector<double> p0{10, 10, 10, 10, 10, 10, 10, 10000, 10000, 10000};
  std::vector<double> q{1, 1, 1, 1, 1, 1, 1, 0.01, 0.01, 0.01};
  if (yaw_rate) {
    p0.push_back(10000);
    q.push_back(0.01);
  }
  const auto p0v = node.numbers("initial_variance", n, p0);
  const auto qv = node.numbers("process_variance", n, q);
  const auto rv = node.numbers("measurement_variance", 7, std::vector<double>(7, 1.0));
  const bool per_update =
      node.choice("process_noise", {"per_frame", "per_update"}, "per_frame") == "per_update";
  ConstantVelocityKf::Noise noise;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p0v[i] > 0)) node.fail("initial_variance", "entries must be positive");
    if (!(qv[i] >= 0)) node.fail("process_variance", "entries must not be negative");
    noise.initial[i] = p0v[i];
    noise.process[i] = qv[i];
  }
  for (std::size_t i = 0; i < 7; ++i) {
    if (!(rv[i] > 0)) node.fail("measurement_variance", "entries must be positive");
    noise.measurement[i] = rv[i];
  }
  return std::make_unique<ConstantVelocityMotion>(
      ConstantVelocityKf(noise, yaw_rate),
      ref == "bottom" ? ReferencePoint::Bottom : ReferencePoint::Centre, time_unit, heading,
      per_update, doppler_of(node, ConstantVelocityMotion::kDopplerLayout, 1 / time_unit));
}

}  // namespace motbench
