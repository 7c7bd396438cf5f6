#pragma once
// Study: searches a parameter space for the point that maximises one metric, with an NLopt
// algorithm or the RANDOM / SOBOL baseline, under budgets of evaluations and evaluation time,
// with restarts. Deterministic for a given seed; every evaluation goes through an
// EvaluationCache, so integer plateaus, repeated points and resumed studies cost nothing.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "optim/evaluation_cache.hpp"
#include "optim/scores.hpp"
#include "optim/space.hpp"

namespace motbench {

struct StudySettings {
  std::string algorithm = "GN_DIRECT_L";
  std::string local_algorithm = "LN_SBPLX";  // the local optimiser of GN_MLSL_LDS
  std::size_t max_evaluations = 300;         // distinct points evaluated
  // 0: no limit. Compared with the recorded time of the evaluations, so that a resumed study
  // takes the same decisions as the run it continues.
  double max_seconds = 0;
  // Runs of the optimiser sharing the budget; run 0 starts at the defaults, the others at
  // seeded random points. When the runs end early, further runs use the rest of the budget.
  std::size_t restarts = 1;
  std::uint64_t seed = 1;
  Metric metric = Metric::HOTA;
};

struct StudyEvaluation {
  std::vector<double> values;  // parameter values, integers rounded
  Scores scores;
  double objective = 0;  // scores.get(metric)
  double seconds = 0;
  std::size_t restart = 0;
};

struct StudyResult {
  std::vector<StudyEvaluation> evaluations;  // distinct points, in the order first asked for
  std::size_t best = 0;                      // index of the best (first of equals)
  std::size_t calls = 0;                     // objective calls of the optimiser, repeats included
  std::size_t runs = 0;                      // optimiser runs started
  std::string stop_reason;                   // "evaluations", "time" or "converged"
  double evaluation_seconds = 0;

  const StudyEvaluation& best_evaluation() const { return evaluations.at(best); }
  // Evaluations that failed (an external tracker's error; objective kFailedObjective).
  std::size_t failures() const;
};

using PointEvaluator = std::function<Scores(std::span<const double> values)>;

// `start` holds the parameter values the first run starts from (the defaults; clamped to the
// bounds). Evaluations are looked up in and recorded to `cache` under `stage`. Throws
// InputError for an unknown algorithm or one that cannot search this space.
StudyResult run_study(const ParameterSpace& space, std::span<const double> start,
                      const StudySettings& settings, const std::string& stage,
                      EvaluationCache& cache, const PointEvaluator& evaluate);

}  // namespace motbench
