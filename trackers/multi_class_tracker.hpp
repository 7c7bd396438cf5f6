#pragma once
// MultiClassTracker: one ClassTracker per tracked class, each with its own configuration,
// sharing one id counter so that ids are unique across classes; runs whole sequences (and
// applies the classes' offline track filters to them).

#include <span>
#include <string>
#include <vector>

#include "core/data/sequence.hpp"
#include "trackers/class_tracker.hpp"
#include "trackers/id_source.hpp"

namespace motbench {

class MultiClassTracker {
 public:
  explicit MultiClassTracker(std::vector<ClassTracker> classes);

  // One frame: detections of classes without a tracker are ignored. Appends to `out`, class by
  // class in the configured order.
  void step(const FrameContext& context, std::span<const Detection> detections,
            std::vector<TrackedObject>& out);
  // Forgets all tracks and restarts ids at 1.
  void reset();

  // Tracks a whole sequence from the detections of `source` (resets first); frame k of the
  // result holds the objects reported in frame k. Throws InputError if `source` is absent.
  PerFrame<TrackedObject> run(const Sequence& sequence, const std::string& source);
  PerFrame<TrackedObject> run(const Sequence& sequence, const PerFrame<Detection>& detections);

  std::span<const ClassTracker> classes() const { return classes_; }
  // Whether a class applies an offline track filter (its output depends on later frames).
  bool offline() const;

 private:
  std::vector<ClassTracker> classes_;
  IdSource ids_;
  std::vector<FrameDetections> buffers_;  // one per class
};

// Drops every row of class `cls` whose track's rows (in `rows`) have a mean score below the
// filter's threshold, as AB3DMOT's track-confidence post-processing does to a results file.
void apply_offline_filter(const OfflineTrackFilter& filter, Category cls,
                          PerFrame<TrackedObject>& rows);

}  // namespace motbench
