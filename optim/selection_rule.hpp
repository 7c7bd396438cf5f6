#pragma once
// The one-standard-error rule (Hastie, Tibshirani and Friedman, The Elements of Statistical
// Learning, 7.10): of configurations scored on the same sequences, keep the simplest one whose
// score is within one standard error of the best, rather than the best by a margin that is noise.

#include <span>
#include <string>
#include <vector>

#include "core/eval/class_metrics.hpp"
#include "optim/paired_bootstrap.hpp"
#include "optim/scores.hpp"

namespace motbench {

struct SelectionCandidate {
  std::string name;
  std::vector<ClassMetrics> per_sequence;  // same sequences, same order, for every candidate
  int complexity = 0;  // lower = simpler (e.g. number of changed parameters; a preset's defaults 0)
};

struct SelectionOutcome {
  std::size_t best = 0;                 // highest combined metric (first of equals)
  std::size_t chosen = 0;               // the simplest candidate within one standard error of best
  std::vector<double> scores;           // combined metric of each candidate
  std::vector<double> standard_errors;  // bootstrap SE of (best - candidate), 0 for the best
};

// Candidate c is "within one SE" when score(best) - score(c) <= the standard error of
// paired_bootstrap(best, c, metric, settings). Among those, the lowest complexity wins; ties are
// broken by the higher score, then the lower index. Every pair uses the same seed, so every
// candidate is compared with the best on the same resamples.
// Throws std::invalid_argument when there is no candidate, a candidate has no sequence, or the
// candidates differ in their number of sequences; with two candidates or more, also as
// paired_bootstrap for bad settings.
SelectionOutcome one_standard_error_choice(std::span<const SelectionCandidate> candidates,
                                           Metric metric, const BootstrapSettings& settings = {});

}  // namespace motbench
