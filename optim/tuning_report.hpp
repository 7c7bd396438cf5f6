#pragma once
// The outputs of `motbench tune` built from tuning outcomes: study.json (what was searched, how,
// on which data, and the scores of the defaults and of the tuned point on both splits),
// params.json (a complete parameter file holding the tuned values) and a Markdown summary.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/tuning.hpp"

namespace motbench {

// {"HOTA", "DetA", "AssA", "MOTA", "IDF1"} as fractions, in that order.
nlohmann::ordered_json scores_json(const Scores& s);
// {"default": scores, "tuned": scores}.
nlohmann::ordered_json pair_json(const Scores& def, const Scores& tuned);

// One class's study: preset, class, algorithm, metric, seed, budget, data, splits, space,
// evaluations, fresh_evaluations, wall_seconds, stop_reason, default_parameters,
// best_parameters, tuned_is_default, train {default, tuned}, holdout {default, tuned},
// cross_validation, baseline. Scores are {"HOTA", "DetA", "AssA", "MOTA", "IDF1"} fractions.
nlohmann::ordered_json class_study_json(const TuningOutcome& outcome);

// One outcome: its class study. Several: {"preset", "classes": {<class>: study}, "conflicts",
// "wall_seconds"}.
nlohmann::ordered_json study_json(const std::vector<TuningOutcome>& outcomes,
                                  const std::vector<std::string>& conflicts, double wall_seconds);

// A tracker configuration layer: `tuned_config` (resolved, every class) with `description`.
nlohmann::ordered_json tuned_params_json(const nlohmann::json& tuned_config,
                                         const std::string& description);

// Best objective so far after each evaluation of `study` (the convergence curve).
std::vector<double> best_so_far(const StudyResult& study);

// A short Markdown report: scores of defaults and tuned point per class and split, the tuned
// parameters, the baseline.
std::string tuning_summary_markdown(const std::vector<TuningOutcome>& outcomes);

}  // namespace motbench
