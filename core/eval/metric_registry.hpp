#pragma once
// The metric registry: every metric of ClassMetrics, in output order, each with the field table
// its own file declares (core/eval/metric_field.hpp). A new metric is its file and one line in
// metric_registry.cpp; the JSON output, table columns, study scores, `tune --metric` choices and
// help texts read these entries.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/eval/class_metrics.hpp"
#include "core/eval/metric_field.hpp"

namespace motbench {

// A metric's summary field, read from (and, for a stored field, written to) a ClassMetrics.
struct MetricField {
  FieldDescription description;
  std::string_view metric;  // the name of its metric
  // Nothing when its metric was not evaluated (an optional metric not asked for).
  std::function<std::optional<double>(const ClassMetrics&)> value;
  std::function<void(ClassMetrics&, double)> set;  // empty for a derived field
};

struct MetricEntry {
  std::string_view name;         // as --metrics spells it: "hota", "clear", "samota"
  std::string_view description;  // one line
  bool optional = false;         // evaluated only when EvalSettings::metrics lists it
  bool selectable = true;        // false: always reported (TrackEval's Count)
  std::vector<MetricField> fields;
};

std::span<const MetricEntry> metric_registry();
// By name (any case); nullptr for an unknown name.
const MetricEntry* find_metric(std::string_view name);
// A field of a metric by the field's name (exact); nullptr when there is none.
const MetricField* find_metric_field(std::string_view metric, std::string_view field);
// The fields a study reports and may maximise, in registry order (HOTA, DetA, AssA, MOTA, IDF1,
// sAMOTA).
const std::vector<const MetricField*>& study_fields();
// The selectable metrics' names, "hota, clear, identity or samota", for help texts and errors.
std::string selectable_metric_names(std::string_view last_separator = " or ");
// Whether the settings report a metric that is not optional (TrackEval's HOTA, CLEAR, Identity:
// they and Count are then evaluated).
bool reports_trackeval_metric(const EvalSettings& settings);
// Parses a comma-separated --metrics list; throws InputError naming `source` for an unknown or
// repeated name, or an empty list.
std::vector<std::string> parse_metric_list(std::string_view list, const std::string& source);

}  // namespace motbench
