#pragma once
// The JSON form of evaluation results, with TrackEval's field names and fractions, in the layout
// of the reference results (`../shared/reference/eval/README.md`): per class the combined fields,
// "curves" (the 19 per-alpha values) and "per_sequence". A ClassMetrics round-trips through it.

#include <nlohmann/json.hpp>

#include <span>
#include <string>

#include "core/eval/evaluation.hpp"

namespace motbench {

// Every field of one class's metrics that `metrics` lists (registry names; Count always): the
// summary fields (HOTA = mean over alpha, HOTA_05 = the value at alpha 0.5, MOTA, IDF1, counts,
// ...), "curves", and "sAMOTA" (samota_json.hpp) when evaluated.
nlohmann::ordered_json class_metrics_to_json(
    const ClassMetrics& metrics,
    std::span<const std::string> metric_names = default_metric_names());
// The inverse of class_metrics_to_json; throws InputError (JSON path) for a missing field.
ClassMetrics class_metrics_from_json(const nlohmann::json& j, const std::string& source = "");

// The whole result: protocol, similarity and rules used, `inputs` as given (folders, seqmap),
// warnings, "sequences" (frame counts), "classes" {CLASS: {fields, curves, per_sequence}},
// "class_averaged" and "detection_averaged".
nlohmann::ordered_json evaluation_to_json(
    const Evaluation& evaluation,
    const nlohmann::ordered_json& inputs = nlohmann::ordered_json::object(),
    std::span<const std::string> warnings = {});

}  // namespace motbench
