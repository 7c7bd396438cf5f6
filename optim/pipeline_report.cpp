#include "optim/pipeline_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "optim/tuning_report.hpp"

namespace motbench {

namespace {

using Json = nlohmann::ordered_json;

Json components_json(const PipelineCandidate& c) {
  Json j = Json::object();
  for (const auto& [stage, option] : c.components) j[stage] = option;
  return j;
}

const nlohmann::json& class_pipeline(const PipelineTuningOutcome& o, const nlohmann::json& cfg) {
  return cfg.at("classes").at(o.cls);
}

// Candidates by training score, best first (ties: candidate order).
std::vector<std::size_t> by_score(const PipelineSearchResult& search) {
  std::vector<std::size_t> order(search.records.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return search.records[a].objective > search.records[b].objective;
  });
  return order;
}

Json choice_json(const PipelineTuningOutcome& o, const PipelineChoice& c) {
  Json j;
  const auto& chosen = o.candidates[c.chosen];
  j["candidate"] = chosen.name;
  j["components"] = components_json(chosen);
  j["best_on_train"] = o.candidates[c.best].name;
  j["default"] = o.candidates[c.default_candidate].name;
  j["pipeline"] = class_pipeline(o, c.tuned_config);
  Json pool = Json::array();
  for (std::size_t k = 0; k < c.pool.size(); ++k)
    pool.push_back({{"candidate", o.candidates[c.pool[k]].name},
                    {"train", c.selection.scores.at(k)},
                    {"standard_error", c.selection.standard_errors.at(k)}});
  j["selection"] = {{"rule", selection_rule_name(o.selection)},
                    {"pool", pool},
                    {"best", o.candidates[c.pool[c.selection.best]].name}};
  Json rungs = Json::array();
  for (const auto& r : c.search.rungs)
    rungs.push_back({{"budget_per_candidate", r.budget}, {"candidates", r.candidates}});
  j["rungs"] = rungs;
  j["evaluations"] = c.search.evaluations;
  return j;
}

Json combinations_json(const PipelineTuningOutcome& o) {
  Json list = Json::array();
  const auto& search = o.choice.search;
  for (std::size_t i : by_score(search)) {
    const auto& r = search.records[i];
    list.push_back({{"candidate", o.candidates[i].name},
                    {"components", components_json(o.candidates[i])},
                    {"train", scores_json(r.scores)},
                    {"evaluations", r.evaluations},
                    {"rung", r.rung}});
  }
  return list;
}

Json class_json(const PipelineTuningOutcome& o) {
  Json j = choice_json(o, o.choice);
  if (o.cv_choice)
    j["selection"]["cross_validated"] = {
        {"search_pooled", o.cv_choice->search_pooled},
        {"best_fixed", o.candidates[o.cv_choice->fixed].name},
        {"best_fixed_train", o.cv_choice->fixed_train},
        {"chosen", o.cv_choice->fixed_chosen ? "fixed" : "search"}};
  j["offline"] = uses_offline_filter(o.choice.tuned_config);
  j["train"] = pair_json(o.choice.train_default, o.choice.train_tuned);
  if (o.holdout_tuned) {
    Json h = pair_json(*o.holdout_default, *o.holdout_tuned);
    h["gain"] = to_json(*o.holdout_gain);
    Json presets = Json::object();
    for (const auto& p : o.presets_holdout) presets[p.name] = scores_json(p.scores);
    h["presets"] = presets;
    if (o.holdout_gain_over_best_preset) {
      h["gain_over_best_preset"] = to_json(*o.holdout_gain_over_best_preset);
      h["gain_over_best_preset"]["preset"] = o.presets_holdout[o.best_preset_holdout].name;
    }
    j["holdout"] = h;
  }
  if (!o.folds.empty()) {
    Json folds = Json::array();
    for (const auto& f : o.folds) {
      Json fj = choice_json(o, f.choice);
      fj.erase("rungs");
      fj.erase("pipeline");
      fj["train_sequences"] = f.fold.train;
      fj["holdout_sequences"] = f.fold.holdout;
      fj["holdout"] = pair_json(f.holdout_default, f.holdout_tuned);
      folds.push_back(std::move(fj));
    }
    j["cross_validation"] = {{"folds", folds},
                             {"mean", pair_json(*o.cv_mean_default, *o.cv_mean_tuned)},
                             {"pooled", pair_json(*o.cv_pooled_default, *o.cv_pooled_tuned)}};
  }
  j["combinations"] = combinations_json(o);
  Json rejected = Json::array();
  for (const auto& r : o.rejected)
    rejected.push_back({{"candidate", r.name}, {"reason", r.reason}});
  j["rejected"] = rejected;
  j["fresh_evaluations"] = o.fresh_evaluations;
  j["wall_seconds"] = o.wall_seconds;
  return j;
}

std::string percent(double v) {
  return fmt::format("{:.2f}", 100 * v);
}

std::string interval_text(const BootstrapInterval& ci) {
  return fmt::format("{:+.2f} [{:+.2f}, {:+.2f}]", 100 * ci.estimate, 100 * ci.lower,
                     100 * ci.upper);
}

}  // namespace

bool uses_offline_filter(const nlohmann::json& resolved) {
  if (!resolved.contains("classes")) return false;
  for (const auto& [cls, pipeline] : resolved["classes"].items())
    if (pipeline.is_object() && pipeline.contains("offline_filter") &&
        !pipeline["offline_filter"].is_null())
      return true;
  return false;
}

