#pragma once
// Tuning: one class's whole tuning job — scores of the defaults, a study on the training
// sequences, held-out scores of the defaults and the tuned point, optionally k-fold
// cross-validation and the SOBOL baseline at the same budget — journaled and resumable.
// Several classes run as parallel studies.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/data/category.hpp"
#include "optim/objective.hpp"
#include "optim/paired_bootstrap.hpp"
#include "optim/space.hpp"
#include "optim/study.hpp"
#include "optim/validation.hpp"

namespace motbench {

struct TuningTask {
  std::string preset;     // the preset the configuration comes from (recorded only)
  std::string cls;        // lower-case class name: the space's parameters for it are tuned
  nlohmann::json config;  // the complete tracker configuration holding the defaults
  ParameterSpace space;   // the full space; only the parameters that apply to `cls` are used
  std::vector<std::string> train, holdout;  // holdout may be empty when folds >= 2
  std::size_t folds = 0;                    // >= 2: k-fold cross-validation over `train` as well
  StudySettings settings;
  bool baseline = true;         // also run SOBOL with the same budget, for comparison
  nlohmann::json data;          // what the objective evaluates (dataset, detections, protocol)
  std::string journal_path;     // empty: no journal
  bool resume = false;          // continue the journal at journal_path
  BootstrapSettings bootstrap;  // of the held-out interval
};

struct FoldOutcome {
  Fold fold;
  std::vector<double> tuned_values;
  Scores train_default, train_tuned, holdout_default, holdout_tuned;
  std::size_t evaluations = 0;
};

struct BaselineOutcome {
  std::string algorithm;
  StudyResult study;
  std::optional<Scores> holdout;  // of its best point
};

struct TuningOutcome {
  std::string preset, cls;
  ParameterSpace space;  // the class's parameters, paths resolved
  StudySettings settings;
  nlohmann::json data;
  std::vector<std::string> train, holdout;
  StudyResult study;
  std::vector<double> default_values, tuned_values;
  // No evaluated point beat the unmodified configuration on the training sequences, so the
  // defaults are kept as the tuned configuration.
  bool tuned_is_default = false;
  nlohmann::json tuned_config;
  Scores train_default, train_tuned;
  std::optional<Scores> holdout_default, holdout_tuned;
  // Paired bootstrap over the held-out sequences of tuned - default (when per-sequence metrics
  // were available).
  std::optional<BootstrapInterval> holdout_gain;
  std::vector<FoldOutcome> folds;
  std::optional<Scores> cv_default, cv_tuned;  // means over the folds' held-out scores
  std::optional<BaselineOutcome> baseline;
  std::size_t fresh_evaluations = 0;  // evaluated in this session, not found in the journal
  double wall_seconds = 0;
};

// What the scores of a task depend on; a journal is only resumed by a task with the same.
nlohmann::json tuning_identity(const TuningTask& task);

// One task per class of `classes`: `common` with the class set and its journal at
// <folder>/journal-<class>.jsonl, so that the classes of one study share its folder.
std::vector<TuningTask> class_tasks(const TuningTask& common, const std::vector<Category>& classes,
                                    const std::string& folder);

// About how many fresh evaluations `task` makes, for a progress estimate: its study and
// baseline at the budget, the defaults and the tuned point on both splits, each fold's study.
std::size_t planned_evaluations(const TuningTask& task);

// The space's parameters for class `cls`, checked against `config` (every path present, of the
// right type); InputError naming `origin` when none applies to the class or one does not fit.
ParameterSpace class_space(const ParameterSpace& space, const std::string& cls,
                           const nlohmann::json& config, const std::string& origin);

// Validates the space against the configuration (class_space), then runs the job. Throws InputError
// for a bad space, split or journal.
// `per_sequence`, when given, scores the held-out split per sequence for the interval.
TuningOutcome run_tuning(const TuningTask& task, const Objective& objective,
                         const SequenceObjective& per_sequence = nullptr);

// The tasks as parallel studies (oneTBB) on `threads` threads (0: all cores), each isolated so
// that its nested parallel work never runs another study's; outcomes in task order, identical
// to running them one by one. In an MPI job the classes run side by side on the ranks
// (optim/side_by_side.hpp).
std::vector<TuningOutcome> run_tunings(const std::vector<TuningTask>& tasks,
                                       const std::vector<Objective>& objectives, int threads,
                                       const std::vector<SequenceObjective>& per_sequence = {});

// The base configuration with every outcome's tuned values written into it. A path tuned by
// two outcomes to different values is listed in `conflicts` (the later outcome wins).
nlohmann::json merge_tuned_configs(const nlohmann::json& base,
                                   const std::vector<TuningOutcome>& outcomes,
                                   std::vector<std::string>* conflicts);

Scores mean_scores(const std::vector<Scores>& scores);

}  // namespace motbench
