#include "core/eval/results_json.hpp"

#include <fmt/format.h>

#include "core/io/input_error.hpp"

namespace motbench {

namespace {

using Json = nlohmann::ordered_json;

constexpr int kAlphaHalf = 9;  // alpha = 0.5

struct CurveField {
  const char* name;
  AlphaArray Hota::*member;
};

// In the order of the reference files; OWTA's curve is extra (the state needs it).
constexpr CurveField kCurves[] = {
    {"HOTA", &Hota::hota},    {"DetA", &Hota::det_a},   {"AssA", &Hota::ass_a},
    {"LocA", &Hota::loc_a},   {"DetRe", &Hota::det_re}, {"DetPr", &Hota::det_pr},
    {"AssRe", &Hota::ass_re}, {"AssPr", &Hota::ass_pr}, {"HOTA_TP", &Hota::tp},
    {"HOTA_FN", &Hota::fn},   {"HOTA_FP", &Hota::fp},   {"OWTA", &Hota::owta}};

struct ClearField {
  const char* name;
  double Clear::*member;
  bool count;
};

constexpr ClearField kClearFields[] = {{"MOTA", &Clear::mota, false},
                                       {"MOTP", &Clear::motp, false},
                                       {"MODA", &Clear::moda, false},
                                       {"sMOTA", &Clear::smota, false},
                                       {"CLR_Re", &Clear::recall, false},
                                       {"CLR_Pr", &Clear::precision, false},
                                       {"MTR", &Clear::mtr, false},
                                       {"PTR", &Clear::ptr, false},
                                       {"MLR", &Clear::mlr, false},
                                       {"MOTAL", &Clear::motal, false},
                                       {"CLR_F1", &Clear::f1, false},
                                       {"IDSW", &Clear::idsw, true},
                                       {"CLR_TP", &Clear::tp, true},
                                       {"CLR_FN", &Clear::fn, true},
                                       {"CLR_FP", &Clear::fp, true},
                                       {"MT", &Clear::mt, true},
                                       {"PT", &Clear::pt, true},
                                       {"ML", &Clear::ml, true},
                                       {"Frag", &Clear::frag, true},
                                       {"MOTP_sum", &Clear::motp_sum, false},
                                       {"CLR_Frames", &Clear::frames, true},
                                       {"FP_per_frame", &Clear::fp_per_frame, false}};

struct IdentityField {
  const char* name;
  double Identity::*member;
  bool count;
};

constexpr IdentityField kIdentityFields[] = {
    {"IDF1", &Identity::idf1, false}, {"IDR", &Identity::idr, false},
    {"IDP", &Identity::idp, false},   {"IDTP", &Identity::idtp, true},
    {"IDFN", &Identity::idfn, true},  {"IDFP", &Identity::idfp, true}};

struct CountField {
  const char* name;
  long Count::*member;
};

constexpr CountField kCountFields[] = {{"num_gt_dets", &Count::gt_dets},
                                       {"num_tracker_dets", &Count::tracker_dets},
                                       {"num_gt_ids", &Count::gt_ids},
                                       {"num_tracker_ids", &Count::tracker_ids}};

// Counts are whole numbers held as doubles; written as integers like the reference.
Json number(double v, bool count) {
  if (count) return Json(static_cast<long long>(v));
  return Json(v);
}

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& source,
                             const std::string& path) {
  if (!j.is_object() || !j.contains(key))
    throw InputError(source, path + "/" + key, key, "missing field");
  return j.at(key);
}

double read_number(const nlohmann::json& j, const char* key, const std::string& source,
                   const std::string& path) {
  const nlohmann::json& v = member(j, key, source, path);
  if (!v.is_number()) throw InputError(source, path + "/" + key, key, "not a number");
  return v.get<double>();
}

Json sequences_json(const Evaluation& e) {
  Json out = Json::object();
  for (const SequenceMetrics& s : e.sequences) out[s.name] = s.num_frames;
  return out;
}

Json settings_json(const EvalSettings& s) {
  Json out = Json::object();
  out["protocol"] = s.protocol.name;
  out["similarity"] = std::string(similarity_name(s.similarity.kind));
  out["zero_distance"] = s.similarity.zero_distance;
  out["min_height"] = s.min_height;
  out["max_occlusion"] = s.protocol.max_occlusion;
  out["max_truncation"] =
      s.protocol.max_truncation ? Json(*s.protocol.max_truncation) : Json(nullptr);
  out["distractors"] = s.protocol.has_distractors;
  out["ignore_rule"] = s.protocol.ignore_rule == IgnoreRule::ImageRegion
                           ? "dontcare image regions (IoA > 0.5)"
                           : "dontcare boxes within 1 m (h, w, l, x, y, z)";
  return out;
}

}  // namespace

