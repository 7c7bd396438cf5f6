#include "trackers/config/tracker_config.hpp"

#include <algorithm>
#include <filesystem>

#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"
#include "trackers/config/preset_catalog.hpp"

namespace motbench {

namespace {

using nlohmann::json;

void check_layer(const ConfigLayer& layer) {
  const json& v = layer.value;
  if (!v.is_object())
    throw InputError(layer.origin, "/", "", "a tracker configuration must be a JSON object");
  for (const auto& [key, value] : v.items()) {
    if (key == "name" || key == "description" || key == "extends") {
      if (!value.is_string()) throw InputError(layer.origin, "/" + key, key, "must be a string");
    } else if (key == "pipeline") {
      if (!value.is_object())
        throw InputError(layer.origin, "/pipeline", key, "must be a JSON object");
    } else if (key == "classes") {
      if (!value.is_object())
        throw InputError(layer.origin, "/classes", key, "must be a JSON object");
      for (const auto& [cls, patch] : value.items()) {
        const auto c = parse_tracked_category(cls);
        if (!c || category_name(*c) != cls)
          throw InputError(layer.origin, "/classes/" + cls, cls,
                           "unknown class (expected car, pedestrian or cyclist)");
        if (!patch.is_object() && !patch.is_null())
          throw InputError(layer.origin, "/classes/" + cls, cls, "must be a JSON object or null");
      }
    } else {
      throw InputError(layer.origin, "/" + key, key,
                       "unknown key (expected name, description, extends, pipeline, classes)");
    }
  }
}

bool is_file_name(const std::string& s) {
  return s.find('/') != std::string::npos || s.ends_with(".json");
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

ConfigLayer parse_layer(const std::string& origin, std::string_view text) {
  return ConfigLayer{origin, parse_json_document(origin, text)};
}

}  // namespace

TrackerConfig::TrackerConfig(std::vector<ConfigLayer> layers) : layers_(std::move(layers)) {
  if (!layers_.empty() && ExternalTracker::defines(layers_.front().value)) {
    resolve_external();
    return;
  }
  json base = json::object();
  json classes = json::object();
  resolved_ = json::object();
  for (const ConfigLayer& layer : layers_) {
    check_layer(layer);
    const json& v = layer.value;
    for (const char* key : {"name", "description"})
      if (v.contains(key)) resolved_[key] = v[key];
    if (v.contains("pipeline")) {
      base.merge_patch(v["pipeline"]);
      for (auto& [cls, pipeline] : classes.items()) pipeline.merge_patch(v["pipeline"]);
    }
    if (v.contains("classes")) {
      for (const auto& [cls, patch] : v["classes"].items()) {
        if (patch.is_null()) {
          classes.erase(cls);
          continue;
        }
        if (!classes.contains(cls)) classes[cls] = base;
        classes[cls].merge_patch(patch);
      }
    }
  }
  if (!resolved_.contains("name")) resolved_["name"] = "custom";
  if (!resolved_.contains("description")) resolved_["description"] = "";
  resolved_["classes"] = classes;
  if (classes.empty())
    throw InputError(layers_.empty() ? "" : layers_.front().origin, "/classes", "classes",
                     "the configuration tracks no class");
}

void TrackerConfig::resolve_external() {
  json definition = json::object();
  for (const ConfigLayer& layer : layers_) {
    if (!layer.value.is_object())
      throw InputError(layer.origin, "/", "", "a tracker configuration must be a JSON object");
    if (layer.value.contains("pipeline"))
      throw InputError(
          layer.origin, "/pipeline", "pipeline",
          "an external tracker (" + layers_.front().origin + ") takes no built-in pipeline");
    definition.merge_patch(layer.value);
  }
  external_ = std::make_shared<const ExternalTracker>(
      ExternalTracker::parse(definition, layers_.front().origin));
  resolved_ = external_->to_json();
}

std::string TrackerConfig::name() const {
  return resolved_.at("name").get<std::string>();
}

std::vector<Category> TrackerConfig::classes() const {
  if (external_) return external_->classes;
  std::vector<Category> out;
  for (Category c : kTrackedCategories)
    if (resolved_["classes"].contains(std::string(category_name(c)))) out.push_back(c);
  return out;
}

ConfigNode TrackerConfig::class_node(Category c) const {
  if (external_)
    throw InputError(origin_of("/command"), "/command", "command",
                     "external tracker " + external_->name + " has no built-in pipeline");
  const std::string name(category_name(c));
  return ConfigNode(resolved_.at("classes").at(name), "/classes/" + name, this);
}

std::string TrackerConfig::origin_of(const std::string& path) const {
  // "/classes/car/life/min_hits" may come from a layer's classes/car or from its pipeline.
  const std::string prefix = "/classes/";
  for (std::string p = path; !p.empty(); p = p.substr(0, p.rfind('/'))) {
    std::string pipeline_path;
    if (p.starts_with(prefix)) {
      const auto slash = p.find('/', prefix.size());
      if (slash != std::string::npos) pipeline_path = "/pipeline" + p.substr(slash);
    }
    for (auto it = layers_.rbegin(); it != layers_.rend(); ++it) {
      const auto has = [&](const std::string& q) {
        try {
          return !q.empty() && it->value.contains(json::json_pointer(q));
        } catch (const json::exception&) {
          return false;
        }
      };
      if (has(p) || has(pipeline_path)) return it->origin;
    }
  }
  return layers_.empty() ? std::string() : layers_.back().origin;
}

ConfigLayer read_config_layer(const std::string& path) {
  return parse_layer(path, read_text_file(path));
}

namespace {

InputError unknown_preset(const std::string& preset) {
  return InputError("", "", "preset",
                    "unknown preset \"" + preset + "\" (known: " + joined(preset_names()) + ")");
}

ConfigLayer catalogue_preset_layer(const std::string& preset) {
  const auto text = preset_json(preset);
  if (!text) throw unknown_preset(preset);
  return parse_layer("preset " + preset, *text);
}

// The parameter set's values for a catalogue preset, when it has some: one more layer.
bool push_params_layer(const std::string& set, const std::string& preset,
                       std::vector<ConfigLayer>& layers) {
  const auto text = set.empty() ? std::nullopt : params_json(set, preset);
  if (text) layers.push_back(parse_layer("params " + set + "/" + preset, *text));
  return text.has_value();
}

// A preset's layers: first, when it "extends" a catalogue preset, that preset's lineage from its
// root (each with the parameter set's values for it), then its own, then the parameter set's
// values for it. Returns how many parameter-set layers were added.
int push_preset_layers(const ConfigLayer& layer, const std::string& name, const std::string& set,
                       std::vector<ConfigLayer>& layers) {
  int found = 0;
  if (layer.value.is_object() && layer.value.contains("extends") &&
      layer.value["extends"].is_string()) {
    const std::string base = layer.value["extends"].get<std::string>();
    std::vector<std::string> lineage = preset_lineage(base);
    if (lineage.empty()) throw unknown_preset(base);
    if (std::find(lineage.begin(), lineage.end(), name) != lineage.end())
      throw InputError(layer.origin, "/extends", "extends",
                       "presets that extend each other in a cycle");
    for (auto it = lineage.rbegin(); it != lineage.rend(); ++it) {
      layers.push_back(catalogue_preset_layer(*it));
      found += push_params_layer(set, *it, layers);
    }
  }
  layers.push_back(layer);
  return found + push_params_layer(set, name, layers);
}

}  // namespace

std::vector<ConfigLayer> tracker_config_layers(const std::string& preset, const std::string& params,
                                               const std::string& config_file) {
  std::vector<ConfigLayer> layers;
  const bool preset_file = is_file_name(preset);
  const std::string preset_name =
      preset_file ? std::filesystem::path(preset).stem().string() : preset;
  const ConfigLayer own = preset_file ? read_config_layer(preset) : catalogue_preset_layer(preset);
  std::string set;
  if (!params.empty() && !is_file_name(params)) {
    const auto names = params_names();
    if (std::find(names.begin(), names.end(), params) == names.end())
      throw InputError("", "", "params",
                       "unknown parameter set \"" + params + "\" (known: " + joined(names) + ")");
    set = params;
  }
  if (push_preset_layers(own, preset_name, set, layers) == 0 && !set.empty())
    throw InputError(
        "", "", "params",
        "parameter set \"" + params + "\" has no values for preset \"" + preset_name + "\"");
  if (!params.empty() && set.empty()) layers.push_back(read_config_layer(params));
  if (!config_file.empty()) layers.push_back(read_config_layer(config_file));
  return layers;
}

}  // namespace motbench
