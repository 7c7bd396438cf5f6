// The simulator's generator: reproducible from a seed, independent streams, and draws with the
// moments of their distributions (checked on 200,000 samples, tolerances ~5 standard errors).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/sim/random.hpp"

namespace motbench::sim {
namespace {

TEST(Rng, SameSeedSameNumbersOtherSeedOthers) {
  Rng a(42), b(42), c(43);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differ += x != c.next();
  }
  EXPECT_EQ(differ, 100);
  EXPECT_NE(mix_seed(1, 0), mix_seed(1, 1));
  EXPECT_NE(mix_seed(1, 0), mix_seed(2, 0));
}

TEST(Rng, UniformNormalPoissonMoments) {
  Rng rng(7);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0, sp = 0, sp2 = 0;
  double umin = 1, umax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    umin = std::min(umin, u), umax = std::max(umax, u);
    su += u;
    const double z = rng.normal(2.0, 0.5);
    sn += z, sn2 += z * z;
    const double k = rng.poisson(2.5);
    sp += k, sp2 += k * k;
  }
  EXPECT_GE(umin, 0.0);
  EXPECT_LT(umax, 1.0);
  EXPECT_NEAR(su / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  const double mn = sn / n, vn = sn2 / n - mn * mn;
  EXPECT_NEAR(mn, 2.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(vn, 0.25, 0.25 * 5 * std::sqrt(2.0 / n));
  const double mp = sp / n, vp = sp2 / n - mp * mp;
  EXPECT_NEAR(mp, 2.5, 5 * std::sqrt(2.5 / n));
  EXPECT_NEAR(vp, 2.5, 0.05);  // a Poisson count's variance equals its mean
  EXPECT_EQ(rng.poisson(0.0), 0);
}

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

TEST(Rng, InverseNormalCdfInvertsTheCdf) {
  EXPECT_NEAR(inverse_normal_cdf(0.975), 1.959963984540054, 1e-14);  // the 95 % quantile
  EXPECT_NEAR(inverse_normal_cdf(0.5), 0.0, 1e-15);
  for (double p : {1e-12, 1e-6, 0.001, 0.02, 0.02425, 0.1, 0.3, 0.7, 0.97, 0.999999}) {
    const double z = inverse_normal_cdf(p);
    EXPECT_NEAR(normal_cdf(z), p, 1e-13 * std::max(p, 1e-3)) << p;
    // 1 - p keeps few digits of a tiny p: the mirror image only where it keeps them.
    if (p >= 1e-3 && p <= 0.999) {
      EXPECT_NEAR(inverse_normal_cdf(1 - p), -z, 1e-12) << p;
    }
  }
}

// The mean of a normal cut to [lo, hi]: mu + sigma (phi(a) - phi(b)) / (Phi(b) - Phi(a)).
double truncated_mean(double mu, double sigma, double lo, double hi) {
  const double a = (lo - mu) / sigma, b = (hi - mu) / sigma;
  const auto phi = [](double z) { return std::exp(-z * z / 2) / std::sqrt(2 * std::numbers::pi); };
  const double mass = 0.5 * (std::erfc(a / std::sqrt(2.0)) - std::erfc(b / std::sqrt(2.0)));
  return mu + sigma * (phi(a) - phi(b)) / mass;
}

TEST(Rng, TruncatedNormalFarInATailHasTheTruncatedMoments) {
  // SMURF's fitted false-positive pedestrian scores: a normal at -2.65 cut to [0.1, 0.65],
  // about 1e-7 of its mass inside; and the mirror image above the mean, and a central cut.
  struct Case {
    double mu, sigma, lo, hi;
  };
  for (const Case c :
       {Case{-2.65, 0.531, 0.1, 0.65}, Case{3.0, 0.4, -0.5, 0.2}, Case{0.3, 0.5, 0.1, 0.9}}) {
    Rng rng(11);
    constexpr int kN = 200000;
    double sum = 0, sum2 = 0, lo = c.hi, hi = c.lo;
    for (int i = 0; i < kN; ++i) {
      const double x = rng.truncated_normal(c.mu, c.sigma, c.lo, c.hi);
      sum += x, sum2 += x * x;
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    const double mean = sum / kN, sd = std::sqrt(sum2 / kN - mean * mean);
    EXPECT_GE(lo, c.lo);
    EXPECT_LE(hi, c.hi);
    EXPECT_GT(sd, 0.01);  // not one clamped value
    EXPECT_NEAR(mean, truncated_mean(c.mu, c.sigma, c.lo, c.hi), 5 * sd / std::sqrt(kN)) << c.mu;
  }
}

}  // namespace
}  // namespace motbench::sim
