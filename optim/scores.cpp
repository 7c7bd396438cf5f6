#include "optim/scores.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/eval/metric_registry.hpp"
#include "core/io/ascii_case.hpp"
#include "core/io/input_error.hpp"

namespace motbench {

namespace {

// The index of `m` among the study fields; throws for a name that is not one.
std::size_t index_of(Metric m) {
  const std::vector<const MetricField*> fields = study_fields();
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i]->description.name == m.name) return i;
  throw std::invalid_argument("not a study metric: " + std::string(m.name));
}

bool optional_metric(const MetricField& f) {
  const MetricEntry* e = find_metric(f.metric);
  return e && e->optional;
}

}  // namespace

std::vector<Metric> all_metrics() {
  std::vector<Metric> out;
  for (const MetricField* f : study_fields()) out.push_back(Metric{f->description.name});
  return out;
}

double Scores::get(Metric m) const {
  const std::size_t i = index_of(m);
  if (failed()) return kFailedObjective;
  if (i >= values.size() || !values[i]) return std::numeric_limits<double>::quiet_NaN();
  return *values[i];
}

bool Scores::has(Metric m) const {
  const std::size_t i = index_of(m);
  return i < values.size() && values[i].has_value();
}

bool Scores::operator==(const Scores& other) const {
  if (failure != other.failure) return false;
  const std::size_t n = std::max(values.size(), other.values.size());
  const auto at = [](const Scores& s, std::size_t i) {
    return i < s.values.size() ? s.values[i] : std::nullopt;
  };
  for (std::size_t i = 0; i < n; ++i)
    if (at(*this, i) != at(other, i)) return false;
  return true;
}

Scores scores_of(const ClassMetrics& metrics) {
  Scores s;
  for (const MetricField* f : study_fields()) s.values.push_back(f->value(metrics));
  return s;
}

Scores mean_of(const std::vector<Scores>& scores) {
  Scores m;
  if (scores.empty()) return m;
  m.values.assign(study_fields().size(), 0.0);
  for (const Scores& s : scores)
    for (std::size_t i = 0; i < m.values.size(); ++i) {
      if (!m.values[i]) continue;
      if (i < s.values.size() && s.values[i])
        *m.values[i] += *s.values[i];
      else
        m.values[i].reset();
    }
  const double n = static_cast<double>(scores.size());
  for (std::optional<double>& v : m.values)
    if (v) *v /= n;
  return m;
}

std::string_view metric_name(Metric m) {
  return m.name;
}

std::string_view metric_family(Metric m) {
  return study_fields()[index_of(m)]->metric;
}

Metric parse_metric(std::string_view name, const std::string& source) {
  for (const Metric m : all_metrics())
    if (to_lower_ascii(m.name) == to_lower_ascii(name)) return m;
  throw InputError(
      source, "", "metric",
      "unknown metric '" + std::string(name) + "' (expected " + metric_choices() + ")");
}

std::string metric_choices() {
  const std::vector<Metric> metrics = all_metrics();
  std::string out;
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    if (i > 0) out += i + 1 == metrics.size() ? " or " : ", ";
    out += metrics[i].name;
  }
  return out;
}

nlohmann::json to_json(const Scores& s) {
  if (s.failed()) return {{"failed", s.failure}};
  nlohmann::json j = nlohmann::json::object();
  const std::vector<const MetricField*> fields = study_fields();
  for (std::size_t i = 0; i < fields.size() && i < s.values.size(); ++i)
    if (s.values[i]) j[std::string(fields[i]->description.name)] = *s.values[i];
  return j;
}

Scores scores_from_json(const nlohmann::json& j, const std::string& file,
                        const std::string& where) {
  if (j.is_object() && j.contains("failed")) {
    if (!j["failed"].is_string() || j["failed"].get<std::string>().empty())
      throw InputError(file, where + "/failed", "failed", "must be the failure's message");
    Scores failed;
    failed.failure = j["failed"].get<std::string>();
    return failed;
  }
  Scores s;
  for (const MetricField* f : study_fields()) {
    const std::string key(f->description.name);
    const bool present = j.is_object() && j.contains(key) && j[key].is_number();
    if (!present && !optional_metric(*f))
      throw InputError(file, where, key, "missing or not a number");
    s.values.push_back(present ? std::optional<double>(j[key].get<double>()) : std::nullopt);
  }
  return s;
}

}  // namespace motbench
