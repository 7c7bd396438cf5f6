#include "core/filters/constant_acceleration_kf.hpp"

#include <Eigen/Cholesky>

namespace motbench {

namespace {

using Kf = ConstantAccelerationKf;
using Block = Eigen::Matrix3d;

// The (p, v, a) block of axis k: state entries k, 3 + k, 6 + k.
constexpr int kinematic_index(int axis, int order) {
  return axis + 3 * order;
}

Block block_of(const Kf::Covariance& P, int axis) {
  Block b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b(i, j) = P(kinematic_index(axis, i), kinematic_index(axis, j));
  return b;
}

void set_block(Kf::Covariance& P, int axis, const Block& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P(kinematic_index(axis, i), kinematic_index(axis, j)) = b(i, j);
}

}  // namespace

void ConstantAccelerationKf::init(State& x, Covariance& P, const Measurement& z) const {
  x.setZero();
  for (int m = 0; m < kMeasurementSize; ++m) x(kMeasuredIndex[m]) = z(m);
  P.setZero();
  for (int i = 0; i < kStateSize; ++i) P(i, i) = noise_.initial[i];
}

Kf::Covariance ConstantAccelerationKf::transition(double dt) {
  Covariance a = Covariance::Identity();
  for (int k = 0; k < 3; ++k) {
    a(k, 3 + k) = dt;
    a(3 + k, 6 + k) = dt;
    a(k, 6 + k) = 0.5 * dt * dt;
  }
  return a;
}

void ConstantAccelerationKf::predict(State& x, Covariance& P, double dt) const {
  Block a = Block::Identity();
  a(0, 1) = dt;
  a(1, 2) = dt;
  a(0, 2) = 0.5 * dt * dt;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d s(x(k), x(3 + k), x(6 + k));
    const Eigen::Vector3d moved = a * s;
    for (int o = 0; o < 3; ++o) x(kinematic_index(k, o)) = moved(o);
    Block b = a * block_of(P, k) * a.transpose();
    for (int o = 0; o < 3; ++o) b(o, o) += noise_.process[kinematic_index(k, o)];
    set_block(P, k, b);
  }
  for (int i = 9; i < kStateSize; ++i) P(i, i) += noise_.process[i];
}

void ConstantAccelerationKf::update(State& x, Covariance& P, const Measurement& y) const {
  for (int k = 0; k < 3; ++k) {
    // Axis k measures its position only: K = P e0 / (P00 + r), P -= K (e0' P).
    const Block b = block_of(P, k);
    const double s = b(0, 0) + noise_.measurement[k];
    const Eigen::Vector3d gain = b.col(0) / s;
    for (int o = 0; o < 3; ++o) x(kinematic_index(k, o)) += gain(o) * y(k);
    set_block(P, k, b - gain * b.row(0));
  }
  for (int m = 3; m < kMeasurementSize; ++m) {
    const int i = kMeasuredIndex[m];
    const double gain = P(i, i) / (P(i, i) + noise_.measurement[m]);
    x(i) += gain * y(m);
    P(i, i) -= gain * P(i, i);
  }
}

namespace {

// Whether an entry links two axes' (p, v, a) blocks or a kinematic entry with size or heading.
bool beyond_blocks(const Kf::Covariance& P) {
  for (int i = 0; i < Kf::kStateSize; ++i)
    for (int j = 0; j < i; ++j) {
      const bool same_axis = i < 9 && j < 9 && i % 3 == j % 3;
      if (!same_axis && P(i, j) != 0) return true;
    }
  return false;
}

}  // namespace

void ConstantAccelerationKf::predict_dense(State& x, Covariance& P, double dt) const {
  if (!beyond_blocks(P)) return predict(x, P, dt);
  const Covariance a = transition(dt);
  x = a * x;
  P = a * P * a.transpose();
  for (int i = 0; i < kStateSize; ++i) P(i, i) += noise_.process[i];
}

void ConstantAccelerationKf::update_dense(State& x, Covariance& P, const Measurement& y) const {
  if (!beyond_blocks(P)) return update(x, P, y);
  // H selects the measured entries: P H' is their columns, H P H' + R their rows of those.
  Eigen::Matrix<double, kStateSize, kMeasurementSize> pht;
  for (int m = 0; m < kMeasurementSize; ++m) pht.col(m) = P.col(kMeasuredIndex[m]);
  const MeasurementCovariance s = innovation_covariance(P);
  const Eigen::Matrix<double, kStateSize, kMeasurementSize> gain =
      pht * s.ldlt().solve(MeasurementCovariance::Identity());
  x += gain * y;
  P -= gain * pht.transpose();
}

Kf::Measurement ConstantAccelerationKf::measured(const State& x) {
  Measurement z;
  for (int m = 0; m < kMeasurementSize; ++m) z(m) = x(kMeasuredIndex[m]);
  return z;
}

Kf::MeasurementCovariance ConstantAccelerationKf::innovation_covariance(const Covariance& P) const {
  MeasurementCovariance s;
  for (int m = 0; m < kMeasurementSize; ++m)
    for (int n = 0; n < kMeasurementSize; ++n) s(m, n) = P(kMeasuredIndex[m], kMeasuredIndex[n]);
  for (int m = 0; m < kMeasurementSize; ++m) s(m, m) += noise_.measurement[m];
  return s;
}

}  // namespace motbench
