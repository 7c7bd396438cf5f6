#pragma once
// report.html of a `motbench tune` study, one self-contained page: per class the convergence
// (best score so far per evaluation), every parameter's values against the score (one small
// plot each), the default and tuned scores; for the pipeline search the combinations tried.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/tuning.hpp"

namespace motbench {

// convergence.svg of a study of a preset's numbers: per class the best training score so far
// against the evaluations, of the study, of its SOBOL baseline and of the defaults.
std::string convergence_svg(const std::vector<TuningOutcome>& outcomes);

// A study of a preset's numbers (`motbench tune`).
std::string tuning_report_html(const std::vector<TuningOutcome>& outcomes);

// A pipeline search, from its study.json (`motbench tune --search pipeline`): per class the
// combinations with their training scores, best first, and their search rungs.
std::string pipeline_report_html(const nlohmann::ordered_json& study);

}  // namespace motbench
