// inverse_from_cholesky against a 2 × 2 inverse by hand and, on 7 × 7 covariances of the
// innovation's kind, against the identity S S⁻¹ = I and Eigen's LU inverse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/filters/spd_inverse.hpp"

namespace motbench {
namespace {

TEST(SpdInverse, TwoByTwoByHand) {
  // S = [4 2; 2 3] = L Lᵀ with L = [2 0; 1 √2]; S⁻¹ = [3 −2; −2 4] / 8.
  Eigen::Matrix2d L{{2, 0}, {1, std::sqrt(2.0)}};
  const Eigen::Matrix2d inv = inverse_from_cholesky(L);
  EXPECT_NEAR(inv(0, 0), 3.0 / 8, 1e-15);
  EXPECT_NEAR(inv(0, 1), -2.0 / 8, 1e-15);
  EXPECT_NEAR(inv(1, 0), -2.0 / 8, 1e-15);
  EXPECT_NEAR(inv(1, 1), 4.0 / 8, 1e-15);
}

TEST(SpdInverse, SevenBySevenCovariancesAgreeWithLuAndAreSymmetric) {
  using M7 = Eigen::Matrix<double, 7, 7>;
  std::srand(7);
  for (int trial = 0; trial < 50; ++trial) {
    // A P + R like an innovation covariance: a random Gram matrix plus a positive diagonal
    // spanning three orders of magnitude.
    const M7 a = M7::Random();
    M7 s = a * a.transpose();
    for (int i = 0; i < 7; ++i) s(i, i) += std::pow(10.0, (i % 4) - 1);
    const M7 L = Eigen::LLT<M7>(s).matrixL();
    const M7 inv = inverse_from_cholesky(L);
    const M7 lu = Eigen::PartialPivLU<M7>(s).inverse();
    EXPECT_EQ(inv, inv.transpose()) << "trial " << trial;
    EXPECT_LT((s * inv - M7::Identity()).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
    EXPECT_LT((inv - lu).cwiseAbs().maxCoeff(), 1e-10 * lu.cwiseAbs().maxCoeff())
        << "trial " << trial;
  }
}

}  // namespace
}  // namespace motbench
