#pragma once
// The presets (trackers/presets/<name>.json) and parameter sets
// (trackers/params/<set>/<preset>.json) compiled into the library, so that every command works
// from a fresh build without the source tree.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace motbench {

std::vector<std::string> preset_names();
std::vector<std::string> params_names();
// The JSON text of a preset, or of a parameter set's own values for a preset.
std::optional<std::string_view> preset_json(std::string_view preset);
std::optional<std::string_view> params_json(std::string_view params, std::string_view preset);
// The preset a catalogue preset extends ("extends": its base's configuration with its own on
// top), or nullopt.
std::optional<std::string> extended_preset(std::string_view preset);
// The catalogue preset and the presets it extends, itself first (a chain that runs in a cycle
// ends where it would repeat). Empty for an unknown preset.
std::vector<std::string> preset_lineage(std::string_view preset);
// Whether the parameter set holds values for the preset or for a preset it extends.
bool has_params(std::string_view params, std::string_view preset);

}  // namespace motbench
