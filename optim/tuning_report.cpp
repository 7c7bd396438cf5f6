#include "optim/tuning_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace motbench {

namespace {

using Json = nlohmann::ordered_json;

// {name: value}, integers as JSON integers.
Json parameters_json(const ParameterSpace& space, const std::vector<double>& values) {
  Json j = Json::object();
  for (std::size_t i = 0; i < space.size(); ++i) {
    const Parameter& p = space.parameters()[i];
    if (p.type == ParameterType::Integer)
      j[p.name] = static_cast<long long>(std::llround(values[i]));
    else
      j[p.name] = values[i];
  }
  return j;
}

}  // namespace

Json scores_json(const Scores& s) {
  Json j;
  for (Metric m : all_metrics())
    if (s.has(m)) j[std::string(metric_name(m))] = s.get(m);
  return j;
}

Json pair_json(const Scores& def, const Scores& tuned) {
  return {{"default", scores_json(def)}, {"tuned", scores_json(tuned)}};
}

std::vector<double> best_so_far(const StudyResult& study) {
  std::vector<double> out;
  for (const StudyEvaluation& e : study.evaluations)
    out.push_back(out.empty() ? e.objective : std::max(out.back(), e.objective));
  return out;
}

Json class_study_json(const TuningOutcome& o) {
  const StudySettings& s = o.settings;
  Json j;
  j["preset"] = o.preset;
  j["class"] = o.cls;
  j["algorithm"] = s.algorithm;
  if (s.algorithm == "GN_MLSL_LDS") j["local_algorithm"] = s.local_algorithm;
  j["metric"] = metric_name(s.metric);
  j["seed"] = s.seed;
  j["budget"] = {
      {"evaluations", s.max_evaluations}, {"seconds", s.max_seconds}, {"restarts", s.restarts}};
  j["data"] = o.data;
  j["splits"] = {{"train", o.train}, {"holdout", o.holdout}, {"folds", o.folds.size()}};
  j["space"] = o.space.to_json();
  j["evaluations"] = o.study.evaluations.size();
  j["failed_evaluations"] = o.study.failures();
  j["fresh_evaluations"] = o.fresh_evaluations;
  j["optimiser_calls"] = o.study.calls;
  j["runs"] = o.study.runs;
  j["stop_reason"] = o.study.stop_reason;
  j["evaluation_seconds"] = o.study.evaluation_seconds;
  j["wall_seconds"] = o.wall_seconds;
  j["default_parameters"] = parameters_json(o.space, o.default_values);
  j["best_parameters"] = parameters_json(o.space, o.tuned_values);
  j["tuned_is_default"] = o.tuned_is_default;
  j["train"] = pair_json(o.train_default, o.train_tuned);
  if (o.holdout_default && o.holdout_tuned) {
    j["holdout"] = pair_json(*o.holdout_default, *o.holdout_tuned);
    if (o.holdout_gain) j["holdout"]["gain"] = to_json(*o.holdout_gain);
  }
  if (!o.folds.empty()) {
    Json folds = Json::array();
    for (const FoldOutcome& f : o.folds)
      folds.push_back({{"train", f.fold.train},
                       {"holdout", f.fold.holdout},
                       {"evaluations", f.evaluations},
                       {"best_parameters", parameters_json(o.space, f.tuned_values)},
                       {"train_scores", pair_json(f.train_default, f.train_tuned)},
                       {"holdout_scores", pair_json(f.holdout_default, f.holdout_tuned)}});
    j["cross_validation"] = {{"folds", std::move(folds)},
                             {"holdout", pair_json(*o.cv_default, *o.cv_tuned)}};
  }
  if (o.baseline) {
    const auto& b = *o.baseline;
    Json bj;
    bj["algorithm"] = b.algorithm;
    bj["evaluations"] = b.study.evaluations.size();
    bj["best_parameters"] = parameters_json(o.space, b.study.best_evaluation().values);
    bj["train"] = scores_json(b.study.best_evaluation().scores);
    if (b.holdout) bj["holdout"] = scores_json(*b.holdout);
    j["baseline"] = std::move(bj);
  }
  return j;
}

