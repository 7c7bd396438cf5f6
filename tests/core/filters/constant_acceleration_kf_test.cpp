// CasTrack's constant-acceleration Kalman filter against values computed by hand, against the
// dense textbook filter (A P A' + Q, K = P H' S⁻¹, P = (I - K H) P), and the steady gains its
// released code reaches (ALGORITHM.md of the CasTrack reference: vx 1.636, ax 0.917 per metre).
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "core/filters/constant_acceleration_kf.hpp"

namespace motbench {
namespace {

using Kf = ConstantAccelerationKf;

Kf::Noise castrack_noise() {
  Kf::Noise n;
  n.initial.fill(0.01);
  n.process.fill(100);
  n.measurement.fill(0.001);
  return n;
}

Kf::Measurement measurement(double x, double y, double z) {
  Kf::Measurement m;
  m << x, y, z, 4.0, 1.8, 1.5, 0.3;
  return m;
}

struct Filtered {
  Kf::State x;
  Kf::Covariance P;
};

Filtered born(const Kf& kf, const Kf::Measurement& z) {
  Filtered f;
  kf.init(f.x, f.P, z);
  return f;
}

void update_with(const Kf& kf, Filtered& f, const Kf::Measurement& z) {
  kf.update(f.x, f.P, z - Kf::measured(f.x));
}

// Distinct noise entries, and the dense textbook filter's H, Q and R for them.
struct Textbook {
  Kf::Noise noise = castrack_noise();
  Eigen::Matrix<double, 7, 13> H = Eigen::Matrix<double, 7, 13>::Zero();
  Kf::Covariance Q = Kf::Covariance::Zero();
  Kf::MeasurementCovariance R = Kf::MeasurementCovariance::Zero();
  Textbook() {
    for (int i = 0; i < 13; ++i) noise.process[i] = 0.5 + 0.1 * i;
    for (int m = 0; m < 7; ++m) noise.measurement[m] = 0.02 * (m + 1);
    for (int m = 0; m < 7; ++m) H(m, Kf::kMeasuredIndex[m]) = 1;
    for (int i = 0; i < 13; ++i) Q(i, i) = noise.process[i];
    for (int m = 0; m < 7; ++m) R(m, m) = noise.measurement[m];
  }
};

TEST(ConstantAccelerationKf, TransitionMovesByVelocityAndAcceleration) {
  Kf::Noise noise = castrack_noise();
  noise.process.fill(0);
  const Kf kf(noise);
  Filtered f = born(kf, measurement(1, 2, 3));
  f.x.segment<3>(3) << 10, -5, 0;  // velocity
  f.x.segment<3>(6) << 2, 0, 4;    // acceleration
  kf.predict(f.x, f.P, 0.1);
  // x + v dt + a dt²/2 and v + a dt, by hand.
  EXPECT_NEAR(f.x(0), 1 + 1.0 + 0.01, 1e-12);
  EXPECT_NEAR(f.x(1), 2 - 0.5, 1e-12);
  EXPECT_NEAR(f.x(2), 3 + 0.02, 1e-12);
  EXPECT_NEAR(f.x(3), 10.2, 1e-12);
  EXPECT_NEAR(f.x(5), 0.4, 1e-12);
  EXPECT_NEAR(f.x(6), 2, 1e-12);
  // Size and heading are a random walk.
  EXPECT_EQ(f.x(9), 4.0);
  EXPECT_EQ(f.x(12), 0.3);
}

TEST(ConstantAccelerationKf, PredictedCovarianceByHand) {
  const Kf kf(castrack_noise());
  Filtered f = born(kf, measurement(0, 0, 0));
  kf.predict(f.x, f.P, 0.1);
  const double dt = 0.1, p0 = 0.01;
  // Row 0 of A is e0 + dt e3 + dt²/2 e6, row 3 is e3 + dt e6, so with P = p0 I:
  EXPECT_NEAR(f.P(0, 0), p0 * (1 + dt * dt + dt * dt * dt * dt / 4) + 100, 1e-12);
  EXPECT_NEAR(f.P(3, 0), p0 * (dt + dt * dt * dt / 2), 1e-15);
  EXPECT_NEAR(f.P(6, 0), p0 * dt * dt / 2, 1e-15);
  EXPECT_NEAR(f.P(9, 9), p0 + 100, 1e-12);
  EXPECT_EQ(f.P(1, 0), 0.0);
}

TEST(ConstantAccelerationKf, UpdateWithDiagonalCovarianceIsPerComponent) {
  const Kf kf(castrack_noise());
  Filtered f = born(kf, measurement(0, 0, 0));
  update_with(kf, f, measurement(1.1, 0, 0));
  // Gain 0.01 / (0.01 + 0.001) on x, nothing flows into the (uncorrelated) velocity.
  EXPECT_NEAR(f.x(0), 1.1 * 0.01 / 0.011, 1e-12);
  EXPECT_EQ(f.x(3), 0.0);
  EXPECT_NEAR(f.P(0, 0), 0.01 * 0.001 / 0.011, 1e-15);
  EXPECT_EQ(f.P(3, 3), 0.01);
}

TEST(ConstantAccelerationKf, InnovationReachesVelocityThroughCorrelation) {
  const Kf kf(castrack_noise());
  Filtered f = born(kf, measurement(0, 0, 0));
  kf.predict(f.x, f.P, 0.1);
  update_with(kf, f, measurement(2, 0, 0));
  const double dt = 0.1, p0 = 0.01;
  const double pxx = p0 * (1 + dt * dt + dt * dt * dt * dt / 4) + 100;
  const double pvx = p0 * (dt + dt * dt * dt / 2);
  EXPECT_NEAR(f.x(0), 2 * pxx / (pxx + 0.001), 1e-12);
  EXPECT_NEAR(f.x(3), 2 * pvx / (pxx + 0.001), 1e-12);
}

// The block computation equals the dense textbook filter on a moving, noisy target.
TEST(ConstantAccelerationKf, MatchesDenseFilter) {
  const Textbook t;
  const auto& [noise, H, Q, R] = t;
  const Kf kf(noise);
  Filtered f = born(kf, measurement(1, 2, 3));
  Kf::State x = f.x;
  Kf::Covariance P = f.P;
  for (int step = 1; step <= 6; ++step) {
    const double dt = 0.1 * step;
    const Kf::Covariance A = Kf::transition(dt);
    kf.predict(f.x, f.P, dt);
    x = A * x;
    P = A * P * A.transpose() + Q;
    const Kf::Measurement z = measurement(1 + step * 0.9, 2 - 0.3 * step * step, 3 + 0.1 * step);
    update_with(kf, f, z);
    const Kf::MeasurementCovariance S = H * P * H.transpose() + R;
    const Eigen::Matrix<double, 13, 7> K = P * H.transpose() * S.inverse();
    x += K * (z - H * x);
    P = (Kf::Covariance::Identity() - K * H) * P;
    EXPECT_LT((f.x - x).cwiseAbs().maxCoeff(), 1e-9) << "step " << step;
    EXPECT_LT((f.P - P).cwiseAbs().maxCoeff(), 1e-9) << "step " << step;
    EXPECT_LT((kf.innovation_covariance(f.P) - (H * P * H.transpose() + R)).cwiseAbs().maxCoeff(),
              1e-9);
  }
}

// Velocity / acceleration response to one metre of position innovation once the gains settle.
TEST(ConstantAccelerationKf, SteadyGainsOfCastracksConfiguration) {
  const Kf kf(castrack_noise());
  Filtered a = born(kf, measurement(0, 0, 0));
  for (int i = 0; i < 200; ++i) {
    kf.predict(a.x, a.P, 0.1);
    update_with(kf, a, measurement(0, 0, 0));
  }
  kf.predict(a.x, a.P, 0.1);
  Filtered b = a;
  update_with(kf, a, measurement(0, 0, 0));
  update_with(kf, b, measurement(1, 0, 0));
  EXPECT_NEAR(b.x(3) - a.x(3), 1.636, 5e-4);
  EXPECT_NEAR(b.x(6) - a.x(6), 0.917, 5e-4);
}

}  // namespace
}  // namespace motbench

