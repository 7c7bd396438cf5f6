#pragma once
// ConstantVelocityKf: the AB3DMOT / SimpleTrack / Chiu constant-velocity Kalman filter, state
// [x y z yaw l w h vx vy vz] (plus the yaw rate w as an 11th entry when enabled), measuring the
// first seven entries, with diagonal P0, Q and R.
//
// With diagonal noises the covariance stays block diagonal — (x, vx), (y, vy), (z, vz),
// (yaw, w), l, w, h are independent — so predict and update work on 2 x 2 and 1 x 1 blocks.
// The result is filterpy's dense computation (F P F^T + Q; Joseph-form update) entry for entry;
// the tests check this against core/filters/kalman_filter.hpp. The filter owns no state: it
// works on views of a caller's vector and matrix (a track's storage) to avoid copies.

#include <array>

#include <Eigen/Core>

namespace motbench {

class ConstantVelocityKf {
 public:
  static constexpr int kMaxStateSize = 11;
  static constexpr int kMeasurementSize = 7;
  static constexpr int kYaw = 3, kYawRate = 10;
  using Measurement = Eigen::Matrix<double, kMeasurementSize, 1>;
  using MeasurementCovariance = Eigen::Matrix<double, kMeasurementSize, kMeasurementSize>;
  using StateRef = Eigen::Ref<Eigen::Matrix<double, kMaxStateSize, 1>>;
  using CovarianceRef =
      Eigen::Ref<Eigen::Matrix<double, kMaxStateSize, kMaxStateSize>, 0, Eigen::OuterStride<>>;
  using ConstCovarianceRef = Eigen::Ref<const Eigen::Matrix<double, kMaxStateSize, kMaxStateSize>,
                                        0, Eigen::OuterStride<>>;

  // Diagonals of P0 and Q (state order; the 11th entry is used with the yaw rate only) and R.
  struct Noise {
    std::array<double, kMaxStateSize> initial{};
    std::array<double, kMaxStateSize> process{};
    std::array<double, kMeasurementSize> measurement{};
  };

  ConstantVelocityKf(const Noise& noise, bool yaw_rate);

  int state_size() const { return yaw_rate_ ? 11 : 10; }
  bool has_yaw_rate() const { return yaw_rate_; }
  const Noise& noise() const { return noise_; }

  // x = [z, 0...], P = diag(P0); entries beyond state_size() are zeroed.
  void init(StateRef x, CovarianceRef P, const Measurement& z) const;
  // One step of dt (in the filter's time unit): p += v dt, yaw += w dt; P = F P F^T + Q.
  void predict(StateRef x, CovarianceRef P, double dt) const;
  // Update with residual y = z - H x (the caller wraps the yaw entry).
  void update(StateRef x, CovarianceRef P, const Measurement& y) const;
  // S = H P H^T + R.
  MeasurementCovariance innovation_covariance(ConstCovarianceRef P) const;

  // predict and update when (x, y, vx, vy) form one coupled 4 x 4 block, the rest as above —
  // the structure a Doppler update leaves (it links x, y, vx, vy and nothing else). On the
  // plain block-diagonal structure they fall back to predict / update, bit for bit.
  void predict_bev_coupled(StateRef x, CovarianceRef P, double dt) const;
  void update_bev_coupled(StateRef x, CovarianceRef P, const Measurement& y) const;

 private:
  Noise noise_;
  bool yaw_rate_;
};

// AB3DMOT's orientation correction before an update: when the (wrapped) measured heading
// differs from the state's by more than pi/2, the state heading is turned by pi. Returns the
// wrapped residual measured - state, in [-pi/2, pi/2] after the correction.
double correct_heading(double& state_yaw, double measured_yaw);

}  // namespace motbench
