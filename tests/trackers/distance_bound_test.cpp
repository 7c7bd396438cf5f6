// The physically bounded gate of the probabilistic presets (trackers/similarity/
// distance_bound.hpp): a track one frame old has a velocity variance of 10^4, so without a
// bound its Mahalanobis / log-likelihood gate takes a detection 20 m away (d = 20 / ~100 = 0.2);
// with max_distance 4 m it does not (a second track is born), with 25 m it still does.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "trackers/scene_stepper.hpp"

namespace motbench {
namespace {

Detection car_at(double x) {
  Detection d;
  d.category = Category::Car;
  d.box = Box{x, 0, 0, 4, 1.8, 1.5, 0};
  return d;
}

// Live car tracks after a car at x = 0 and one at x = 20 m in the next frame.
std::size_t tracks_after_a_20_m_jump(const std::string& preset, std::optional<double> bound) {
  nlohmann::json layer = nlohmann::json::object();
  if (bound) layer["pipeline"]["similarity"]["max_distance"] = *bound;
  test::SceneStepper scene(test::tracker_with(preset, layer));
  scene.step({car_at(0)});
  scene.step({car_at(20)});
  return scene.tracks(Category::Car).size();
}

TEST(DistanceBound, AYoungTrackTakesAFarDetectionOnlyWithoutTheBound) {
  for (const char* preset : {"ab3dmot-mh", "ab3dmot-all"}) {
    EXPECT_EQ(tracks_after_a_20_m_jump(preset, std::nullopt), 1u) << preset;
    EXPECT_EQ(tracks_after_a_20_m_jump(preset, 25.0), 1u) << preset;
    EXPECT_EQ(tracks_after_a_20_m_jump(preset, 4.0), 2u) << preset;
  }
}

TEST(DistanceBound, ANonPositiveBoundIsAConfigurationError) {
  EXPECT_THROW(
      test::tracker_with("ab3dmot-mh", {{"pipeline", {{"similarity", {{"max_distance", 0.0}}}}}}),
      std::exception);
}

}  // namespace
}  // namespace motbench