namespace motbench {
namespace {

// A covariance coupled across the axes (as a Doppler update leaves it): the dense steps are the
// textbook filter (A P A' + Q; K = P H' S⁻¹, P = (I − K H) P), and on a block-diagonal
// covariance they equal the structured steps.
TEST(ConstantAccelerationKf, DenseStepsOnACoupledCovariance) {
  const Textbook t;
  const auto& [noise, H, Q, R] = t;
  const Kf kf(noise);
  Eigen::Matrix<double, 13, 13> L = Eigen::Matrix<double, 13, 13>::Zero();
  for (int i = 0; i < 13; ++i)
    for (int j = 0; j <= i; ++j)
      L(i, j) = i == j ? 1.0 + 0.1 * i : 0.05 * ((i * 7 + j * 3) % 5 - 2);
  Kf::Covariance P = L * L.transpose(), P_ref = P;
  Kf::State x = Kf::State::LinSpaced(0.5, 7), x_ref = x;
  kf.predict_dense(x, P, 0.1);
  const Kf::Covariance A = Kf::transition(0.1);
  x_ref = A * x_ref;
  P_ref = A * P_ref * A.transpose() + Q;
  EXPECT_LT((x - x_ref).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((P - P_ref).cwiseAbs().maxCoeff(), 1e-12);
  const Kf::Measurement y = measurement(0.3, -0.2, 0.1) - measurement(0, 0, 0);
  kf.update_dense(x, P, y);
  const Kf::MeasurementCovariance S = H * P_ref * H.transpose() + R;
  const Eigen::Matrix<double, 13, 7> K = P_ref * H.transpose() * S.inverse();
  x_ref += K * y;
  P_ref = (Kf::Covariance::Identity() - K * H) * P_ref;
  EXPECT_LT((x - x_ref).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((P - P_ref).cwiseAbs().maxCoeff(), 1e-12);

  Filtered structured = born(kf, measurement(1, 2, 3)), dense = structured;
  for (int step = 1; step <= 4; ++step) {
    kf.predict(structured.x, structured.P, 0.1);
    kf.predict_dense(dense.x, dense.P, 0.1);
    const Kf::Measurement z = measurement(1 + step, 2 - step, 3);
    update_with(kf, structured, z);
    kf.update_dense(dense.x, dense.P, z - Kf::measured(dense.x));
    EXPECT_LT((structured.x - dense.x).cwiseAbs().maxCoeff(), 1e-12) << "step " << step;
    EXPECT_LT((structured.P - dense.P).cwiseAbs().maxCoeff(), 1e-12) << "step " << step;
  }
}

}  // namespace
}  // namespace motbench
