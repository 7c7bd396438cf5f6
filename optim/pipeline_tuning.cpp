#include "optim/pipeline_tuning.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "core/io/input_error.hpp"
#include "optim/distributed/cluster.hpp"
#include "optim/journal.hpp"
#include "optim/parallel_runner.hpp"
#include "optim/side_by_side.hpp"
#include "optim/tracking_objective.hpp"
#include "optim/tuning.hpp"

namespace motbench {

namespace {

Scores combined(const std::vector<ClassMetrics>& per_sequence) {
  return scores_of(combine_class_metrics(per_sequence));
}

// The candidates one-se always weighs and cv compares at their own configuration: presets and
// given configurations.
bool is_reference(const PipelineCandidate& c) {
  return c.is_preset || c.is_given;
}

// Simpler first: a preset as shipped or a given configuration (nothing fitted to the training
// sequences), a preset with tuned numbers, a new combination.
int complexity(const PipelineCandidate& c, const CandidateRecord& r) {
  if (c.is_given) return 0;
  if (!c.is_preset) return 2;
  return r.best_is_default ? 0 : 1;
}

class PipelineJob {
 public:
  PipelineJob(const PipelineTuningTask& task, const SequenceObjective& objective,
              EvaluationCache& cache)
      : task_(task), objective_(objective), cache_(cache) {}

  PipelineSearchResult search(const std::string& stage, const std::vector<std::string>& train) {
    const auto evaluate = [&](const nlohmann::json& config) {
      return combined(objective_(config, train));
    };
    return run_pipeline_search(task_.candidates, task_.settings, stage, cache_, evaluate);
  }

  PipelineChoice choose(const std::string& stage, const std::vector<std::string>& train) {
    PipelineChoice c;
    c.search = search(stage, train);
    const auto& records = c.search.records;
    c.best = c.search.finalists.front();
    c.default_candidate = default_candidate(stage, train);
    c.pool = c.search.finalists;
    if (task_.selection != SelectionRule::Best)
      for (std::size_t i = 0; i < task_.candidates.size(); ++i)
        if (is_reference(task_.candidates[i]) &&
            std::find(c.pool.begin(), c.pool.end(), i) == c.pool.end())
          c.pool.push_back(i);
    std::vector<SelectionCandidate> pool;
    for (std::size_t i : c.pool)
      pool.push_back({task_.candidates[i].name, objective_(records[i].config, train),
                      complexity(task_.candidates[i], records[i])});
    c.selection = one_standard_error_choice(pool, task_.settings.study.metric, task_.bootstrap);
    // "cv" chooses within a search by one-se; pipeline_tune compares the result.
    c.chosen = task_.selection == SelectionRule::Best ? c.best : c.pool[c.selection.chosen];
    c.tuned_config = records[c.chosen].config;
    c.train_tuned = records[c.chosen].scores;
    c.train_default = own_scores(stage, c.default_candidate, train);
    return c;
  }

  std::vector<ClassMetrics> per_sequence(const nlohmann::json& config,
                                         const std::vector<std::string>& sequences) const {
    return objective_(config, sequences);
  }

  // The "cv" rule on the training split's choice `c`, given the search's pooled cross-validated
  // score: the best fixed configuration (first of equals) replaces it when it scores as well.
  CrossValidatedChoice cross_validated(PipelineChoice& c, double search_pooled) {
    const Metric metric = task_.settings.study.metric;
    CrossValidatedChoice cv;
    cv.search_pooled = search_pooled;
    std::optional<std::size_t> fixed;
    for (std::size_t i = 0; i < task_.candidates.size(); ++i) {
      if (!is_reference(task_.candidates[i])) continue;
      const double v = own_scores("train", i, task_.train).get(metric);
      if (!fixed || v > cv.fixed_train) fixed = i, cv.fixed_train = v;
    }
    if (!fixed) return cv;
    cv.fixed = *fixed;
    cv.fixed_chosen = cv.fixed_train >= search_pooled;
    if (cv.fixed_chosen) {
      c.chosen = cv.fixed;
      c.tuned_config = task_.candidates[cv.fixed].config;
      c.train_tuned = own_scores("train", cv.fixed, task_.train);
    }
    return cv;
  }

 private:
  Scores own_scores(const std::string& stage, std::size_t i,
                    const std::vector<std::string>& train) {
    const PipelineCandidate& c = task_.candidates[i];
    return cache_
        .get(stage + "/" + c.name, std::nullopt,
             [&] { return combined(objective_(c.config, train)); })
        .scores;
  }

  // The preset whose own configuration scores best on `train` (what one would pick untuned).
  std::size_t default_candidate(const std::string& stage, const std::vector<std::string>& train) {
    std::optional<std::size_t> best;
    double best_value = 0;
    for (std::size_t i = 0; i < task_.candidates.size(); ++i) {
      if (!task_.candidates[i].is_preset) continue;
      const double v = own_scores(stage, i, train).get(task_.settings.study.metric);
      if (!best || v > best_value) best = i, best_value = v;
    }
    return best.value_or(0);
  }

