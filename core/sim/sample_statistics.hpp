#pragma once
// The mean, sample standard deviation and median of measured or simulated values (sensor fits,
// the fidelity table's seeds).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <span>
#include <vector>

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

// The middle value; of an even count, the upper of the two middle ones (a value of the sample,
// found without sorting). T() for no values.
template <class T>
T upper_median(std::vector<T> v) {
  if (v.empty()) return T();
  const auto middle = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}

}  // namespace motbench::sim
