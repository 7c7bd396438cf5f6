#pragma once
// PipelineSearch: successive halving (Jamieson & Talwalkar 2016; one bracket of Hyperband, Li et
// al., JMLR 2018) over pipeline candidates. Every candidate starts with a small budget of
// evaluations of its own numeric space (its defaults first, then an NLopt or SOBOL study); the
// best 1/eta by training score go on with a larger budget, each rung spending about the same
// share of the total, until few are left. Studies
// are deterministic and their evaluations cached, so a larger budget continues a smaller one.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/evaluation_cache.hpp"
#include "optim/pipeline_space.hpp"
#include "optim/study.hpp"

namespace motbench {

struct PipelineSearchSettings {
  std::size_t max_evaluations = 2000;  // over every candidate and rung
  std::size_t eta = 3;                 // kept fraction 1/eta per rung, budget growth eta
  std::size_t finalists = 3;           // halving stops once at most this many are left
  StudySettings study;                 // algorithm, seed and metric of every candidate's study
  // A rung's candidates evaluated side by side on this many threads of one process (an
  // evaluation alone keeps them busy only while its longest sequence runs); same results.
  int threads = 1;
};

struct CandidateRecord {
  std::size_t rung = 0;         // last rung reached (0: the first)
  std::size_t evaluations = 0;  // distinct points evaluated, the defaults included
  Scores scores;                // best on the training sequences
  double objective = 0;
  bool best_is_default = true;   // the candidate's own configuration scored best
  std::vector<double> values;    // best parameter values (the defaults when best_is_default)
  std::vector<double> defaults;  // the candidate's own values
  nlohmann::json config;         // the best configuration
};

struct RungRecord {
  std::size_t budget = 0;      // evaluations per candidate, cumulative
  std::size_t candidates = 0;  // candidates in the rung
};

struct PipelineSearchResult {
  std::vector<CandidateRecord> records;  // parallel to the candidates
  std::vector<RungRecord> rungs;
  std::vector<std::size_t> finalists;  // candidates of the last rung, best first
  std::size_t evaluations = 0;         // distinct points, all candidates
};

// Scores of a configuration on the sequences the search runs on.
using ConfigEvaluator = std::function<Scores(const nlohmann::json& config)>;

// Each candidate's evaluations are cached under "<stage>/<candidate name>".
PipelineSearchResult run_pipeline_search(const std::vector<PipelineCandidate>& candidates,
                                         const PipelineSearchSettings& settings,
                                         const std::string& stage, EvaluationCache& cache,
                                         const ConfigEvaluator& evaluate);

// The evaluations the schedule plans (an upper bound: a study may converge before its budget);
// more than max_evaluations when rung 0 alone (one per candidate) exceeds its share.
std::size_t planned_evaluations(std::size_t candidates, const PipelineSearchSettings& settings);

// Each rung's evaluations per candidate (cumulative): rungs keep ceil(n / eta) candidates until
// at most `finalists` are left, and each spends about max_evaluations / rungs (at least one
// evaluation per candidate), as in one Hyperband bracket. Throws std::invalid_argument when
// eta < 2 (as run_pipeline_search does).
std::vector<std::size_t> rung_budgets(std::size_t candidates,
                                      const PipelineSearchSettings& settings);

}  // namespace motbench
