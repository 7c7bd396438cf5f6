#pragma once
// Sequence tracking: one sequence tracked by any configuration — its built-in pipelines or its
// external tracker's command — the one entry point of `motbench track`, leaderboards and studies.

#include <optional>
#include <string>

#include "core/data/kitti_tracking_file.hpp"
#include "core/data/sequence.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench {

// The rows of every class the configuration tracks, or of class `only` (classes are tracked
// independently, so a class tracked alone gives exactly the rows it gives among the others;
// only id numbers differ). `convention` is the dataset's file convention, in which an external
// tracker reads and writes. Throws ExternalTrackerFailure when an external tracker fails.
PerFrame<TrackedObject> track_sequence(const TrackerConfig& config, const Sequence& sequence,
                                       const std::string& source, FileConvention convention,
                                       std::optional<Category> only = std::nullopt);

// Checks that the configuration can run (builds its pipelines; an external definition was
// checked when it was read), so errors surface before any work. Throws InputError.
void check_runnable(const TrackerConfig& config);

// Whether it uses whole sequences before writing a row (AB3DMOT's track-confidence filter, or
// an external tracker declared "offline").
bool is_offline(const TrackerConfig& config);

}  // namespace motbench
