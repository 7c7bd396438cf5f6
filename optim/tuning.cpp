#include "optim/tuning.hpp"

#include <fmt/format.h>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>

#include "core/io/input_error.hpp"
#include "optim/distributed/cluster.hpp"
#include "optim/journal.hpp"
#include "optim/parallel_runner.hpp"
#include "optim/side_by_side.hpp"
#include "trackers/external/external_tracker.hpp"

namespace motbench {

namespace {

// One class's job: scores go through the cache, so each (sequences, point) is evaluated once.
class Job {
 public:
  Job(const TuningTask& task, const Objective& objective, const ParameterSpace& space,
      EvaluationCache& cache)
      : task_(task),
        objective_(objective),
        space_(space),
        cache_(cache),
        defaults_(space.read(task.config)) {}

  const std::vector<double>& defaults() const { return defaults_; }

  // Scores of the defaults (no point) or of `point` on `sequences`, cached under `stage`.
  Scores score(const std::string& stage, const std::vector<std::string>& sequences,
               const std::optional<std::vector<double>>& point) {
    return cache_
        .get(stage, point,
             [&] {
               return objective_(point ? space_.apply(task_.config, *point) : task_.config,
                                 sequences);
             })
        .scores;
  }

  StudyResult study(const std::string& stage, const std::vector<std::string>& sequences,
                    const StudySettings& settings) {
    return run_study(space_, defaults_, settings, stage, cache_, [&](std::span<const double> v) {
      return objective_(space_.apply(task_.config, v), sequences);
    });
  }

  // The best point of `study`, or nothing when the defaults scored higher.
  std::optional<std::vector<double>> tuned_point(const StudyResult& study,
                                                 const Scores& default_scores) const {
    const auto& best = study.best_evaluation();
    if (default_scores.get(task_.settings.metric) > best.objective) return std::nullopt;
    return best.values;
  }

  FoldOutcome fold(std::size_t index, const Fold& f) {
    const std::string stage = "fold-" + std::to_string(index + 1);
    FoldOutcome out;
    out.fold = f;
    out.train_default = score(stage + "/train", f.train, std::nullopt);
    const StudyResult s = study(stage + "/train", f.train, task_.settings);
    out.evaluations = s.evaluations.size();
    const auto tuned = tuned_point(s, out.train_default);
    out.tuned_values = tuned ? *tuned : defaults_;
    out.train_tuned = tuned ? s.best_evaluation().scores : out.train_default;
    out.holdout_default = score(stage + "/holdout", f.holdout, std::nullopt);
    out.holdout_tuned = score(stage + "/holdout", f.holdout, tuned);
    return out;
  }

  // The study on the training split, with the held-out scores of the defaults and of the tuned
  // point. Throws ExternalTrackerFailure when the defaults fail (nothing to tune from).
  struct Main {
    Scores train_default;
    StudyResult study;
    std::optional<std::vector<double>> tuned;  // nothing: the defaults scored best
    std::optional<Scores> holdout_default, holdout_tuned;
  };
  Main main_study() {
    Main m;
    m.train_default = score("train", task_.train, std::nullopt);
    if (m.train_default.failed())
      throw ExternalTrackerFailure(
          "the configuration's own values fail on the training sequences, "
          "so there is nothing to tune from:\n" +
          m.train_default.failure);
    m.study = study("train", task_.train, task_.settings);
    m.tuned = tuned_point(m.study, m.train_default);
    if (!task_.holdout.empty()) {
      m.holdout_default = score("holdout", task_.holdout, std::nullopt);
      m.holdout_tuned = score("holdout", task_.holdout, m.tuned);
    }
    return m;
  }

  // SOBOL with the study's budget on the training split, and its best point's held-out scores.
  BaselineOutcome baseline() {
    StudySettings s = task_.settings;
    s.algorithm = "SOBOL";
    BaselineOutcome b{s.algorithm, study("train", task_.train, s), std::nullopt};
    if (!task_.holdout.empty())
      b.holdout = score("holdout", task_.holdout, b.study.best_evaluation().values);
    return b;
  }

