// Expected p-values worked out by hand (exact cases: counting the 20 or 56 equally likely
// rank sets) and, for the normal approximation, z from the formula evaluated by hand with the
// tail taken from the normal distribution; SciPy's mannwhitneyu gives the same numbers.
#include "results/mann_whitney_u.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace motbench {
namespace {

TEST(MannWhitneyU, ExactForSmallSamplesWithoutTies) {
  // {1,2,3} vs {4,5,6}: U = 0; the largest U (9) is 1 of the C(6,3) = 20 rank sets: p = 2/20.
  const std::vector<double> a = {1, 2, 3}, b = {4, 5, 6};
  const MannWhitneyU r = mann_whitney_u(a, b);
  EXPECT_EQ(r.u, 0);
  EXPECT_NEAR(r.p_value, 0.1, 1e-12);
  EXPECT_NEAR(mann_whitney_u(b, a).p_value, 0.1, 1e-12);  // symmetric
  // {1,2,4} vs {3,5,6,7,8}: U = 1; U <= 1 for 2 of the 56 rank sets: p = 4/56.
  const std::vector<double> c = {1, 2, 4}, d = {3, 5, 6, 7, 8};
  EXPECT_EQ(mann_whitney_u(c, d).u, 1);
  EXPECT_NEAR(mann_whitney_u(c, d).p_value, 4.0 / 56, 1e-12);
  // {1,5,9} vs {2,3,4,6,7}: U = 8 of 15, the middle: p = 2 * 28/56, clipped to 1.
  const std::vector<double> e = {1, 5, 9}, f = {2, 3, 4, 6, 7};
  EXPECT_EQ(mann_whitney_u(e, f).p_value, 1.0);
}

TEST(MannWhitneyU, NormalApproximationForNineRunsEach) {
  // 1..9 vs 10..18: U = 0, mu = 40.5, sigma = sqrt(81 * 19 / 12) = 11.3248,
  // z = (81 - 40.5 - 0.5) / sigma = 3.5321, p = 2 * (1 - Phi(z)) = 4.1229e-4.
  std::vector<double> a, b;
  for (int i = 1; i <= 9; ++i) a.push_back(i), b.push_back(i + 9);
  const MannWhitneyU r = mann_whitney_u(a, b);
  EXPECT_EQ(r.u, 0);
  EXPECT_NEAR(r.p_value, 4.1229e-4, 1e-7);
  EXPECT_LT(r.p_value, 0.05);  // compare.py's alpha: significant
}

TEST(MannWhitneyU, TiesUseMidranksAndTheTieCorrection) {
  // {1,2,2,3} vs {2,3,4,5}: ranks 1, 3, 3, 5.5 for a (2 is tied three times at ranks 2-4, 3 twice
  // at 5-6), U = 12.5 - 10 = 2.5; tie term 24 + 6 = 30; sigma = sqrt(16/12 * (9 - 30/56))
  // = 3.35942; z = (13.5 - 8 - 0.5) / sigma = 1.48835; p = 0.136658.
  const std::vector<double> a = {1, 2, 2, 3}, b = {2, 3, 4, 5};
  const MannWhitneyU r = mann_whitney_u(a, b);
  EXPECT_EQ(r.u, 2.5);
  EXPECT_NEAR(r.p_value, 0.136658, 1e-6);
  // All equal: no difference at all.
  const std::vector<double> same = {7, 7, 7};
  EXPECT_EQ(mann_whitney_u(same, same).p_value, 1.0);
  EXPECT_THROW(mann_whitney_u({}, same), std::invalid_argument);
}

}  // namespace
}  // namespace motbench