Json study_json(const std::vector<TuningOutcome>& outcomes,
                const std::vector<std::string>& conflicts, double wall_seconds) {
  if (outcomes.size() == 1) return class_study_json(outcomes.front());
  Json j;
  j["preset"] = outcomes.empty() ? "" : outcomes.front().preset;
  Json classes = Json::object();
  for (const auto& o : outcomes) classes[o.cls] = class_study_json(o);
  j["classes"] = std::move(classes);
  j["conflicts"] = conflicts;
  j["wall_seconds"] = wall_seconds;
  return j;
}

Json tuned_params_json(const nlohmann::json& tuned_config, const std::string& description) {
  Json j = Json::parse(tuned_config.dump());
  j["description"] = description;
  return j;
}

std::string tuning_summary_markdown(const std::vector<TuningOutcome>& outcomes) {
  std::string md = "# Tuning summary\n\n";
  if (outcomes.empty()) return md;
  const TuningOutcome& first = outcomes.front();
  md += fmt::format(
      "Preset `{}`, algorithm {} ({} evaluations at most, {} restarts, seed {}), "
      "maximising {}. Data: `{}`.\n\n",
      first.preset, first.settings.algorithm, first.settings.max_evaluations,
      first.settings.restarts, first.settings.seed, metric_name(first.settings.metric),
      first.data.dump());
  // The maximised metric's default, tuned and gain, then every other evaluated study field.
  const Metric chosen = first.settings.metric;
  std::vector<Metric> others;
  for (const Metric m : all_metrics())
    if (m != chosen && first.train_tuned.has(m)) others.push_back(m);
  md += fmt::format("| class | split | {0} default | {0} tuned | gain |", metric_name(chosen));
  for (const Metric m : others) md += fmt::format(" {} tuned |", metric_name(m));
  md += "\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < others.size(); ++i) md += "---|";
  md += "\n";
  const auto row = [&](const std::string& cls, const std::string& split, const Scores& d,
                       const Scores& t) {
    md += fmt::format("| {} | {} | {:.4f} | {:.4f} | {:+.4f} |", cls, split, d.get(chosen),
                      t.get(chosen), t.get(chosen) - d.get(chosen));
    for (const Metric m : others) md += fmt::format(" {:.4f} |", t.get(m));
    md += "\n";
  };
  for (const auto& o : outcomes) {
    row(o.cls, "train", o.train_default, o.train_tuned);
    if (o.holdout_default) row(o.cls, "holdout", *o.holdout_default, *o.holdout_tuned);
    if (o.cv_default) row(o.cls, "cross-validation", *o.cv_default, *o.cv_tuned);
  }
  for (const auto& o : outcomes)
    if (o.holdout_gain)
      md += fmt::format(
          "\n{}: held-out {} gain {:+.4f}, 95 % paired bootstrap interval over the {} held-out "
          "sequences [{:+.4f}, {:+.4f}]\n",
          o.cls, metric_name(o.settings.metric), o.holdout_gain->estimate,
          o.holdout_gain->sequences, o.holdout_gain->lower, o.holdout_gain->upper);
  md += "\n## Tuned parameters\n\n| class | parameter | default | tuned |\n|---|---|---|---|\n";
  for (const auto& o : outcomes)
    for (std::size_t i = 0; i < o.space.size(); ++i)
      md += fmt::format("| {} | {} | {:.6g} | {:.6g} |\n", o.cls, o.space.parameters()[i].name,
                        o.default_values[i], o.tuned_values[i]);
  md +=
      "\n## Evaluations\n\n| class | evaluations | failed | new this run | stop | wall s | "
      "baseline best train | baseline holdout |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& o : outcomes) {
    std::string base_train = "-", base_holdout = "-";
    if (o.baseline) {
      base_train = fmt::format("{:.4f} ({})", o.baseline->study.best_evaluation().objective,
                               o.baseline->algorithm);
      if (o.baseline->holdout)
        base_holdout = fmt::format("{:.4f}", o.baseline->holdout->get(o.settings.metric));
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {:.1f} | {} | {} |\n", o.cls,
                      o.study.evaluations.size(), o.study.failures(), o.fresh_evaluations,
                      o.study.stop_reason, o.wall_seconds, base_train, base_holdout);
  }
  for (const auto& o : outcomes)
    if (o.tuned_is_default)
      md += fmt::format(
          "\n{}: no evaluated point beat the defaults on the training split; they "
          "are kept.\n",
          o.cls);
  return md;
}

}  // namespace motbench
