#include "core/eval/samota_json.hpp"

#include <cmath>

namespace motbench {

namespace {

using Json = nlohmann::ordered_json;

struct FractionField {
  const char* name;
  double SamotaValues::*member;
};

struct CountField {
  const char* name;
  long SamotaValues::*member;
};

// In the order of evaluate.py's reference output.
constexpr FractionField kFractions[] = {
    {"sMOTA", &SamotaValues::smota},   {"MOTA", &SamotaValues::mota},
    {"MOTP", &SamotaValues::motp},     {"MODA", &SamotaValues::moda},
    {"MODP", &SamotaValues::modp},     {"MOTAL", &SamotaValues::motal},
    {"recall", &SamotaValues::recall}, {"precision", &SamotaValues::precision},
    {"F1", &SamotaValues::f1},         {"FAR", &SamotaValues::far},
    {"MT", &SamotaValues::mt},         {"PT", &SamotaValues::pt},
    {"ML", &SamotaValues::ml}};

constexpr CountField kCounts[] = {{"tp", &SamotaValues::tp},
                                  {"fp", &SamotaValues::fp},
                                  {"fn", &SamotaValues::fn},
                                  {"itp", &SamotaValues::itp},
                                  {"ifn", &SamotaValues::ifn},
                                  {"id_switches", &SamotaValues::id_switches},
                                  {"fragments", &SamotaValues::fragments},
                                  {"n_gt", &SamotaValues::n_gt},
                                  {"n_igt", &SamotaValues::n_igt},
                                  {"n_tr", &SamotaValues::n_tr},
                                  {"n_itr", &SamotaValues::n_itr},
                                  {"n_gt_trajectories", &SamotaValues::n_gt_trajectories},
                                  {"n_tr_trajectories", &SamotaValues::n_tr_trajectories}};

// evaluate.py writes -inf for MOTA without ground truth; JSON has no infinity: null.
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

void add_values(Json& j, const SamotaValues& v) {
  for (const FractionField& f : kFractions) j[f.name] = number(v.*(f.member));
  for (const CountField& f : kCounts) j[f.name] = v.*(f.member);
}

}  // namespace

Json samota_values_to_json(const SamotaValues& v) {
  Json j = Json::object();
  j["threshold"] = number(v.threshold);
  j["recall_point"] = number(v.recall_point);
  add_values(j, v);
  return j;
}

Json samota_to_json(const Samota& s) {
  Json j = Json::object();
  j["sAMOTA"] = number(s.summary.samota);
  j["AMOTA"] = number(s.summary.amota);
  j["AMOTP"] = number(s.summary.amotp);
  j["threshold"] = number(s.summary.best.threshold);
  add_values(j, s.summary.best);
  Json curves = Json::array();
  for (const SamotaValues& v : s.summary.per_recall) curves.push_back(samota_values_to_json(v));
  j["curves"] = std::move(curves);
  return j;
}

}  // namespace motbench
