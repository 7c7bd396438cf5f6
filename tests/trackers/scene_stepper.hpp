#pragma once
// Test support for hand-made scenes: a preset with optional override layers, stepped frame by
// frame at 10 Hz, with the reported objects and live tracks of a class at hand.

#include <span>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/input_error.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench::test {

// A preset (and parameter set) with one more layer of overrides.
inline MultiClassTracker tracker_with(const std::string& preset, const nlohmann::json& overrides,
                                      const std::string& params = "") {
  auto layers = tracker_config_layers(preset, params);
  layers.push_back({"test", overrides});
  return build_tracker(TrackerConfig(std::move(layers)));
}

// Each override layer must be refused with an InputError naming its JSON path.
inline void expect_rejected(const std::string& preset,
                            const std::vector<std::pair<nlohmann::json, std::string>>& cases) {
  for (const auto& [overrides, path] : cases) {
    try {
      tracker_with(preset, overrides);
      ADD_FAILURE() << "accepted " << overrides.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

class SceneStepper {
 public:
  explicit SceneStepper(MultiClassTracker tracker) : tracker_(std::move(tracker)) {}
  // Every frame's context carries this camera (kept by reference).
  SceneStepper(MultiClassTracker tracker, const CameraCalibration& calibration)
      : tracker_(std::move(tracker)), calibration_(&calibration) {}

  // One frame; returns the objects reported in it.
  std::vector<TrackedObject> step(const std::vector<Detection>& detections = {}) {
    FrameContext context;
    context.frame_index = frame_;
    context.time = 0.1 * frame_;
    context.dt = frame_ == 0 ? 0.0 : 0.1;
    context.calibration = calibration_;
    ++frame_;
    std::vector<TrackedObject> out;
    tracker_.step(context, detections, out);
    return out;
  }

  std::span<const Track> tracks(Category category) const {
    for (const ClassTracker& c : tracker_.classes())
      if (c.category() == category) return c.tracks();
    return {};
  }

 private:
  MultiClassTracker tracker_;
  const CameraCalibration* calibration_ = nullptr;
  int frame_ = 0;
};

}  // namespace motbench::test
