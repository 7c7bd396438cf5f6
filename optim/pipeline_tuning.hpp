#pragma once
// PipelineTuning: one class's pipeline-search job — the search on the training sequences, the
// selection rule among its finalists and the presets, held-out scores with paired bootstrap
// intervals, and optionally k-fold cross-validation of the whole procedure — journaled and
// resumable like a preset's tuning job.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/eval/class_metrics.hpp"
#include "optim/objective.hpp"
#include "optim/paired_bootstrap.hpp"
#include "optim/pipeline_search.hpp"
#include "optim/pipeline_space.hpp"
#include "optim/selection_rule.hpp"
#include "optim/validation.hpp"

namespace motbench {

// "best": the finalist with the highest training score. "one-se": among the finalists, the
// presets (at their best point) and the given configurations, the simplest within one bootstrap
// standard error of the best (preset's own or given configuration < tuned preset < a new
// combination). "cv" (needs folds): the search with one-se, unless a configuration fitted to
// nothing of the training split (a preset's own or a given one) scores at least as well on the
// training sequences as the search scores cross-validated (its folds' held-out sequences
// pooled) — an out-of-sample score against out-of-sample scores, where one-se compares them
// with the finalists' in-sample training scores.
enum class SelectionRule { Best, OneStandardError, CrossValidated };
SelectionRule parse_selection_rule(const std::string& name, const std::string& source);
std::string_view selection_rule_name(SelectionRule rule);

struct PipelineTuningTask {
  std::string cls;
  std::vector<PipelineCandidate> candidates;  // presets first, then given configurations
  std::vector<RejectedCombination> rejected;  // recorded only
  std::vector<std::string> train, holdout;    // holdout may be empty when folds >= 2
  std::size_t folds = 0;
  PipelineSearchSettings settings;
  SelectionRule selection = SelectionRule::OneStandardError;
  BootstrapSettings bootstrap;
  nlohmann::json data;       // what the objective evaluates (dataset, detections, protocol)
  std::string journal_path;  // empty: no journal
  bool resume = false;
};

// The search and selection on one list of training sequences.
struct PipelineChoice {
  PipelineSearchResult search;
  std::vector<std::size_t> pool;      // candidates the rule chose among
  SelectionOutcome selection;         // over `pool`
  std::size_t best = 0, chosen = 0;   // candidate indices: highest train score, the rule's pick
  std::size_t default_candidate = 0;  // best preset on train by its own configuration, else 0
  nlohmann::json tuned_config;        // the chosen candidate's best configuration
  Scores train_default, train_tuned;
};

struct PipelineFold {
  Fold fold;
  PipelineChoice choice;
  Scores holdout_default, holdout_tuned;
};

// The "cv" rule's comparison: the search's cross-validated score (folds pooled) against the best
// fixed configuration's training score.
struct CrossValidatedChoice {
  double search_pooled = 0;  // the metric, folds' held-out sequences pooled
  std::size_t fixed = 0;     // candidate index: the best preset's own or given configuration
  double fixed_train = 0;    // its metric on the training sequences
  bool fixed_chosen = false;
};

struct PresetHoldout {
  std::string name;
  Scores scores;
  std::vector<ClassMetrics> per_sequence;
};

struct PipelineTuningOutcome {
  std::string cls;
  SelectionRule selection = SelectionRule::OneStandardError;
  PipelineSearchSettings settings;
  nlohmann::json data;
  std::vector<std::string> train, holdout;
  std::vector<PipelineCandidate> candidates;
  std::vector<RejectedCombination> rejected;
  PipelineChoice choice;  // under "cv", the fixed configuration when cv_choice says so
  std::optional<CrossValidatedChoice> cv_choice;
  // Both set when there is a held-out split; the default is choice.default_candidate's own
  // configuration (a combination's when there is no preset).
  std::optional<Scores> holdout_default, holdout_tuned;
  std::optional<BootstrapInterval> holdout_gain;  // tuned - default
  std::vector<PresetHoldout> presets_holdout;     // every preset's own configuration
  std::size_t best_preset_holdout = 0;  // the best of them on the held-out split (first of equals)
  std::optional<BootstrapInterval> holdout_gain_over_best_preset;  // vs the best of those
  std::vector<PipelineFold> folds;
  // Cross-validated: the mean of the folds' held-out scores, and the folds' held-out sequences
  // pooled into one evaluation (each sequence is held out exactly once).
  std::optional<Scores> cv_mean_default, cv_mean_tuned, cv_pooled_default, cv_pooled_tuned;
  std::size_t fresh_evaluations = 0;
  double wall_seconds = 0;
};

// What the scores of a task depend on; its journal is resumed only by a task with the same.
nlohmann::json pipeline_tuning_identity(const PipelineTuningTask& task);

// The evaluations `task` plans, for a progress estimate: its search, and each fold's
// (planned_evaluations of the candidates, an upper bound).
std::size_t planned_evaluations(const PipelineTuningTask& task);

PipelineTuningOutcome run_pipeline_tuning(const PipelineTuningTask& task,
                                          const SequenceObjective& objective);

// Several classes as parallel jobs on `threads` threads (each isolated), outcomes in task order;
// in an MPI job their searches run side by side on the ranks (optim/side_by_side.hpp).
std::vector<PipelineTuningOutcome> run_pipeline_tunings(
    const std::vector<PipelineTuningTask>& tasks, const std::vector<SequenceObjective>& objectives,
    int threads);

}  // namespace motbench
