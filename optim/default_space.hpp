#pragma once
// The parameter space `motbench tune` searches when no --space file is given. Every preset
// ships one: optim/spaces/<preset>.json, and a parameter set whose detector scores in other
// units (PointRCNN logits) or that switches similarities may ship its own,
// optim/spaces/<params>/<preset>.json, used instead. Paths only name values that the resolved
// configuration of that preset (and parameter set) holds. Compiled in by
// cmake/EmbedJsonFiles.cmake, so the command works without the source tree.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/io/embedded_file.hpp"
#include "optim/space.hpp"

namespace motbench {

// The embedded files, paths relative to optim/spaces ("ab3dmot.json",
// "kitti-pointrcnn/ab3dmot.json"); generated source.
std::span<const EmbeddedFile> embedded_space_files();

// The space for `preset` with parameter set `params` (catalogue names; empty or a file path:
// the preset's own space); for a preset that extends another and ships none, the other's.
// Nothing when the preset ships none (a preset given as a file).
std::optional<ParameterSpace> default_space(const std::string& preset,
                                            const std::string& params = "");

// `space` with the threshold of AB3DMOT's offline track filter (drop a track whose mean score is
// low) as a parameter of class `cls`, in the score units of parameter set `params`
// (kitti-pointrcnn: logits, else probabilities); absent = below every score: no track dropped.
ParameterSpace with_offline_filter(const ParameterSpace& space, const std::string& cls,
                                   const std::string& params);

// The embedded space at `path` (as in embedded_space_files); InputError when absent.
ParameterSpace embedded_space(const std::string& path);

}  // namespace motbench
