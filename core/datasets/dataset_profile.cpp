#include "core/datasets/dataset_profile.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/data/labels_as_detections.hpp"
#include "core/eval/protocol.hpp"
#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"

namespace motbench {

namespace {

SourceProfile source_of(std::string name, SensorKind sensor, ScoreUnits units) {
  return SourceProfile{std::move(name), sensor, units, parameter_set_for(units)};
}

SourceProfile labels_source() {
  return source_of("labels", SensorKind::Label, ScoreUnits::Probabilities);
}

// The detectors a folder without dataset.json was known by before profiles existed: those of
// the built-in datasets, whatever folder holds them.
std::optional<SourceProfile> known_detector(const std::string& name) {
  for (const DatasetProfile& p : {kitti_profile(), vod_profile(), synthetic_profile()})
    for (const SourceProfile& s : p.sources)
      if (s.name == name) return s;
  return std::nullopt;
}

EvaluationProfile evaluation(SimilarityKind similarity, std::optional<double> min_height = {},
                             std::vector<std::string> extra_metrics = {}) {
  return EvaluationProfile{similarity, std::nullopt, min_height, std::move(extra_metrics)};
}

SourceProfile declared_source(const std::string& file, const std::string& name,
                              const nlohmann::json& j) {
  const std::string at = "/sources/" + name;
  if (!j.is_object())
    throw InputError(file, at, name, "expected {\"score_units\", \"sensor\", \"params\"}");
  for (const auto& [key, value] : j.items())
    if (key != "score_units" && key != "sensor" && key != "params" && key != "simulates")
      throw InputError(file, at, key, "unknown key (score_units, sensor, params, simulates)");
  const auto text = [&](const char* key) -> std::optional<std::string> {
    const auto it = j.find(key);
    if (it == j.end()) return std::nullopt;
    if (!it->is_string()) throw InputError(file, at + "/" + key, key, "must be a string");
    return it->get<std::string>();
  };
  const std::optional<std::string> units_name = text("score_units");
  if (!units_name)
    throw InputError(file, at, "score_units",
                     "missing: the units of the source's scores (probabilities or logits)");
  const auto units = parse_score_units(*units_name);
  if (!units)
    throw InputError(file, at + "/score_units", "score_units",
                     fmt::format("'{}' is not probabilities or logits", *units_name));
  SensorKind sensor = SensorKind::Other;
  if (const auto sensor_name = text("sensor")) {
    const auto kind = parse_sensor_kind(*sensor_name);
    if (!kind)
      throw InputError(file, at + "/sensor", "sensor",
                       fmt::format("'{}' is not label, lidar or radar", *sensor_name));
    sensor = *kind;
  }
  SourceProfile s = source_of(name, sensor, *units);
  if (const auto params = text("params")) s.params = *params;
  if (const auto it = j.find("simulates"); it != j.end()) {
    const auto field = [&](const char* key) {
      const auto f = it->is_object() ? it->find(key) : it->end();
      if (f == it->end() || !f->is_string() || f->get<std::string>().empty())
        throw InputError(file, at + "/simulates", key,
                         "expected {\"dataset\": NAME, \"detections\": SOURCE}");
      return f->get<std::string>();
    };
    s.simulates = sim::FittedOn{field("dataset"), field("detections")};
  }
  return s;
}

// A source of a folder with dataset.json: as declared there, else labels or unknown units.
SourceProfile declared_or_unknown(const DatasetProfile& folder,
                                  const std::vector<SourceProfile>& declared,
                                  const std::string& name) {
  for (const SourceProfile& s : declared)
    if (s.name == name) return s;
  return folder.source(name);
}

}  // namespace

std::string parameter_set_for(ScoreUnits units) {
  switch (units) {
    case ScoreUnits::Probabilities:
      return "vod-smurf";
    case ScoreUnits::Logits:
      return "kitti-pointrcnn";
    case ScoreUnits::Unknown:
      break;
  }
  return "";
}

std::string_view sensor_kind_name(SensorKind kind) {
  switch (kind) {
    case SensorKind::Label:
      return "label";
    case SensorKind::Lidar:
      return "lidar";
    case SensorKind::Radar:
      return "radar";
    case SensorKind::Other:
      break;
  }
  return "other";
}

std::optional<SensorKind> parse_sensor_kind(std::string_view name) {
  for (const SensorKind kind : {SensorKind::Label, SensorKind::Lidar, SensorKind::Radar})
    if (sensor_kind_name(kind) == name) return kind;
  return std::nullopt;
}

std::string EvaluationProfile::label() const {
  return std::string(similarity_name(similarity));
}

SourceProfile DatasetProfile::source(const std::string& name) const {
  for (const SourceProfile& s : sources)
    if (s.name == name) return s;
  if (is_labels_source(name)) {
    SourceProfile labels = labels_source();
    labels.name = name;
    return labels;
  }
  return SourceProfile{name, SensorKind::Other, ScoreUnits::Unknown, ""};
}

// KITTI's official 2D-box protocol, and 3D IoU without the image-height rule with AB3DMOT's
// metrics beside (its evaluate.py defaults: 3D IoU 0.25).
DatasetProfile kitti_profile() {
  return DatasetProfile{
      "kitti",
      FileConvention::KittiCamera,
      type_mapping(FileConvention::KittiCamera),
      {labels_source(), source_of("pointrcnn", SensorKind::Lidar, ScoreUnits::Logits)},
      {evaluation(SimilarityKind::ImageIou), evaluation(SimilarityKind::Iou3d, -1, {"samota"})},
      {}};
}

DatasetProfile vod_profile() {
  return DatasetProfile{
      "vod",
      FileConvention::VodRadar,
      type_mapping(FileConvention::VodRadar),
      {labels_source(), source_of("smurf", SensorKind::Radar, ScoreUnits::Probabilities)},
      {evaluation(SimilarityKind::CenterDistance)},
      {}};
}

// The synthetic sensors' scores lie in [0, 1] (core/sim/sensor_model.cpp).
DatasetProfile synthetic_profile() {
  return DatasetProfile{
      "vod",
      FileConvention::KittiCamera,
      type_mapping(FileConvention::KittiCamera),
      {labels_source(), source_of("lidar", SensorKind::Lidar, ScoreUnits::Probabilities),
       source_of("radar", SensorKind::Radar, ScoreUnits::Probabilities)},
      {evaluation(SimilarityKind::Iou3d), evaluation(SimilarityKind::CenterDistance)},
      {}};
}

std::vector<SourceProfile> read_folder_profile_file(const std::string& path) {
  const nlohmann::json j = parse_json_document(path, read_text_file(path));
  if (!j.is_object()) throw InputError(path, "", "", "must be a JSON object {\"sources\": {...}}");
  for (const auto& [key, value] : j.items())
    if (key != "sources") throw InputError(path, "", key, "unknown key (sources)");
  const auto sources = j.find("sources");
  if (sources == j.end() || !sources->is_object())
    throw InputError(path, "", "sources", "missing, or not an object of sources by name");
  std::vector<SourceProfile> out;
  for (const auto& [name, value] : sources->items())
    out.push_back(declared_source(path, name, value));
  return out;
}

std::string folder_profile_json(std::span<const SourceProfile> sources) {
  nlohmann::ordered_json j{{"sources", nlohmann::ordered_json::object()}};
  for (const SourceProfile& s : sources) {
    nlohmann::ordered_json& entry = j["sources"][s.name];
    entry["score_units"] = score_units_name(s.units);
    if (s.sensor != SensorKind::Other) entry["sensor"] = sensor_kind_name(s.sensor);
    if (s.params != parameter_set_for(s.units)) entry["params"] = s.params;
    if (s.simulates)
      entry["simulates"] = {{"dataset", s.simulates->dataset},
                            {"detections", s.simulates->detections}};
  }
  return j.dump(2) + "\n";
}

SourceProfile simulated_source(const std::string& name, const sim::SensorModel& model) {
  const bool doppler = model.car.doppler || model.pedestrian.doppler || model.cyclist.doppler;
  SensorKind kind = doppler ? SensorKind::Radar : SensorKind::Other;
  if (name == "perfect") kind = SensorKind::Label;
  if (const auto preset = parse_sensor_kind(name)) kind = *preset;
  SourceProfile s = source_of(name, kind, sim::score_units_of(model));
  s.simulates = model.fitted_on;
  return s;
}

DatasetProfile folder_profile(const std::string& folder, const std::string& protocol,
                              FileConvention convention, const std::vector<std::string>& available,
                              const std::optional<std::vector<SourceProfile>>& declared) {
  DatasetProfile p{protocol, convention, type_mapping(convention), {}, {}, {}};
  // The protocol's own similarity, zero distance and height rule.
  const std::optional<Protocol> rules = find_protocol(protocol);
  if (!rules) throw InputError(folder, "", "protocol", "unknown protocol '" + protocol + "'");
  p.evaluations.push_back(evaluation(rules->default_similarity.kind));
  if (declared)
    for (const SourceProfile& s : *declared)
      if (std::find(available.begin(), available.end(), s.name) == available.end())
        throw InputError(folder + "/dataset.json", "/sources/" + s.name, s.name,
                         fmt::format("the folder has no detections of that name (it has: {})",
                                     fmt::join(available, ", ")));
  std::vector<std::string> unknown;
  for (const std::string& name : available) {
    p.sources.push_back(declared ? declared_or_unknown(p, *declared, name)
                                 : known_detector(name).value_or(p.source(name)));
    if (p.sources.back().units == ScoreUnits::Unknown) unknown.push_back(name);
  }
  if (!unknown.empty())
    p.notes.push_back(fmt::format(
        "{}: the score units of {} are not declared{}, so presets run on them with their own "
        "thresholds (no parameter set); declare them in {}/dataset.json (\"sources\": {{\"{}\": "
        "{{\"score_units\": \"probabilities\"}}}})",
        folder, fmt::join(unknown, ", "), declared ? "" : " (the folder has no dataset.json)",
        folder, unknown.front()));
  return p;
}

}  // namespace motbench
