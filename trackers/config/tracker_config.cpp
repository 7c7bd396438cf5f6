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
    if (key == "name" || key == "description") {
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
                       "unknown key (expected name, description, pipeline, classes)");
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

std::vector<ConfigLayer> tracker_config_layers(const std::string& preset, const std::string& params,
                                               const std::string& config_file) {
  std::vector<ConfigLayer> layers;
  std::string preset_name = preset;
  if (is_file_name(preset)) {
    layers.push_back(read_config_layer(preset));
    preset_name = std::filesystem::path(preset).stem().string();
  } else {
    const auto text = preset_json(preset);
    if (!text)
      throw InputError("", "", "preset",
                       "unknown preset \"" + preset + "\" (known: " + joined(preset_names()) + ")");
    layers.push_back(parse_layer("preset " + preset, *text));
  }
  if (!params.empty()) {
    if (is_file_name(params)) {
      layers.push_back(read_config_layer(params));
    } else {
      const auto names = params_names();
      if (std::find(names.begin(), names.end(), params) == names.end())
        throw InputError("", "", "params",
                         "unknown parameter set \"" + params + "\" (known: " + joined(names) + ")");
      const auto text = params_json(params, preset_name);
      if (!text)
        throw InputError(
            "", "", "params",
            "parameter set \"" + params + "\" has no values for preset \"" + preset_name + "\"");
      layers.push_back(parse_layer("params " + params + "/" + preset_name, *text));
    }
  }
  if (!config_file.empty()) layers.push_back(read_config_layer(config_file));
  return layers;
}

}  // namespace motbench
