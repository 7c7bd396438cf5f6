#include "core/eval/results_json.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/eval/metric_registry.hpp"
#include "core/eval/samota_json.hpp"
#include "core/io/input_error.hpp"

namespace motbench {

namespace {

using Json = nlohmann::ordered_json;

// Counts are whole numbers held as doubles; written as integers like the reference.
Json number(double v, FieldKind kind) {
  if (kind == FieldKind::Count) return Json(static_cast<long long>(v));
  return Json(v);
}

bool listed(std::string_view name, std::span<const std::string> metrics) {
  return std::find(metrics.begin(), metrics.end(), name) != metrics.end();
}

// A listed metric; TrackEval's Count with any other TrackEval metric.
bool written(const MetricEntry& e, std::span<const std::string> metrics) {
  if (e.selectable) return listed(e.name, metrics);
  return std::any_of(metrics.begin(), metrics.end(), [](const std::string& m) {
    const MetricEntry* other = find_metric(m);
    return other && !other->optional;
  });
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
  if (s.metrics != default_metric_names()) out["metrics"] = s.metrics;
  if (s.reports("samota"))
    out["samota"] = {{"dim", s.samota.dimension == SamotaDimension::ThreeD ? "3d" : "2d"},
                     {"min_overlap", s.samota.min_overlap},
                     {"max_truncation", s.samota.max_truncation},
                     {"max_occlusion", s.samota.max_occlusion},
                     {"min_height", s.samota.min_height}};
  return out;
}

}  // namespace

Json class_metrics_to_json(const ClassMetrics& m, std::span<const std::string> metrics) {
  // TrackEval's metrics flat, in the layout of its output, then the HOTA curves, then the
  // optional metrics each in its own object.
  Json j = Json::object();
  for (const MetricEntry& e : metric_registry()) {
    if (e.optional || !written(e, metrics)) continue;
    for (const MetricField& f : e.fields)
      j[std::string(f.description.name)] = number(*f.value(m), f.description.kind);
  }
  if (written(*find_metric("hota"), metrics)) {
    Json curves = Json::object();
    for (const HotaCurve& f : hota_curves()) {
      Json values = Json::array();
      for (double v : m.hota.*(f.member)) values.push_back(v);
      curves[f.name] = std::move(values);
    }
    j["curves"] = std::move(curves);
  }
  if (written(*find_metric("samota"), metrics) && m.samota) j["sAMOTA"] = samota_to_json(*m.samota);
  return j;
}

ClassMetrics class_metrics_from_json(const nlohmann::json& j, const std::string& source) {
  ClassMetrics m;
  const nlohmann::json& curves = member(j, "curves", source, "");
  for (const HotaCurve& f : hota_curves()) {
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
  for (const MetricEntry& e : metric_registry()) {
    if (e.optional) continue;
    for (const MetricField& f : e.fields)
      if (f.set) {
        const std::string name(f.description.name);
        f.set(m, read_number(j, name.c_str(), source, ""));
      }
  }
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
    Json cls = class_metrics_to_json(e.combined[c], e.settings.metrics);
    Json per_sequence = Json::object();
    for (const SequenceMetrics& s : e.sequences) {
      // A sequence's sAMOTA is kept unevaluated (keep_samota): evaluate.py on it alone.
      ClassMetrics m = s.classes[c];
      if (m.samota) m.samota = combine_samota(std::span(&*m.samota, 1));
      per_sequence[s.name] = class_metrics_to_json(m, e.settings.metrics);
    }
    cls["per_sequence"] = std::move(per_sequence);
    classes[std::string(category_name(e.settings.classes[c]))] = std::move(cls);
  }
  out["classes"] = std::move(classes);
  out["class_averaged"] = class_metrics_to_json(e.class_averaged, e.settings.metrics);
  out["detection_averaged"] = class_metrics_to_json(e.detection_averaged, e.settings.metrics);
  return out;
}

}  // namespace motbench
