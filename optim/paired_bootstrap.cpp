#include "optim/paired_bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "optim/tracking_objective.hpp"

namespace motbench {

namespace {

// An index in [0, n) from the engine, by rejection: std::uniform_int_distribution would do, but
// its algorithm is left to the standard library, and intervals must not change with it.
std::size_t draw_index(std::mt19937_64& engine, std::uint64_t n) {
  // 2^64 mod n, in unsigned arithmetic: the 2^64 - reject_below accepted values are a multiple
  // of n, so x mod n takes each index equally often.
  const std::uint64_t reject_below = (std::uint64_t{0} - n) % n;
  for (;;) {
    const std::uint64_t x = engine();
    if (x >= reject_below) return static_cast<std::size_t>(x % n);
  }
}

double metric_of(std::span<const ClassMetrics> parts, Metric metric) {
  return scores_of(combine_class_metrics(parts)).get(metric);
}

// The sequences' metrics with only what `metric` reads: sAMOTA's kept boxes are dropped unless
// the interval is of sAMOTA, so resampling costs what it did before sAMOTA existed (an sAMOTA
// interval runs evaluate.py's passes once per resample).
std::vector<ClassMetrics> needed_for(std::span<const ClassMetrics> parts, Metric metric) {
  const bool keep_samota = metric_family(metric) == "samota";
  std::vector<ClassMetrics> out;
  out.reserve(parts.size());
  for (const ClassMetrics& m : parts)
    out.push_back({m.hota, m.clear, m.identity, m.count, keep_samota ? m.samota : std::nullopt});
  return out;
}

// Hyndman and Fan's type 7 on sorted values, for p in [0, 1].
double quantile_type7(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

}  // namespace

BootstrapInterval paired_bootstrap(std::span<const ClassMetrics> all_a,
                                   std::span<const ClassMetrics> all_b, Metric metric,
                                   const BootstrapSettings& settings) {
  if (all_a.size() != all_b.size())
    throw std::invalid_argument("paired_bootstrap: a and b must hold the same sequences");
  if (all_a.empty()) throw std::invalid_argument("paired_bootstrap: no sequence");
  if (!(settings.level > 0 && settings.level < 1))
    throw std::invalid_argument("paired_bootstrap: level must be in (0, 1)");
  if (settings.resamples < 2)
    throw std::invalid_argument("paired_bootstrap: at least 2 resamples are needed");

  const std::vector<ClassMetrics> a = needed_for(all_a, metric), b = needed_for(all_b, metric);
  const std::size_t n = a.size();
  BootstrapInterval ci;
  ci.estimate = metric_of(a, metric) - metric_of(b, metric);
  ci.level = settings.level;
  ci.resamples = settings.resamples;
  ci.seed = settings.seed;
  ci.sequences = n;

  // The resampled sequences are copied into buffers reused across resamples, not allocated per
  // resample (a ClassMetrics without sAMOTA's kept boxes is about 2 kB; with them, as for an
  // sAMOTA study, each copy holds the sequence's frames).
  std::mt19937_64 engine(settings.seed);
  std::vector<std::size_t> indices(n);
  std::vector<ClassMetrics> resample_a(n), resample_b(n);
  std::vector<double> differences(settings.resamples);
  for (double& d : differences) {
    for (std::size_t& i : indices) i = draw_index(engine, n);
    std::sort(indices.begin(), indices.end());
    for (std::size_t k = 0; k < n; ++k) {
      resample_a[k] = a[indices[k]];
      resample_b[k] = b[indices[k]];
    }
    d = metric_of(resample_a, metric) - metric_of(resample_b, metric);
  }

  // Deviations from the first difference, then from their mean: equal differences give an
  // error of exactly 0 (a plain mean of equal values need not round back to the value).
  const double shift = differences.front();
  double mean = 0;
  for (double d : differences) mean += d - shift;
  mean /= static_cast<double>(differences.size());
  double squares = 0;
  for (double d : differences) squares += (d - shift - mean) * (d - shift - mean);
  ci.standard_error = std::sqrt(squares / static_cast<double>(differences.size() - 1));

  std::sort(differences.begin(), differences.end());
  ci.lower = quantile_type7(differences, (1 - settings.level) / 2);
  ci.upper = quantile_type7(differences, (1 + settings.level) / 2);
  return ci;
}

nlohmann::ordered_json to_json(const BootstrapInterval& ci) {
  return {{"estimate", ci.estimate}, {"lower", ci.lower},
          {"upper", ci.upper},       {"standard_error", ci.standard_error},
          {"level", ci.level},       {"resamples", ci.resamples},
          {"seed", ci.seed},         {"sequences", ci.sequences}};
}

}  // namespace motbench
