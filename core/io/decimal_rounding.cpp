#include "core/io/decimal_rounding.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace motbench {

namespace {

double printed_and_read_back(double v, int decimals) {
  char buf[400];
  const auto res = fmt::format_to_n(buf, sizeof buf - 1, "{:.{}f}", v, decimals);
  double out = v;
  std::from_chars(buf, res.out, out);
  return out;
}

// Powers of ten as literals: exact doubles up to 10^22.
constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

}  // namespace

double rounded_as_printed(double v, int decimals) {
  // t = v 10^d carries a relative error below 2^-53 (10^d is exact up to d = 22): for |t| < 1e9
  // that is under 1.2e-7, so when t is more than 1e-6 away from a halfway point the printed
  // digits are those of the nearest integer k, and k / 10^d (both exact, one IEEE division) is
  // the double nearest to the printed decimal, as reading it back gives. Near halfway points,
  // or for large values, print for real.
  if (decimals < 0 || decimals > 22 || !std::isfinite(v)) return printed_and_read_back(v, decimals);
  const double scale = kPowersOfTen[decimals];
  const double t = v * scale;
  if (std::fabs(t) >= 1e9) return printed_and_read_back(v, decimals);
  const double k = std::nearbyint(t);
  if (std::fabs(t - k) > 0.5 - 1e-6) return printed_and_read_back(v, decimals);
  // -0.0 prints as "-0.00" and reads back as -0.0: keep the sign as the printing does.
  return k == 0 ? std::copysign(0.0, v) : k / scale;
}

}  // namespace motbench
