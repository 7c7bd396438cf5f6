#include "results/mann_whitney_u.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace motbench {

namespace {

struct Ranks {
  double first_sample_sum = 0;  // of the midranks of a's values
  double tie_term = 0;          // sum over groups of tied values of t^3 - t
};

Ranks rank(std::span<const double> a, std::span<const double> b) {
  std::vector<std::pair<double, bool>> all;  // value, from a
  for (double v : a) all.emplace_back(v, true);
  for (double v : b) all.emplace_back(v, false);
  std::sort(all.begin(), all.end());
  Ranks r;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    const double midrank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 ... j
    const auto t = static_cast<double>(j - i);
    r.tie_term += t * t * t - t;
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second) r.first_sample_sum += midrank;
    i = j;
  }
  return r;
}

// P(U >= u) under the null hypothesis, from the number of arrangements giving each U:
// count(n1, n2, k) = count(n1 - 1, n2, k - n2) + count(n1, n2 - 1, k).
double exact_upper_tail(int n1, int n2, double u) {
  const int max_u = n1 * n2;
  // table[j][k]: arrangements of i values of a and j values of b with U = k (i grows outside).
  std::vector<std::vector<double>> table(n2 + 1, std::vector<double>(max_u + 1, 0));
  for (int j = 0; j <= n2; ++j) table[j][0] = 1;  // i = 0
  for (int i = 1; i <= n1; ++i) {
    std::vector<std::vector<double>> next(n2 + 1, std::vector<double>(max_u + 1, 0));
    next[0][0] = 1;
    for (int j = 1; j <= n2; ++j)
      for (int k = 0; k <= max_u; ++k) next[j][k] = (k >= j ? table[j][k - j] : 0) + next[j - 1][k];
    table = std::move(next);
  }
  double total = 0, tail = 0;
  for (int k = 0; k <= max_u; ++k) {
    total += table[n2][k];
    if (k >= u - 1e-9) tail += table[n2][k];
  }
  return tail / total;
}

}  // namespace

MannWhitneyU mann_whitney_u(std::span<const double> a, std::span<const double> b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("mann_whitney_u: an empty sample");
  const auto n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  const Ranks r = rank(a, b);
  MannWhitneyU out;
  out.u = r.first_sample_sum - n1 * (n1 + 1) / 2;
  const double u_max = std::max(out.u, n1 * n2 - out.u);
  double p = 0;
  if ((a.size() <= 8 || b.size() <= 8) && r.tie_term == 0) {
    p = 2 * exact_upper_tail(static_cast<int>(a.size()), static_cast<int>(b.size()), u_max);
  } else {
    const double n = n1 + n2;
    const double sigma = std::sqrt(n1 * n2 / 12 * ((n + 1) - r.tie_term / (n * (n - 1))));
    if (!(sigma > 0)) return out;  // every value equal: no evidence of a difference
    const double z = (u_max - n1 * n2 / 2 - 0.5) / sigma;
    p = std::erfc(z / std::sqrt(2.0));  // 2 * the normal's upper tail at z
  }
  out.p_value = std::min(1.0, p);
  return out;
}

}  // namespace motbench
