// rounded_as_printed against the definition: print with fmt (correctly rounded) and read the text
// back with from_chars. Random values of every magnitude a box field takes, the halfway cases a
// naive round(v * 10^d) / 10^d gets wrong, signed zeros and values beyond the fast path.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "core/io/decimal_rounding.hpp"

namespace motbench {
namespace {

double printed_and_read(double v, int decimals) {
  const std::string text = fmt::format("{:.{}f}", v, decimals);
  double out = 0;
  std::from_chars(text.data(), text.data() + text.size(), out);
  return out;
}

// Bit equality (so that -0.0 and 0.0 differ).
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_as_printed(double v, int decimals) {
  const double got = rounded_as_printed(v, decimals), want = printed_and_read(v, decimals);
  EXPECT_TRUE(same_bits(got, want))
      << fmt::format("{:.17g} at {} decimals: {:.17g}, printed {:.17g}", v, decimals, got, want);
}

TEST(RoundedAsPrinted, EqualsPrintingOnRandomValues) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-6, 5);
  for (int i = 0; i < 200000; ++i) {
    const double magnitude = std::pow(10.0, exponent(rng));
    const double v = (rng() & 1 ? -1 : 1) * magnitude * std::generate_canonical<double, 53>(rng);
    expect_as_printed(v, static_cast<int>(rng() % 7));
  }
}

TEST(RoundedAsPrinted, EqualsPrintingAtHalfwayPoints) {
  // k + 0.5 units of the last digit and its neighbouring doubles: the binary value decides.
  for (int decimals = 0; decimals <= 4; ++decimals)
    for (int k = -2000; k <= 2000; ++k) {
      const double half = (k + 0.5) / std::pow(10.0, decimals);
      expect_as_printed(half, decimals);
      expect_as_printed(std::nextafter(half, 1e300), decimals);
      expect_as_printed(std::nextafter(half, -1e300), decimals);
    }
  // Famous cases: 2.675 is 2.67499999... in binary, 1.005 is 1.00499999..., 0.125 exact.
  EXPECT_EQ(rounded_as_printed(2.675, 2), 2.67);
  EXPECT_EQ(rounded_as_printed(1.005, 2), 1.0);
  EXPECT_EQ(rounded_as_printed(0.125, 2), 0.12);  // exact tie: to even, as printing does
  EXPECT_EQ(rounded_as_printed(0.375, 2), 0.38);
}

TEST(RoundedAsPrinted, KeepsTheSignOfZeroAndHandlesLargeAndOddInputs) {
  EXPECT_TRUE(same_bits(rounded_as_printed(-0.001, 2), -0.0));
  EXPECT_TRUE(same_bits(rounded_as_printed(0.001, 2), 0.0));
  EXPECT_TRUE(same_bits(rounded_as_printed(-0.0, 2), -0.0));
  for (double v : {1e12 + 0.123456, -3.5e15, 1e300, 123456789.987654})
    for (int d : {0, 2, 6}) expect_as_printed(v, d);
  EXPECT_TRUE(std::isnan(rounded_as_printed(std::numeric_limits<double>::quiet_NaN(), 2)));
  EXPECT_EQ(rounded_as_printed(std::numeric_limits<double>::infinity(), 2),
            std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace motbench
