// ConstantVelocityKf's steps with a coupled BEV block (x, y, vx, vy: what a Doppler update
// leaves) against the textbook filter written out here (F P Fᵀ + Q; K = P Hᵀ S⁻¹, Joseph
// form), and bit for bit the structured steps on block-diagonal covariances.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "core/filters/constant_velocity_kf.hpp"

namespace motbench {
namespace {

using Kf = ConstantVelocityKf;
using Square = Eigen::Matrix<double, 11, 11>;
using Vector = Eigen::Matrix<double, 11, 1>;

Kf::Noise noise() {
  Kf::Noise n;
  for (int i = 0; i < 11; ++i) {
    n.initial[i] = i < 7 ? 10 : 10000;
    n.process[i] = i < 7 ? 1 : 0.01 * (i - 6);
  }
  for (int m = 0; m < 7; ++m) n.measurement[m] = 0.5 + 0.1 * m;
  return n;
}

Kf::Measurement box(double x, double y) {
  Kf::Measurement m;
  m << x, y, 0.8, 0.2, 4.0, 1.8, 1.6;
  return m;
}

TEST(ConstantVelocityKf, BevCoupledStepsAreTheTextbookFilter) {
  const Kf kf(noise(), false);
  // Block diagonal but for a full (x, y, vx, vy) block.
  Square P = Square::Zero();
  for (int i = 0; i < 10; ++i) P(i, i) = 2.0 + 0.3 * i;
  P(2, 9) = P(9, 2) = 0.7;
  const int bev[4] = {0, 1, 7, 8};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (i != j) P(bev[i], bev[j]) = 0.2 + 0.1 * (i + j);
  Square P_ref = P;
  Vector x = Vector::Zero();
  x.head<10>() = Eigen::Matrix<double, 10, 1>::LinSpaced(-1, 2);
  Vector x_ref = x;
  kf.predict_bev_coupled(x, P, 2.0);
  Square F = Square::Identity(), Q = Square::Zero();
  for (int i = 0; i < 3; ++i) F(i, 7 + i) = 2.0;
  for (int i = 0; i < 10; ++i) Q(i, i) = noise().process[i];
  x_ref = F * x_ref;
  P_ref = F * P_ref * F.transpose() + Q;
  EXPECT_LT((x - x_ref).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((P - P_ref).cwiseAbs().maxCoeff(), 1e-9);
  const Kf::Measurement y = box(0.4, -0.3) - box(0, 0);
  kf.update_bev_coupled(x, P, y);
  Eigen::Matrix<double, 7, 11> H = Eigen::Matrix<double, 7, 11>::Zero();
  H.leftCols<7>().setIdentity();
  Kf::MeasurementCovariance R = Kf::MeasurementCovariance::Zero();
  for (int m = 0; m < 7; ++m) R(m, m) = noise().measurement[m];
  const Eigen::Matrix<double, 11, 7> K =
      P_ref * H.transpose() * (H * P_ref * H.transpose() + R).inverse();
  x_ref += K * y;
  const Square I_KH = Square::Identity() - K * H;
  P_ref = I_KH * P_ref * I_KH.transpose() + K * R * K.transpose();
  EXPECT_LT((x - x_ref).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((P - P_ref).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ConstantVelocityKf, BevCoupledStepsAreTheStructuredOnesOnBlockCovariances) {
  for (const bool yaw_rate : {false, true}) {
    const Kf kf(noise(), yaw_rate);
    Vector xs, xd;
    Square Ps, Pd;
    kf.init(xs, Ps, box(10, 3));
    kf.init(xd, Pd, box(10, 3));
    for (int step = 1; step <= 5; ++step) {
      kf.predict(xs, Ps, 1.0);
      kf.predict_bev_coupled(xd, Pd, 1.0);
      const Kf::Measurement z = box(10 + 0.7 * step, 3 - 0.2 * step);
      Kf::Measurement ys = z - xs.head<7>(), yd = z - xd.head<7>();
      kf.update(xs, Ps, ys);
      kf.update_bev_coupled(xd, Pd, yd);
      EXPECT_EQ(xs, xd) << yaw_rate << " step " << step;
      EXPECT_EQ(Ps, Pd) << yaw_rate << " step " << step;
    }
  }
}

}  // namespace
}  // namespace motbench
