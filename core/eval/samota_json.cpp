#include "core/eval/samota_json.hpp"

#include <cmath>

namespace motbench {

namespace {

using Json = nlohmann::ordered_json;

// evaluate.py writes -inf for MOTA without ground truth; JSON has no infinity: null.
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

// Counts as integers, like evaluate.py's.
Json value_json(const FieldOf<SamotaValues>& f, const SamotaValues& v) {
  const double x = f.get(v);
  return f.description.kind == FieldKind::Count ? Json(static_cast<long>(x)) : number(x);
}

// The values of one threshold; `from` skips the leading fields (the best row's recall point).
void add_values(Json& j, const SamotaValues& v, std::size_t from) {
  const auto fields = samota_value_fields();
  for (std::size_t k = from; k < fields.size(); ++k)
    j[std::string(fields[k].description.name)] = value_json(fields[k], v);
}

}  // namespace

Json samota_values_to_json(const SamotaValues& v) {
  Json j = Json::object();
  add_values(j, v, 0);
  return j;
}

Json samota_to_json(const Samota& s) {
  Json j = Json::object();
  j["sAMOTA"] = number(s.summary.samota);
  j["AMOTA"] = number(s.summary.amota);
  j["AMOTP"] = number(s.summary.amotp);
  j["threshold"] = number(s.summary.best.threshold);
  add_values(j, s.summary.best, 2);
  Json curves = Json::array();
  for (const SamotaValues& v : s.summary.per_recall) curves.push_back(samota_values_to_json(v));
  j["curves"] = std::move(curves);
  return j;
}

}  // namespace motbench