Json pipeline_study_json(const std::vector<PipelineTuningOutcome>& outcomes,
                         const nlohmann::json& tuned_on, double wall_seconds) {
  Json j;
  j["search"] = "pipeline";
  j["method"] =
      "successive halving over candidate pipelines (one Hyperband bracket, Li et al. 2018), "
      "each candidate's numbers searched by its own study";
  if (!outcomes.empty()) {
    const auto& s = outcomes.front().settings;
    j["selection"] = selection_rule_name(outcomes.front().selection);
    j["metric"] = metric_name(s.study.metric);
    j["algorithm"] = s.study.algorithm;
    j["seed"] = s.study.seed;
    j["budget"] = {{"evaluations", s.max_evaluations}, {"eta", s.eta}, {"finalists", s.finalists}};
    j["data"] = outcomes.front().data;
    j["splits"] = {{"train", outcomes.front().train},
                   {"holdout", outcomes.front().holdout},
                   {"folds", outcomes.front().folds.size()}};
  }
  bool offline = false;
  for (const auto& o : outcomes) offline = offline || uses_offline_filter(o.choice.tuned_config);
  j["tuned_on"] = tuned_on;
  j["offline"] = offline;
  Json classes = Json::object();
  for (const auto& o : outcomes) classes[o.cls] = class_json(o);
  j["classes"] = classes;
  j["wall_seconds"] = wall_seconds;
  return j;
}

Json pipeline_tracker_json(const std::vector<PipelineTuningOutcome>& outcomes,
                           const std::string& description) {
  Json classes = Json::object();
  for (const auto& o : outcomes) classes[o.cls] = class_pipeline(o, o.choice.tuned_config);
  return {{"name", "pipeline-search"}, {"description", description}, {"classes", classes}};
}

std::string pipeline_summary_markdown(const std::vector<PipelineTuningOutcome>& outcomes) {
  std::string md = "# Pipeline search\n\n";
  if (outcomes.empty()) return md;
  const Metric m = outcomes.front().settings.study.metric;
  const std::string name(metric_name(m));
  md += fmt::format(
      "{} (%) per class. Default: the preset whose own configuration scores best on the training "
      "sequences. Intervals: paired bootstrap over the held-out sequences, 95 %.\n\n",
      name);
  md += fmt::format(
      "| class | chosen pipeline | default | train default | train tuned | "
      "holdout default | holdout tuned | tuned - default | tuned - best preset |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  bool offline = false;
  for (const auto& o : outcomes) {
    const auto& c = o.choice;
    const bool filtered = uses_offline_filter(c.tuned_config);
    offline = offline || filtered;
    md += fmt::format(
        "| {} | {}{} | {} | {} | {} | {} | {} | {} | {} |\n", o.cls, o.candidates[c.chosen].name,
        filtered ? " (offline)" : "", o.candidates[c.default_candidate].name,
        percent(c.train_default.get(m)), percent(c.train_tuned.get(m)),
        o.holdout_default ? percent(o.holdout_default->get(m)) : "-",
        o.holdout_tuned ? percent(o.holdout_tuned->get(m)) : "-",
        o.holdout_gain ? interval_text(*o.holdout_gain) : "-",
        o.holdout_gain_over_best_preset ? interval_text(*o.holdout_gain_over_best_preset) : "-");
  }
  if (offline)
    md +=
        "\n(offline): the pipeline drops whole tracks by their mean score (AB3DMOT's "
        "track-confidence filter), which needs the tracks' later frames — not comparable with "
        "online results.\n";
  for (const auto& o : outcomes) {
    if (!o.cv_mean_tuned) continue;
    md += fmt::format(
        "\n{}: {}-fold cross-validation of the whole search, {} default -> tuned: mean of folds "
        "{} -> {}, pooled {} -> {}\n",
        o.cls, o.folds.size(), name, percent(o.cv_mean_default->get(m)),
        percent(o.cv_mean_tuned->get(m)), percent(o.cv_pooled_default->get(m)),
        percent(o.cv_pooled_tuned->get(m)));
    if (o.cv_choice)
      md += fmt::format(
          "{}: cv rule: the search's pooled cross-validated {} {} against the best fixed "
          "configuration {} on the training sequences {}: chose {}\n",
          o.cls, name, percent(o.cv_choice->search_pooled), o.candidates[o.cv_choice->fixed].name,
          percent(o.cv_choice->fixed_train),
          o.cv_choice->fixed_chosen ? o.candidates[o.cv_choice->fixed].name : "the search's pick");
  }
  for (const auto& o : outcomes) {
    const auto& search = o.choice.search;
    md += fmt::format("\n## {}: {} combinations tried ({} rejected), {} evaluations\n\n", o.cls,
                      o.candidates.size(), o.rejected.size(), search.evaluations);
    md += "| candidate | train " + name + " | evaluations | rung reached |\n|---|---|---|---|\n";
    for (std::size_t i : by_score(search))
      md += fmt::format("| {} | {} | {} | {} |\n", o.candidates[i].name,
                        percent(search.records[i].objective), search.records[i].evaluations,
                        search.records[i].rung);
  }
  return md;
}

}  // namespace motbench
