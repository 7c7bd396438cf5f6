#include "trackers/sequence_tracking.hpp"

#include <algorithm>

#include "core/io/input_error.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {

namespace {

bool tracks_class(const TrackerConfig& config, Category cls) {
  const auto classes = config.classes();
  return std::find(classes.begin(), classes.end(), cls) != classes.end();
}

}  // namespace

PerFrame<TrackedObject> track_sequence(const TrackerConfig& config, const Sequence& sequence,
                                       const std::string& source, FileConvention convention,
                                       std::optional<Category> only) {
  if (only && !tracks_class(config, *only)) return PerFrame<TrackedObject>(sequence.num_frames());
  if (const ExternalTracker* external = config.external())
    return run_external_tracker(*external, sequence, source, only, convention);
  try {
    if (!only) return build_tracker(config).run(sequence, source);
    std::vector<ClassTracker> one;
    one.emplace_back(*only, build_pipeline(config.class_node(*only)));
    return MultiClassTracker(std::move(one)).run(sequence, source);
  } catch (const InputError& e) {
    // What a sequence lacks (a calibration, say) is found while tracking it: name it.
    if (!e.file().empty()) throw;
    throw InputError("sequence " + sequence.name, e.where(), e.field(), e.message());
  }
}

void check_runnable(const TrackerConfig& config) {
  if (!config.external()) build_tracker(config);
}

bool is_offline(const TrackerConfig& config) {
  if (const ExternalTracker* external = config.external()) return external->offline;
  return build_tracker(config).offline();
}

}  // namespace motbench
