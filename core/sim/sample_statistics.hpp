#pragma once
// The mean and sample standard deviation of measured or simulated values (sensor fits, the
// fidelity table's seeds).

#include <cmath>
#include <numeric>
#include <span>

namespace motbench::sim {

// 0 for no values.
inline double mean(std::span<const double> v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

// With n - 1 in the denominator; 0 for fewer than two values.
inline double sample_standard_deviation(std::span<const double> v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / double(v.size() - 1));
}

}  // namespace motbench::sim