 private:
  const TuningTask& task_;
  const Objective& objective_;
  const ParameterSpace& space_;
  EvaluationCache& cache_;
  std::vector<double> defaults_;
};

}  // namespace

Scores mean_scores(const std::vector<Scores>& scores) {
  return mean_of(scores);
}

nlohmann::json tuning_identity(const TuningTask& task) {
  return {{"preset", task.preset},
          {"class", task.cls},
          {"configuration", text_fingerprint(task.config.dump())},
          {"space", task.space.for_class(task.cls).to_json()},
          {"data", task.data},
          {"train", task.train},
          {"holdout", task.holdout},
          {"folds", task.folds}};
}

std::vector<TuningTask> class_tasks(const TuningTask& common, const std::vector<Category>& classes,
                                    const std::string& folder) {
  std::vector<TuningTask> tasks;
  for (Category c : classes) {
    TuningTask t = common;
    t.cls = std::string(category_name(c));
    t.journal_path = folder + "/journal-" + t.cls + ".jsonl";
    tasks.push_back(std::move(t));
  }
  return tasks;
}

std::size_t planned_evaluations(const TuningTask& task) {
  const std::size_t budget = task.settings.max_evaluations;
  // 4: the defaults and the tuned point on the training and held-out sequences; a fold adds
  // its study and the defaults and tuned point on its two halves (3).
  return (task.baseline ? 2 : 1) * budget + 4 + (task.folds >= 2 ? task.folds * (budget + 3) : 0);
}

ParameterSpace class_space(const ParameterSpace& space, const std::string& cls,
                           const nlohmann::json& config, const std::string& origin) {
  ParameterSpace s = space.for_class(cls);
  if (s.size() == 0)
    throw InputError(space.source(), "/parameters", "classes",
                     "no parameter of the space applies to class " + cls);
  s.validate(config, origin);
  return s;
}

namespace {

// A task's checked inputs and its journal-backed cache, opened before any of its work.
struct OpenedTuning {
  ParameterSpace space;  // the class's parameters
  std::vector<Fold> folds;
  std::unique_ptr<Journal> journal;
  std::unique_ptr<EvaluationCache> cache;
};

OpenedTuning open_tuning(const TuningTask& task) {
  OpenedTuning o;
  o.space = class_space(task.space, task.cls, task.config,
                        task.preset.empty() ? "configuration" : "preset " + task.preset);
  if (task.train.empty()) throw InputError("", "", "train", "the training split is empty");
  if (!task.holdout.empty())
    check_split(task.train, task.holdout);
  else if (task.folds < 2)
    throw InputError("", "", "holdout",
                     "a held-out split or k-fold cross-validation (folds) is needed");
  if (task.folds >= 2) o.folds = k_folds(task.train, task.folds);
  o.journal = open_journal(task.journal_path, tuning_identity(task), task.resume);
  o.cache = std::make_unique<EvaluationCache>(o.journal.get());
  return o;
}

// The job of an opened task on `cache` (the task's own, or a detached copy of it).
TuningOutcome tune(const TuningTask& task, const OpenedTuning& opened, const Objective& objective,
                   const SequenceObjective& per_sequence, EvaluationCache& cache,
                   std::chrono::steady_clock::time_point started) {
  const ParameterSpace& space = opened.space;
  const std::vector<Fold>& folds = opened.folds;
  // The training study, each fold and the SOBOL baseline do not depend on each other's scores:
  // on the ranks of a job they are evaluated side by side first.
  const std::size_t parts = 1 + folds.size() + (task.baseline ? 1 : 0);
  evaluate_side_by_side(parts, cache, [&](std::size_t p, EvaluationCache& copy) {
    Job part(task, objective, space, copy);
    if (p == 0)
      part.main_study();
    else if (p <= folds.size())
      part.fold(p - 1, folds[p - 1]);
    else
      part.baseline();
  });
  Job job(task, objective, space, cache);

  TuningOutcome out;
  out.preset = task.preset;
  out.cls = task.cls;
  out.space = space;
  out.settings = task.settings;
  out.data = task.data;
  out.train = task.train;
  out.holdout = task.holdout;
  out.default_values = job.defaults();
  Job::Main main = job.main_study();
  out.train_default = main.train_default;
  out.study = std::move(main.study);
  const auto& tuned = main.tuned;
  out.tuned_is_default = !tuned;
  out.tuned_values = tuned ? *tuned : out.default_values;
  out.tuned_config = tuned ? space.apply(task.config, *tuned) : task.config;
  out.train_tuned = tuned ? out.study.best_evaluation().scores : out.train_default;
  out.holdout_default = main.holdout_default;
  out.holdout_tuned = main.holdout_tuned;
  if (per_sequence && out.holdout_default && !out.holdout_default->failed() &&
      !out.holdout_tuned->failed())
    out.holdout_gain = paired_bootstrap(per_sequence(out.tuned_config, task.holdout),
                                        per_sequence(task.config, task.holdout),
                                        task.settings.metric, task.bootstrap);
  std::vector<Scores> cv_default, cv_tuned;
  for (std::size_t f = 0; f < folds.size(); ++f) {
    out.folds.push_back(job.fold(f, folds[f]));
    cv_default.push_back(out.folds.back().holdout_default);
    cv_tuned.push_back(out.folds.back().holdout_tuned);
  }
  if (!folds.empty()) {
    out.cv_default = mean_scores(cv_default);
    out.cv_tuned = mean_scores(cv_tuned);
  }
  if (task.baseline) out.baseline = job.baseline();
  out.fresh_evaluations = cache.fresh_evaluations();
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace

TuningOutcome run_tuning(const TuningTask& task, const Objective& objective,
                         const SequenceObjective& per_sequence) {
  const auto started = std::chrono::steady_clock::now();
  const OpenedTuning opened = open_tuning(task);
  return tune(task, opened, objective, per_sequence, *opened.cache, started);
}

std::vector<TuningOutcome> run_tunings(const std::vector<TuningTask>& tasks,
                                       const std::vector<Objective>& objectives, int threads,
                                       const std::vector<SequenceObjective>& per_sequence) {
  if (objectives.size() != tasks.size())
    throw std::invalid_argument("run_tunings: one objective per task");
  const auto sequence_objective = [&](std::size_t i) {
    return i < per_sequence.size() ? per_sequence[i] : nullptr;
  };
  if (Cluster::current().size() > 1) {
    // The ranks of a job: the classes side by side (each on its own ranks, without the
    // held-out intervals, whose per-sequence evaluations are not cached), then each class's
    // job in turn on every rank, from the scores gathered.
    const auto started = std::chrono::steady_clock::now();
    return run_jobs_side_by_side(
        tasks.size(), [&](std::size_t i) { return open_tuning(tasks[i]); },
        [&](std::size_t i, const OpenedTuning& opened, EvaluationCache& copy) {
          tune(tasks[i], opened, objectives[i], nullptr, copy, started);
        },
        [&](std::size_t i, const OpenedTuning& opened) {
          return tune(tasks[i], opened, objectives[i], sequence_objective(i), *opened.cache,
                      started);
        });
  }
  std::vector<std::optional<TuningOutcome>> slots(tasks.size());
  run_isolated_jobs(tasks.size(), threads, [&](std::size_t i) {
    slots[i] = run_tuning(tasks[i], objectives[i], sequence_objective(i));
  });
  std::vector<TuningOutcome> out;
  for (auto& s : slots) out.push_back(std::move(*s));
  return out;
}

nlohmann::json merge_tuned_configs(const nlohmann::json& base,
                                   const std::vector<TuningOutcome>& outcomes,
                                   std::vector<std::string>* conflicts) {
  nlohmann::json merged = base;
  std::map<std::string, double> written;
  for (const auto& o : outcomes) {
    for (std::size_t i = 0; i < o.space.size(); ++i) {
      const auto& path = o.space.parameters()[i].path;
      const double v = o.tuned_values[i];
      if (auto it = written.find(path); it != written.end() && it->second != v && conflicts)
        conflicts->push_back(path);
      written[path] = v;
    }
    merged = o.space.apply(std::move(merged), o.tuned_values);
  }
  return merged;
}

}  // namespace motbench
