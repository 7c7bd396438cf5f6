#include "trackers/multi_class_tracker.hpp"

#include <unordered_map>

#include "core/io/input_error.hpp"

namespace motbench {

MultiClassTracker::MultiClassTracker(std::vector<ClassTracker> classes)
    : classes_(std::move(classes)), buffers_(classes_.size()) {}

void MultiClassTracker::reset() {
  for (ClassTracker& c : classes_) c.reset();
  ids_ = IdSource(1);
}

void MultiClassTracker::step(const FrameContext& context, std::span<const Detection> detections,
                             std::vector<TrackedObject>& out) {
  for (std::size_t i = 0; i < classes_.size(); ++i) {
    FrameDetections& frame = buffers_[i];
    frame.detections.clear();
    frame.low_score.clear();
    for (const Detection& d : detections)
      if (d.category == classes_[i].category()) frame.detections.push_back(d);
    classes_[i].step(context, frame, ids_, out);
  }
}

PerFrame<TrackedObject> MultiClassTracker::run(const Sequence& sequence,
                                               const std::string& source) {
  const auto it = sequence.detections.find(source);
  if (it == sequence.detections.end())
    throw InputError(sequence.name, "", "detections",
                     "sequence has no detections from source \"" + source + "\"");
  return run(sequence, it->second);
}

PerFrame<TrackedObject> MultiClassTracker::run(const Sequence& sequence,
                                               const PerFrame<Detection>& detections) {
  reset();
  const std::size_t n = sequence.num_frames();
  PerFrame<TrackedObject> out(n);
  const std::vector<Detection> none;
  for (std::size_t k = 0; k < n; ++k) {
    FrameContext context;
    context.frame_index = static_cast<int>(k);
    context.time = sequence.timestamps[k];
    context.dt = k == 0 ? 0.0 : sequence.timestamps[k] - sequence.timestamps[k - 1];
    if (sequence.calibration) context.calibration = &*sequence.calibration;
    if (sequence.ego_poses.size() == n) {
      context.ego_pose = sequence.ego_poses[k];
      if (k > 0) context.previous_ego_pose = sequence.ego_poses[k - 1];
    }
    step(context, k < detections.size() ? detections[k] : none, out[k]);
  }
  for (const ClassTracker& c : classes_)
    if (c.components().offline_filter)
      apply_offline_filter(*c.components().offline_filter, c.category(), out);
  return out;
}

bool MultiClassTracker::offline() const {
  for (const ClassTracker& c : classes_)
    if (c.components().offline_filter) return true;
  return false;
}

void apply_offline_filter(const OfflineTrackFilter& filter, Category cls,
                          PerFrame<TrackedObject>& rows) {
  struct Sum {
    double total = 0;
    int count = 0;
  };
  std::unordered_map<int, Sum> sums;
  for (const auto& frame : rows)
    for (const TrackedObject& o : frame)
      if (o.category == cls) {
        Sum& s = sums[o.track_id];
        s.total += o.score;
        ++s.count;
      }
  for (auto& frame : rows)
    std::erase_if(frame, [&](const TrackedObject& o) {
      if (o.category != cls) return false;
      const Sum& s = sums.at(o.track_id);
      return s.total / s.count < filter.min_mean_score;
    });
}

}  // namespace motbench
