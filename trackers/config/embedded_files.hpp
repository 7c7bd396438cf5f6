#pragma once
// The JSON files of trackers/presets and trackers/params, embedded at build time by
// cmake/EmbedJsonFiles.cmake (generated source).

#include <span>

#include "core/io/embedded_file.hpp"

namespace motbench {

// Paths relative to trackers/, e.g. "presets/ab3dmot.json".
std::span<const EmbeddedFile> embedded_catalog_files();

}  // namespace motbench
