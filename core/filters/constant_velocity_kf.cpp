#include "core/filters/constant_velocity_kf.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/geometry/box.hpp"

namespace motbench {

namespace {

// The pair and single steps are inlined into predict / update (the hot path of every CV track)
// although the BEV-coupled steps call them too.

// Predicts a coupled (value, rate) pair: F = [1 dt; 0 1].
[[gnu::always_inline]] inline void predict_pair(ConstantVelocityKf::StateRef x,
                                                ConstantVelocityKf::CovarianceRef P, int a, int b,
                                                double dt, double qa, double qb) {
  x(a) += dt * x(b);
  const double paa = P(a, a), pab = P(a, b), pba = P(b, a), pbb = P(b, b);
  // (F P) then (F P) F^T, the order filterpy's dense products sum in.
  const double fp_aa = paa + dt * pba, fp_ab = pab + dt * pbb;
  P(a, a) = fp_aa + fp_ab * dt + qa;
  P(a, b) = fp_ab;
  P(b, a) = pba + dt * pbb;
  P(b, b) = pbb + qb;
}

// Updates a coupled pair whose first entry is measured with variance r (Joseph form).
[[gnu::always_inline]] inline void update_pair(ConstantVelocityKf::StateRef x,
                                               ConstantVelocityKf::CovarianceRef P, int a, int b,
                                               double y, double r) {
  Eigen::Matrix2d p;
  p << P(a, a), P(a, b), P(b, a), P(b, b);
  const double s = p(0, 0) + r;
  const Eigen::Vector2d k(p(0, 0) / s, p(1, 0) / s);
  x(a) += k(0) * y;
  x(b) += k(1) * y;
  Eigen::Matrix2d i_kh;
  i_kh << 1 - k(0), 0, -k(1), 1;
  const Eigen::Matrix2d out = i_kh * p * i_kh.transpose() + r * k * k.transpose();
  P(a, a) = out(0, 0);
  P(a, b) = out(0, 1);
  P(b, a) = out(1, 0);
  P(b, b) = out(1, 1);
}

[[gnu::always_inline]] inline void update_single(ConstantVelocityKf::StateRef x,
                                                 ConstantVelocityKf::CovarianceRef P, int a,
                                                 double y, double r) {
  const double p = P(a, a);
  const double k = p / (p + r);
  x(a) += k * y;
  P(a, a) = (1 - k) * p * (1 - k) + k * r * k;
}

}  // namespace

ConstantVelocityKf::ConstantVelocityKf(const Noise& noise, bool yaw_rate)
    : noise_(noise), yaw_rate_(yaw_rate) {}

void ConstantVelocityKf::init(StateRef x, CovarianceRef P, const Measurement& z) const {
  x.setZero();
  x.head<kMeasurementSize>() = z;
  P.setZero();
  for (int i = 0; i < state_size(); ++i) P(i, i) = noise_.initial[i];
}

void ConstantVelocityKf::predict(StateRef x, CovarianceRef P, double dt) const {
  const auto& q = noise_.process;
  for (int i = 0; i < 3; ++i) predict_pair(x, P, i, 7 + i, dt, q[i], q[7 + i]);
  if (yaw_rate_)
    predict_pair(x, P, kYaw, kYawRate, dt, q[kYaw], q[kYawRate]);
  else
    P(kYaw, kYaw) += q[kYaw];
  for (int i = 4; i < 7; ++i) P(i, i) += q[i];
}

void ConstantVelocityKf::update(StateRef x, CovarianceRef P, const Measurement& y) const {
  const auto& r = noise_.measurement;
  for (int i = 0; i < 3; ++i) update_pair(x, P, i, 7 + i, y(i), r[i]);
  if (yaw_rate_)
    update_pair(x, P, kYaw, kYawRate, y(kYaw), r[kYaw]);
  else
    update_single(x, P, kYaw, y(kYaw), r[kYaw]);
  for (int i = 4; i < 7; ++i) update_single(x, P, i, y(i), r[i]);
}

namespace {

// The BEV block (x, y, vx, vy) of the state.
constexpr int kBev[4] = {0, 1, 7, 8};

bool bev_coupled(ConstantVelocityKf::ConstCovarianceRef P) {
  return P(0, 1) != 0 || P(0, 8) != 0 || P(1, 7) != 0 || P(7, 8) != 0;
}

Eigen::Matrix4d bev_block(ConstantVelocityKf::ConstCovarianceRef P) {
  Eigen::Matrix4d b;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) b(i, j) = P(kBev[i], kBev[j]);
  return b;
}

void set_bev_block(ConstantVelocityKf::CovarianceRef P, const Eigen::Matrix4d& b) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) P(kBev[i], kBev[j]) = b(i, j);
}

}  // namespace

