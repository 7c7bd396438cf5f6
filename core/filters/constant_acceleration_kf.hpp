#pragma once
// ConstantAccelerationKf: CasTrack's 13-state Kalman filter, state [x y z vx vy vz ax ay az l w h
// yaw], constant acceleration for the position and a random walk for size and heading,
// measuring z = [x y z l w h yaw], with diagonal P0, Q and R.
//
// With diagonal noises the covariance stays block diagonal — (x, vx, ax), (y, vy, ay),
// (z, vz, az), l, w, h, yaw are independent — so predict and update work on 3 x 3 and 1 x 1
// blocks; the result is the dense A P A' + Q and P = (I - K H) P⁻ of CasTrack's code (not the
// Joseph form; equal for the optimal gain), which the tests check. The filter owns no state: it
// works on a caller's vector and matrix (a track's storage). The heading residual is not
// wrapped here (CasTrack does not wrap it either); the caller decides.

#include <array>

#include <Eigen/Core>

namespace motbench {

class ConstantAccelerationKf {
 public:
  static constexpr int kStateSize = 13;
  static constexpr int kMeasurementSize = 7;
  using State = Eigen::Matrix<double, kStateSize, 1>;
  using Covariance = Eigen::Matrix<double, kStateSize, kStateSize>;
  using Measurement = Eigen::Matrix<double, kMeasurementSize, 1>;
  using MeasurementCovariance = Eigen::Matrix<double, kMeasurementSize, kMeasurementSize>;

  // Index of each measured quantity in the state: x y z -> 0 1 2, l w h yaw -> 9 10 11 12.
  static constexpr std::array<int, kMeasurementSize> kMeasuredIndex = {0, 1, 2, 9, 10, 11, 12};

  // Diagonals of P0 and Q (state order) and of R (measurement order).
  struct Noise {
    std::array<double, kStateSize> initial{};
    std::array<double, kStateSize> process{};
    std::array<double, kMeasurementSize> measurement{};
  };

  explicit ConstantAccelerationKf(const Noise& noise) : noise_(noise) {}
  const Noise& noise() const { return noise_; }

  // x = H'z (velocity and acceleration zero), P = diag(P0).
  void init(State& x, Covariance& P, const Measurement& z) const;
  // One step of dt: p += v dt + a dt²/2, v += a dt; P = A P A' + Q.
  void predict(State& x, Covariance& P, double dt) const;
  // Update with the residual y = z - H x (the caller decides about the heading entry).
  void update(State& x, Covariance& P, const Measurement& y) const;

  // H x and S = H P H' + R.
  static Measurement measured(const State& x);
  MeasurementCovariance innovation_covariance(const Covariance& P) const;
  // The transition matrix A of a step dt (dense; for tests and documentation).
  static Covariance transition(double dt);

  // predict and update on a covariance of any structure (dense A P A' + Q; P = (I − K H) P⁻):
  // for a state that another measurement coupled across the blocks (Doppler links the axes).
  // On the block-diagonal structure they are predict / update, bit for bit.
  void predict_dense(State& x, Covariance& P, double dt) const;
  void update_dense(State& x, Covariance& P, const Measurement& y) const;

 private:
  Noise noise_;
};

}  // namespace motbench
