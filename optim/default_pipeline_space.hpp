#pragma once
// The component catalogues of `motbench tune --search pipeline`, one per parameter set
// (optim/pipelines/<params>.json: bounds in that set's score units), compiled in.

#include <span>

#include "core/io/embedded_file.hpp"

namespace motbench {

// The embedded files, paths relative to optim/pipelines ("kitti-pointrcnn.json"); generated.
std::span<const EmbeddedFile> embedded_pipeline_space_files();

}  // namespace motbench