void ConstantVelocityKf::predict_bev_coupled(StateRef x, CovarianceRef P, double dt) const {
  if (!bev_coupled(P)) return predict(x, P, dt);
  const auto& q = noise_.process;
  x(0) += dt * x(7);
  x(1) += dt * x(8);
  // F b Fᵀ with F = [I dt·I; 0 I] on the block, written out: the same sums as the dense
  // products (their other terms are exact zeros) without their 128 multiplications.
  const Eigen::Matrix4d b = bev_block(P);
  Eigen::Matrix4d fb = b;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 4; ++j) fb(i, j) = b(i, j) + dt * b(i + 2, j);
  Eigen::Matrix4d out = fb;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) out(i, j) = fb(i, j) + fb(i, j + 2) * dt;
  for (int i = 0; i < 4; ++i) out(i, i) += q[kBev[i]];
  set_bev_block(P, out);
  predict_pair(x, P, 2, 9, dt, q[2], q[9]);
  if (yaw_rate_)
    predict_pair(x, P, kYaw, kYawRate, dt, q[kYaw], q[kYawRate]);
  else
    P(kYaw, kYaw) += q[kYaw];
  for (int i = 4; i < 7; ++i) P(i, i) += q[i];
}

void ConstantVelocityKf::update_bev_coupled(StateRef x, CovarianceRef P,
                                            const Measurement& y) const {
  if (!bev_coupled(P)) return update(x, P, y);
  const auto& r = noise_.measurement;
  // x and y measured with variances r0, r1: H = [I2 0] on the block b = [A B; Bᵀ C], Joseph
  // form (I - K H) b (I - K H)ᵀ + K R Kᵀ in 2 × 2 blocks: with K = [K1; K2], I - K H =
  // [G 0; -K2 I] for G = I - K1, so no product of the dense 4 × 4 form is needed.
  const Eigen::Matrix4d b = bev_block(P);
  const Eigen::Matrix2d A = b.topLeftCorner<2, 2>(), B = b.topRightCorner<2, 2>(),
                        C = b.bottomRightCorner<2, 2>();
  const Eigen::Matrix2d R = Eigen::Vector2d(r[0], r[1]).asDiagonal();
  const Eigen::Matrix<double, 4, 2> K = b.leftCols<2>() * (A + R).inverse();
  const Eigen::Vector4d dx = K * y.head<2>();
  for (int i = 0; i < 4; ++i) x(kBev[i]) += dx(i);
  const Eigen::Matrix2d K1 = K.topRows<2>(), K2 = K.bottomRows<2>();
  const Eigen::Matrix2d G = Eigen::Matrix2d::Identity() - K1;
  const Eigen::Matrix2d GA = G * A, U = B.transpose() - K2 * A;  // rows of (I - K H) b
  const Eigen::Matrix2d K1R = K1 * R, K2R = K2 * R;
  Eigen::Matrix4d out;
  out.topLeftCorner<2, 2>() = GA * G.transpose() + K1R * K1.transpose();
  out.topRightCorner<2, 2>() = G * B - GA * K2.transpose() + K1R * K2.transpose();
  out.bottomLeftCorner<2, 2>() = out.topRightCorner<2, 2>().transpose();
  out.bottomRightCorner<2, 2>() = C - K2 * B - U * K2.transpose() + K2R * K2.transpose();
  set_bev_block(P, out);
  update_pair(x, P, 2, 9, y(2), r[2]);
  if (yaw_rate_)
    update_pair(x, P, kYaw, kYawRate, y(kYaw), r[kYaw]);
  else
    update_single(x, P, kYaw, y(kYaw), r[kYaw]);
  for (int i = 4; i < 7; ++i) update_single(x, P, i, y(i), r[i]);
}

ConstantVelocityKf::MeasurementCovariance ConstantVelocityKf::innovation_covariance(
    ConstCovarianceRef P) const {
  MeasurementCovariance S = P.topLeftCorner<kMeasurementSize, kMeasurementSize>();
  for (int i = 0; i < kMeasurementSize; ++i) S(i, i) += noise_.measurement[i];
  return S;
}

double correct_heading(double& state_yaw, double measured_yaw) {
  double residual = wrap_angle(measured_yaw - state_yaw);
  if (std::abs(residual) > std::numbers::pi / 2) {
    state_yaw = wrap_angle(state_yaw + std::numbers::pi);
    residual = wrap_angle(measured_yaw - state_yaw);
  }
  return residual;
}

}  // namespace motbench
