#pragma once
// Paired bootstrap over sequences: a confidence interval for metric(A) - metric(B) of two
// configurations evaluated on the same sequences, so that a gain can be told from noise.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>

#include "core/eval/class_metrics.hpp"
#include "optim/scores.hpp"

namespace motbench {

struct BootstrapSettings {
  std::size_t resamples = 2000;  // at least 2
  double level = 0.95;           // in (0, 1)
  std::uint64_t seed = 1;
};

struct BootstrapInterval {
  double estimate = 0;          // metric(A) - metric(B), each combined over the sequences as given
  double lower = 0, upper = 0;  // percentile interval at `level`
  double standard_error = 0;    // standard deviation of the resampled differences
  double level = 0.95;
  std::size_t resamples = 0;
  std::uint64_t seed = 0;
  std::size_t sequences = 0;
};

// Each of `resamples` resamples draws n = a.size() sequence indices with replacement and combines
// the SAME indices of a and b (combine_class_metrics, as TrackEval combines sequences), so the
// difference keeps the pairing; a[i] and b[i] are the same sequence. The metric of a combined
// ClassMetrics is scores_of(m).get(metric).
//
// The draws are specified, so a seed gives the same interval on every platform: one
// std::mt19937_64 seeded with `seed`, n indices per resample in turn, each from one or more
// engine outputs x: x < (2^64 mod n) is rejected (so the accepted range is a multiple of n and
// the mapping is unbiased), otherwise the index is x mod n. A resample's indices are combined in
// ascending order, so its value depends only on how often each sequence was drawn (and the
// resample that draws every sequence once gives exactly `estimate`).
//
// With the B sorted differences d_0 <= ... <= d_{B-1}, the p-quantile is Hyndman and Fan's
// type 7 (R's default, numpy's "linear"): h = (B - 1) p, d_floor(h) + (h - floor(h)) *
// (d_floor(h)+1 - d_floor(h)). lower and upper are the (1 - level) / 2 and (1 + level) / 2
// quantiles; standard_error is the sample standard deviation (denominator B - 1).
//
// Throws std::invalid_argument when a and b differ in size or are empty, level is not in
// (0, 1), or resamples < 2.
BootstrapInterval paired_bootstrap(std::span<const ClassMetrics> a, std::span<const ClassMetrics> b,
                                   Metric metric, const BootstrapSettings& settings = {});

// {"estimate", "lower", "upper", "standard_error", "level", "resamples", "seed", "sequences"}
nlohmann::ordered_json to_json(const BootstrapInterval& ci);

}  // namespace motbench
