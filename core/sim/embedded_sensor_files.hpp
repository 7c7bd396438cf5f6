#pragma once
// The sensor presets, core/sim/sensors/*.json, embedded at build time (generated source; read
// through sensor_model_preset in core/sim/sensor_model.hpp).

#include <span>

#include "core/io/embedded_file.hpp"

namespace motbench {

// Paths relative to core/sim/sensors, e.g. "radar.json".
std::span<const EmbeddedFile> embedded_sensor_files();

}  // namespace motbench
