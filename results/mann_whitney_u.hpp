#pragma once
// The two-sided Mann-Whitney U test of two independent samples, computed as SciPy's
// scipy.stats.mannwhitneyu does by default — the test Google Benchmark's tools/compare.py runs
// on the repetitions of two builds: U from midranks (ties share their mean rank); the exact
// distribution of U when either sample has at most 8 values and there are no ties, otherwise
// the normal approximation with the tie correction and a continuity correction of 1/2.
#include <span>

namespace motbench {

struct MannWhitneyU {
  double u = 0;        // U of the first sample
  double p_value = 1;  // two-sided
};

// Throws std::invalid_argument when a sample is empty.
MannWhitneyU mann_whitney_u(std::span<const double> a, std::span<const double> b);

}  // namespace motbench
