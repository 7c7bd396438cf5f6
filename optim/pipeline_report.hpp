#pragma once
// The outputs of `motbench tune --search pipeline` built from its outcomes: study.json (the
// chosen components and scores per class, with bootstrap intervals, cross-validation, the
// selection and every combination tried), tracker.json (the chosen pipelines as one complete
// tracker configuration) and summary.md.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optim/pipeline_tuning.hpp"

namespace motbench {

// Whether a tracker configuration (resolved form) uses a non-causal offline track filter.
bool uses_offline_filter(const nlohmann::json& resolved);

// {"search": "pipeline", "method", "selection", "metric", "budget", "tuned_on", "offline",
//  "classes": {<class>: {...}}, "wall_seconds"}; `tuned_on` = {"dataset", "detections",
// "sequences"}.
nlohmann::ordered_json pipeline_study_json(const std::vector<PipelineTuningOutcome>& outcomes,
                                           const nlohmann::json& tuned_on, double wall_seconds);

// One tracker configuration holding each class's chosen pipeline.
nlohmann::ordered_json pipeline_tracker_json(const std::vector<PipelineTuningOutcome>& outcomes,
                                             const std::string& description);

std::string pipeline_summary_markdown(const std::vector<PipelineTuningOutcome>& outcomes);

}  // namespace motbench
