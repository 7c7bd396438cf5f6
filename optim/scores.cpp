#include "optim/scores.hpp"

#include <algorithm>
#include <cctype>

#include "core/io/input_error.hpp"

namespace motbench {

double Scores::get(Metric m) const {
  if (failed()) return kFailedObjective;
  switch (m) {
    case Metric::HOTA:
      return hota;
    case Metric::DetA:
      return deta;
    case Metric::AssA:
      return assa;
    case Metric::MOTA:
      return mota;
    case Metric::IDF1:
      return idf1;
  }
  return hota;
}

std::string_view metric_name(Metric m) {
  switch (m) {
    case Metric::HOTA:
      return "HOTA";
    case Metric::DetA:
      return "DetA";
    case Metric::AssA:
      return "AssA";
    case Metric::MOTA:
      return "MOTA";
    case Metric::IDF1:
      return "IDF1";
  }
  return "HOTA";
}

Metric parse_metric(std::string_view name, const std::string& source) {
  auto lower = [](std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
  };
  for (Metric m : kAllMetrics)
    if (lower(metric_name(m)) == lower(name)) return m;
  throw InputError(
      source, "", "metric",
      "unknown metric '" + std::string(name) + "' (expected HOTA, DetA, AssA, MOTA or IDF1)");
}

nlohmann::json to_json(const Scores& s) {
  if (s.failed()) return {{"failed", s.failure}};
  nlohmann::json j = nlohmann::json::object();
  for (Metric m : kAllMetrics) j[std::string(metric_name(m))] = s.get(m);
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
  auto field = [&](Metric m) {
    const std::string key(metric_name(m));
    if (!j.is_object() || !j.contains(key) || !j[key].is_number())
      throw InputError(file, where, key, "missing or not a number");
    return j[key].get<double>();
  };
  return {field(Metric::HOTA), field(Metric::DetA), field(Metric::AssA),
          field(Metric::MOTA), field(Metric::IDF1), {}};
}

}  // namespace motbench