  const PipelineTuningTask& task_;
  const SequenceObjective& objective_;
  EvaluationCache& cache_;
};

}  // namespace

SelectionRule parse_selection_rule(const std::string& name, const std::string& source) {
  if (name == "best") return SelectionRule::Best;
  if (name == "one-se") return SelectionRule::OneStandardError;
  if (name == "cv") return SelectionRule::CrossValidated;
  throw InputError(source, "", "selection",
                   "unknown selection rule '" + name + "' (expected one-se, best or cv)");
}

std::string_view selection_rule_name(SelectionRule rule) {
  switch (rule) {
    case SelectionRule::Best:
      return "best";
    case SelectionRule::OneStandardError:
      return "one-se";
    case SelectionRule::CrossValidated:
      return "cv";
  }
  return "one-se";
}

nlohmann::json pipeline_tuning_identity(const PipelineTuningTask& task) {
  std::string candidates;
  for (const auto& c : task.candidates)
    candidates += c.name + "\n" + c.config.dump() + "\n" + c.space.to_json().dump() + "\n";
  const auto& s = task.settings;
  return {{"search", "pipeline"},
          {"class", task.cls},
          {"candidates", task.candidates.size()},
          {"candidates_fingerprint", text_fingerprint(candidates)},
          {"data", task.data},
          {"train", task.train},
          {"holdout", task.holdout},
          {"folds", task.folds},
          {"budget", s.max_evaluations},
          {"eta", s.eta},
          {"finalists", s.finalists},
          {"algorithm", s.study.algorithm},
          {"seed", s.study.seed},
          {"metric", metric_name(s.study.metric)}};
}

std::size_t planned_evaluations(const PipelineTuningTask& task) {
  const std::size_t searches = 1 + (task.folds >= 2 ? task.folds : 0);
  return searches * planned_evaluations(task.candidates.size(), task.settings);
}

namespace {

// A task's checked inputs and its journal-backed cache, opened before any of its work.
struct OpenedPipelineTuning {
  std::vector<Fold> folds;
  std::unique_ptr<Journal> journal;
  std::unique_ptr<EvaluationCache> cache;
};

OpenedPipelineTuning open_pipeline_tuning(const PipelineTuningTask& task) {
  if (task.candidates.empty())
    throw InputError("pipeline search", "", "candidates",
                     "no candidate pipeline for class " + task.cls);
  if (task.train.empty()) throw InputError("train", "", "train", "the training split is empty");
  if (!task.holdout.empty())
    check_split(task.train, task.holdout);
  else if (task.folds < 2)
    throw InputError("holdout", "", "holdout",
                     "a held-out split or k-fold cross-validation is needed");
  if (task.selection == SelectionRule::CrossValidated && task.folds < 2)
    throw InputError("folds", "", "folds",
                     "the cv selection rule compares the search's k-fold cross-validated score: "
                     "give the number of folds");
  OpenedPipelineTuning o;
  if (task.folds >= 2) o.folds = k_folds(task.train, task.folds);
  o.journal = open_journal(task.journal_path, pipeline_tuning_identity(task), task.resume);
  o.cache = std::make_unique<EvaluationCache>(o.journal.get());
  return o;
}

std::string fold_stage(std::size_t f) {
  return "fold-" + std::to_string(f + 1) + "/train";
}

// Search `p` of a task — 0 the training split's, f + 1 fold f's — on `cache`.
void run_search(const PipelineTuningTask& task, const std::vector<Fold>& folds,
                const SequenceObjective& objective, EvaluationCache& cache, std::size_t p) {
  PipelineJob job(task, objective, cache);
  if (p == 0)
    job.search("train", task.train);
  else
    job.search(fold_stage(p - 1), folds[p - 1].train);
}

// The searches of a task do not depend on each other's scores: on the ranks of a job they are
// evaluated side by side, ahead of the selections that use them.
void search_side_by_side(const PipelineTuningTask& task, const std::vector<Fold>& folds,
                         const SequenceObjective& objective, EvaluationCache& cache) {
  evaluate_side_by_side(1 + folds.size(), cache, [&](std::size_t p, EvaluationCache& copy) {
    run_search(task, folds, objective, copy, p);
  });
}

PipelineTuningOutcome pipeline_tune(const PipelineTuningTask& task,
                                    const OpenedPipelineTuning& opened,
                                    const SequenceObjective& objective,
                                    std::chrono::steady_clock::time_point started) {
  EvaluationCache& cache = *opened.cache;
  search_side_by_side(task, opened.folds, objective, cache);
  PipelineJob job(task, objective, cache);

  PipelineTuningOutcome out;
  out.cls = task.cls;
  out.selection = task.selection;
  out.settings = task.settings;
  out.data = task.data;
  out.train = task.train;
  out.holdout = task.holdout;
  out.candidates = task.candidates;
  out.rejected = task.rejected;
  out.choice = job.choose("train", task.train);
  if (task.folds >= 2) {
    std::vector<Scores> mean_default, mean_tuned;
    std::vector<ClassMetrics> pooled_default, pooled_tuned;
    const std::vector<Fold>& folds = opened.folds;
    for (std::size_t f = 0; f < folds.size(); ++f) {
      PipelineFold fold;
      fold.fold = folds[f];
      fold.choice = job.choose(fold_stage(f), folds[f].train);
      auto tuned = job.per_sequence(fold.choice.tuned_config, folds[f].holdout);
      auto untuned =
          job.per_sequence(task.candidates[fold.choice.default_candidate].config, folds[f].holdout);
      fold.holdout_tuned = combined(tuned);
      fold.holdout_default = combined(untuned);
      mean_tuned.push_back(fold.holdout_tuned);
      mean_default.push_back(fold.holdout_default);
      pooled_tuned.insert(pooled_tuned.end(), tuned.begin(), tuned.end());
      pooled_default.insert(pooled_default.end(), untuned.begin(), untuned.end());
      out.folds.push_back(std::move(fold));
    }
    out.cv_mean_default = mean_scores(mean_default);
    out.cv_mean_tuned = mean_scores(mean_tuned);
    out.cv_pooled_default = combined(pooled_default);
    out.cv_pooled_tuned = combined(pooled_tuned);
    if (task.selection == SelectionRule::CrossValidated)
      out.cv_choice =
          job.cross_validated(out.choice, out.cv_pooled_tuned->get(task.settings.study.metric));
  }
  const Metric metric = task.settings.study.metric;
  if (!task.holdout.empty()) {
    const auto tuned = job.per_sequence(out.choice.tuned_config, task.holdout);
    out.holdout_tuned = combined(tuned);
    // The default's own configuration is scored once: in the loop when it is a preset.
    const std::size_t def = out.choice.default_candidate;
    std::vector<ClassMetrics> untuned;
    std::optional<std::size_t> best_preset;
    for (std::size_t i = 0; i < task.candidates.size(); ++i) {
      if (!task.candidates[i].is_preset) continue;
      auto per_sequence = job.per_sequence(task.candidates[i].config, task.holdout);
      if (i == def) untuned = per_sequence;
      const Scores s = combined(per_sequence);
      out.presets_holdout.push_back({task.candidates[i].name, s, std::move(per_sequence)});
      if (!best_preset || s.get(metric) > out.presets_holdout[*best_preset].scores.get(metric))
        best_preset = out.presets_holdout.size() - 1;
    }
    // No preset among the candidates: the default is a combination's own configuration.
    if (!task.candidates[def].is_preset)
      untuned = job.per_sequence(task.candidates[def].config, task.holdout);
    out.holdout_default = combined(untuned);
    out.holdout_gain = paired_bootstrap(tuned, untuned, metric, task.bootstrap);
    out.best_preset_holdout = best_preset.value_or(0);
    if (best_preset)
      out.holdout_gain_over_best_preset = paired_bootstrap(
          tuned, out.presets_holdout[*best_preset].per_sequence, metric, task.bootstrap);
  }
  out.fresh_evaluations = cache.fresh_evaluations();
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace

PipelineTuningOutcome run_pipeline_tuning(const PipelineTuningTask& task,
                                          const SequenceObjective& objective) {
  const auto started = std::chrono::steady_clock::now();
  return pipeline_tune(task, open_pipeline_tuning(task), objective, started);
}

std::vector<PipelineTuningOutcome> run_pipeline_tunings(
    const std::vector<PipelineTuningTask>& tasks, const std::vector<SequenceObjective>& objectives,
    int threads) {
  if (objectives.size() != tasks.size())
    throw std::invalid_argument("run_pipeline_tunings: one objective per task");
  if (Cluster::current().size() > 1) {
    // The ranks of a job: the classes' searches side by side (each on its own ranks), then each
    // class's job in turn on every rank, from the scores gathered.
    const auto started = std::chrono::steady_clock::now();
    return run_jobs_side_by_side(
        tasks.size(), [&](std::size_t i) { return open_pipeline_tuning(tasks[i]); },
        [&](std::size_t i, const OpenedPipelineTuning& opened, EvaluationCache& copy) {
          search_side_by_side(tasks[i], opened.folds, objectives[i], copy);
          for (std::size_t p = 0; p <= opened.folds.size(); ++p)
            run_search(tasks[i], opened.folds, objectives[i], copy, p);
        },
        [&](std::size_t i, const OpenedPipelineTuning& opened) {
          return pipeline_tune(tasks[i], opened, objectives[i], started);
        });
  }
  std::vector<std::optional<PipelineTuningOutcome>> slots(tasks.size());
  run_isolated_jobs(tasks.size(), threads, [&](std::size_t i) {
    slots[i] = run_pipeline_tuning(tasks[i], objectives[i]);
  });
  std::vector<PipelineTuningOutcome> out;
  for (auto& s : slots) out.push_back(std::move(*s));
  return out;
}

}  // namespace motbench
