#pragma once
// Scores: the summary metrics of one configuration on a set of sequences (fractions, as
// `motbench eval` reports them), and Metric, the field a study maximises.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace motbench {

enum class Metric { HOTA, DetA, AssA, MOTA, IDF1 };

inline constexpr Metric kAllMetrics[] = {Metric::HOTA, Metric::DetA, Metric::AssA, Metric::MOTA,
                                         Metric::IDF1};

// What an optimiser sees at a failed evaluation: worse than any real score (MOTA may be
// negative, but not by a thousand ground-truth objects' worth per object).
inline constexpr double kFailedObjective = -1000;

struct Scores {
  double hota = 0, deta = 0, assa = 0, mota = 0, idf1 = 0;
  // Set when the evaluation failed (an external tracker's error): the numbers mean nothing.
  std::string failure;

  bool failed() const { return !failure.empty(); }
  // The metric's value; kFailedObjective for a failed evaluation.
  double get(Metric m) const;
  bool operator==(const Scores&) const = default;
};

// "HOTA", "DetA", "AssA", "MOTA", "IDF1".
std::string_view metric_name(Metric m);
// Case-insensitive; throws InputError naming `source` for an unknown metric.
Metric parse_metric(std::string_view name, const std::string& source = "--metric");

// {"HOTA": …, "DetA": …, "AssA": …, "MOTA": …, "IDF1": …}, or {"failed": message}.
nlohmann::json to_json(const Scores& s);
// Inverse of to_json; throws InputError naming `file` and `where` for a missing field.
Scores scores_from_json(const nlohmann::json& j, const std::string& file, const std::string& where);

}  // namespace motbench