double curve_mean(const AlphaArray& v) {
  // numpy's pairwise_sum for 8 <= n <= 128: eight running sums, combined as a tree, then the rest.
  double r[8];
  for (int j = 0; j < 8; ++j) r[j] = v[j];
  constexpr int kBlocked = kNumAlphas - kNumAlphas % 8;
  for (int i = 8; i < kBlocked; i += 8)
    for (int j = 0; j < 8; ++j) r[j] += v[i + j];
  double s = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
  for (int i = kBlocked; i < kNumAlphas; ++i) s += v[i];
  return s / kNumAlphas;
}

Json class_metrics_to_json(const ClassMetrics& m) {
  Json j = Json::object();
  const Hota& h = m.hota;
  for (const CurveField& f : {kCurves[0], kCurves[1], kCurves[2], kCurves[3], kCurves[4],
                              kCurves[5], kCurves[6], kCurves[7], kCurves[11]})
    j[f.name] = curve_mean(h.*(f.member));
  for (const CurveField& f : kCurves) {
    const bool count = f.member == &Hota::tp || f.member == &Hota::fn || f.member == &Hota::fp;
    if (f.member != &Hota::owta)
      j[std::string(f.name) + "_05"] = number((h.*(f.member))[kAlphaHalf], count);
  }
  j["HOTA(0)"] = h.hota0;
  j["LocA(0)"] = h.loc_a0;
  j["HOTALocA(0)"] = h.hota_loc_a0;
  for (const ClearField& f : kClearFields) j[f.name] = number(m.clear.*(f.member), f.count);
  for (const IdentityField& f : kIdentityFields)
    j[f.name] = number(m.identity.*(f.member), f.count);
  for (const CountField& f : kCountFields) j[f.name] = m.count.*(f.member);
  Json curves = Json::object();
  for (const CurveField& f : kCurves) {
    Json values = Json::array();
    for (double v : h.*(f.member)) values.push_back(v);
    curves[f.name] = std::move(values);
  }
  j["curves"] = std::move(curves);
  return j;
}

ClassMetrics class_metrics_from_json(const nlohmann::json& j, const std::string& source) {
  ClassMetrics m;
  const nlohmann::json& curves = member(j, "curves", source, "");
  for (const CurveField& f : kCurves) {
    const nlohmann::json& values = member(curves, f.name, source, "/curves");
    if (!values.is_array() || values.size() != kNumAlphas)
      throw InputError(source, std::string("/curves/") + f.name, f.name,
                       fmt::format("expected {} numbers", kNumAlphas));
    for (int a = 0; a < kNumAlphas; ++a) {
      if (!values[a].is_number())
        throw InputError(source, fmt::format("/curves/{}/{}", f.name, a), f.name, "not a number");
      (m.hota.*(f.member))[a] = values[a].get<double>();
    }
  }
  m.hota.hota0 = read_number(j, "HOTA(0)", source, "");
  m.hota.loc_a0 = read_number(j, "LocA(0)", source, "");
  m.hota.hota_loc_a0 = read_number(j, "HOTALocA(0)", source, "");
  for (const ClearField& f : kClearFields) m.clear.*(f.member) = read_number(j, f.name, source, "");
  for (const IdentityField& f : kIdentityFields)
    m.identity.*(f.member) = read_number(j, f.name, source, "");
  for (const CountField& f : kCountFields)
    m.count.*(f.member) = static_cast<long>(read_number(j, f.name, source, ""));
  return m;
}

Json evaluation_to_json(const Evaluation& e, const Json& inputs,
                        std::span<const std::string> warnings) {
  Json out = settings_json(e.settings);
  out["inputs"] = inputs;
  out["warnings"] = Json(std::vector<std::string>(warnings.begin(), warnings.end()));
  out["sequences"] = sequences_json(e);
  Json classes = Json::object();
  for (std::size_t c = 0; c < e.settings.classes.size(); ++c) {
    Json cls = class_metrics_to_json(e.combined[c]);
    Json per_sequence = Json::object();
    for (const SequenceMetrics& s : e.sequences)
      per_sequence[s.name] = class_metrics_to_json(s.classes[c]);
    cls["per_sequence"] = std::move(per_sequence);
    classes[std::string(category_name(e.settings.classes[c]))] = std::move(cls);
  }
  out["classes"] = std::move(classes);
  out["class_averaged"] = class_metrics_to_json(e.class_averaged);
  out["detection_averaged"] = class_metrics_to_json(e.detection_averaged);
  return out;
}

}  // namespace motbench
