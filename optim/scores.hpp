#pragma once
// Scores: the summary metrics of one configuration on a set of sequences (fractions, as
// `motbench eval` reports them), and Metric, the field a study maximises. Both come from the
// metric registry (core/eval/metric_registry.hpp): the scores are its study fields (HOTA, DetA,
// AssA, MOTA, IDF1, and sAMOTA when evaluated), in its order.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/eval/class_metrics.hpp"

namespace motbench {

// A study field, by its registry name ("HOTA", "sAMOTA").
struct Metric {
  std::string_view name;
  bool operator==(const Metric&) const = default;

  static const Metric HOTA, DetA, AssA, MOTA, IDF1, sAMOTA;
};

inline constexpr Metric Metric::HOTA{"HOTA"};
inline constexpr Metric Metric::DetA{"DetA"};
inline constexpr Metric Metric::AssA{"AssA"};
inline constexpr Metric Metric::MOTA{"MOTA"};
inline constexpr Metric Metric::IDF1{"IDF1"};
inline constexpr Metric Metric::sAMOTA{"sAMOTA"};

// Every study field, in registry order.
std::vector<Metric> all_metrics();

// What an optimiser sees at a failed evaluation: worse than any real score (MOTA may be
// negative, but not by a thousand ground-truth objects' worth per object).
inline constexpr double kFailedObjective = -1000;

struct Scores {
  // Per study field (all_metrics() order); nothing for a metric that was not evaluated.
  std::vector<std::optional<double>> values;
  // Set when the evaluation failed (an external tracker's error): there are no values.
  std::string failure;

  bool failed() const { return !failure.empty(); }
  // The value of `m`; NaN when it was not evaluated, kFailedObjective when the evaluation failed.
  double get(Metric m) const;
  bool has(Metric m) const;
  // Equal values for every field (a field beyond the end of `values` is not evaluated).
  bool operator==(const Scores& other) const;
};

// The study fields of one class's metrics.
Scores scores_of(const ClassMetrics& metrics);
// Every evaluated field's mean over `scores` (a field missing from one is missing).
Scores mean_of(const std::vector<Scores>& scores);

std::string_view metric_name(Metric m);
// The registry name of the metric holding the field ("hota" for HOTA, "samota" for sAMOTA).
std::string_view metric_family(Metric m);
// Case-insensitive; throws InputError naming `source` for an unknown metric.
Metric parse_metric(std::string_view name, const std::string& source = "--metric");
// "HOTA, DetA, AssA, MOTA, IDF1 or sAMOTA", for help texts.
std::string metric_choices();

// {"HOTA": …, "DetA": …, "AssA": …, "MOTA": …, "IDF1": …} and any other evaluated field, or
// {"failed": message}.
nlohmann::json to_json(const Scores& s);
// Inverse of to_json; throws InputError naming `file` and `where` for a missing field of an
// always-evaluated metric (an optional metric's field may be absent).
Scores scores_from_json(const nlohmann::json& j, const std::string& file, const std::string& where);

}  // namespace motbench
