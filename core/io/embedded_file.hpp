#pragma once
// EmbeddedFile: a JSON file compiled into a library at build time (cmake/EmbedJsonFiles.cmake),
// so that commands work from a build without the source tree.

#include <string_view>

namespace motbench {

struct EmbeddedFile {
  std::string_view path;  // relative to the embedded folder, e.g. "presets/ab3dmot.json"
  std::string_view content;
};

}  // namespace motbench
