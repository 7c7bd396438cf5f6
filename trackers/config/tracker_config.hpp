#pragma once
// TrackerConfig: a tracker configuration resolved from layers — a preset, then a parameter file
// per (dataset, detector), then the user's config file or a tuner's overrides — into one
// explicit pipeline per class.
//
// Every layer is a JSON object {"name", "description", "pipeline": {...}, "classes":
// {"car": {...}, ...}}; all keys optional. Layer by layer, "pipeline" is merged (RFC 7396 merge
// patch) into every class, then "classes"/<class> into that class; a class set to null is
// dropped, a new class starts from the pipelines merged so far. The resolved form is
// {"name", "description", "classes": {<class>: <full pipeline>}} — itself a valid layer, and
// what `motbench track --print-config` shows. Errors name the layer that set a value and the
// path in the resolved form ("/classes/car/life/min_hits").
//
// A first layer with a "command" defines an external tracker instead
// (trackers/external/external_tracker.hpp): later layers are merge-patched onto its definition
// (a "pipeline" is refused), and the resolved form is the definition with every field set.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/data/category.hpp"
#include "trackers/config/config_node.hpp"
#include "trackers/external/external_tracker.hpp"

namespace motbench {

struct ConfigLayer {
  std::string origin;  // a file name or "preset ab3dmot", "params kitti-pointrcnn/ab3dmot"
  nlohmann::json value;
};

class TrackerConfig : public ConfigOrigins {
 public:
  // Throws InputError (naming the layer and JSON path) for a malformed layer.
  explicit TrackerConfig(std::vector<ConfigLayer> layers);

  const nlohmann::json& resolved() const { return resolved_; }
  const std::vector<ConfigLayer>& layers() const { return layers_; }
  std::string name() const;
  // Tracked classes in the fixed order car, pedestrian, cyclist.
  std::vector<Category> classes() const;
  // The pipeline of one class; its errors name the layer and the resolved path. InputError
  // for an external tracker, which has none.
  ConfigNode class_node(Category c) const;
  // The external tracker this configuration defines, or null for built-in pipelines.
  const ExternalTracker* external() const { return external_.get(); }

  std::string origin_of(const std::string& path) const override;

 private:
  void resolve_external();

  std::vector<ConfigLayer> layers_;
  nlohmann::json resolved_;
  std::shared_ptr<const ExternalTracker> external_;
};

// A layer read from a JSON file; InputError when unreadable or not JSON.
ConfigLayer read_config_layer(const std::string& path);

// The layers of a preset (a catalogue name or a .json file), a parameter set (a catalogue name
// such as "kitti-pointrcnn", a .json file, or empty) and a user config file (or empty).
// An unknown name is an InputError listing the known ones.
std::vector<ConfigLayer> tracker_config_layers(const std::string& preset,
                                               const std::string& params = "",
                                               const std::string& config_file = "");

inline TrackerConfig load_tracker_config(const std::string& preset, const std::string& params = "",
                                         const std::string& config_file = "") {
  return TrackerConfig(tracker_config_layers(preset, params, config_file));
}

}  // namespace motbench
