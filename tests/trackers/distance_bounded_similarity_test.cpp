// The physical bound on a similarity's gate: beyond max_distance a pair is inadmissible whatever
// the inner similarity says, within it the inner cost is untouched; without the key no wrapper
// exists (the presets unchanged); and in a scene, a young AB3DMOT-MH track (whose Mahalanobis
// gate spans about a kilometre) no longer takes a detection 2.5 m away.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "trackers/config/config_node.hpp"
#include "trackers/prediction/motion_model_factory.hpp"
#include "trackers/scene_stepper.hpp"
#include "trackers/similarity/distance_bounded_similarity.hpp"
#include "trackers/similarity/similarity_factory.hpp"

namespace motbench {
namespace {

// Cost = 10 + t + d for every pair, admissible up to 100, gates of 50 m and 3 m.
class ConstantSimilarity : public Similarity {
 public:
  void prepare(std::span<const Track* const>, std::span<const Detection>,
               const MotionModel&) override {}
  double cost(std::size_t t, std::size_t d) const override { return 10.0 + t + d; }
  double full_cost(std::size_t t, std::size_t d) const override { return 200.0 + t + d; }
  double max_cost() const override { return 100; }
  double track_gate(std::size_t) const override { return 50; }
  double detection_gate(std::size_t) const override { return 3; }
};

// Any motion model: the constant similarity and the bound never read it.
const MotionModel& some_motion() {
  static const nlohmann::json config{{"type", "constant_velocity"}};
  static const std::unique_ptr<MotionModel> motion =
      make_motion_model(ConfigNode(config, "prediction"));
  return *motion;
}

Track track_at(double x, double y) {
  Track t;
  t.box.x = x;
  t.box.y = y;
  return t;
}

Detection detection_at(double x, double y) {
  Detection d;
  d.box.x = x;
  d.box.y = y;
  return d;
}

TEST(DistanceBoundedSimilarity, InadmissibleBeyondTheBoundAndUnchangedWithin) {
  DistanceBoundedSimilarity s(std::make_unique<ConstantSimilarity>(), 2.0);
  const Track a = track_at(0, 0), b = track_at(10, 10);
  const std::vector<const Track*> tracks{&a, &b};
  // Distances from a: 1.9 (3-4-5 scaled: 1.14, 1.52), 2.5, exactly 2.
  const std::vector<Detection> detections{detection_at(1.14, 1.52), detection_at(0, 2.5),
                                          detection_at(2, 0)};
  s.prepare(tracks, detections, some_motion());
  EXPECT_EQ(s.cost(0, 0), 10.0);
  EXPECT_EQ(s.cost(0, 1), kInfiniteCost);
  EXPECT_EQ(s.cost(0, 2), 12.0);  // on the bound: admissible
  EXPECT_EQ(s.cost(1, 0), kInfiniteCost);
  // full_cost: the inner one, but beyond the bound never admissible.
  EXPECT_EQ(s.full_cost(0, 0), 200.0);
  EXPECT_EQ(s.full_cost(0, 1), 201.0);  // inner already above max_cost
  EXPECT_EQ(s.max_cost(), 100.0);
  EXPECT_EQ(s.track_gate(0), 2.0);
  EXPECT_EQ(s.detection_gate(1), 3.0);
}

TEST(DistanceBoundedSimilarity, FullCostBeyondTheBoundIsJustAboveTheThreshold) {
  // An inner full cost below max_cost becomes the next double above it beyond the bound.
  class Cheap : public ConstantSimilarity {
    double full_cost(std::size_t, std::size_t) const override { return 5; }
  };
  DistanceBoundedSimilarity s(std::make_unique<Cheap>(), 1.0);
  const Track a = track_at(0, 0);
  const std::vector<const Track*> tracks{&a};
  const std::vector<Detection> detections{detection_at(0.5, 0), detection_at(3, 0)};
  s.prepare(tracks, detections, some_motion());
  EXPECT_EQ(s.full_cost(0, 0), 5.0);
  EXPECT_EQ(s.full_cost(0, 1), std::nextafter(100.0, kInfiniteCost));
}

TEST(DistanceBoundedSimilarity, OnlyAFiniteBoundWraps) {
  const nlohmann::json with_bound{{"type", "iou_3d"}, {"max_distance", 4}},
      no_bound{{"type", "iou_3d"}}, negative_bound{{"type", "iou_3d"}, {"max_distance", -1}};
  const ConfigNode with(with_bound, "similarity"), without(no_bound, "similarity");
  EXPECT_EQ(max_distance_of(with), 4.0);
  EXPECT_EQ(max_distance_of(without), std::numeric_limits<double>::infinity());
  auto inner = std::make_unique<ConstantSimilarity>();
  const Similarity* raw = inner.get();
  EXPECT_EQ(bound_by_distance(std::move(inner), max_distance_of(without)).get(), raw);
  EXPECT_NE(dynamic_cast<DistanceBoundedSimilarity*>(
                bound_by_distance(std::make_unique<ConstantSimilarity>(), 4.0).get()),
            nullptr);
  const ConfigNode negative(negative_bound, "similarity");
  EXPECT_THROW(max_distance_of(negative), std::exception);
}

// Two frames of one car: born at x = 10, then detected at x = 12.5 (or 11.5).
std::size_t car_tracks_after_a_jump(double jump, const nlohmann::json& similarity) {
  test::SceneStepper scene(
      test::tracker_with("ab3dmot-mh", nlohmann::json{{"pipeline", {{"similarity", similarity}}}}));
  Detection d = detection_at(10, 0);
  d.category = Category::Car;
  d.box.l = 4.2, d.box.w = 1.8, d.box.h = 1.6;
  d.score = 5;
  scene.step({d});
  d.box.x += jump;
  scene.step({d});
  return scene.tracks(Category::Car).size();
}

TEST(DistanceBoundedSimilarity, AYoungMahalanobisTrackNoLongerTakesAFarDetection) {
  const nlohmann::json unbounded{{"type", "mahalanobis"}, {"threshold", 11}};
  nlohmann::json bounded = unbounded;
  bounded["max_distance"] = 2.0;
  EXPECT_EQ(car_tracks_after_a_jump(2.5, unbounded), 1u);  // the gate spans ~1 km: matched
  EXPECT_EQ(car_tracks_after_a_jump(2.5, bounded), 2u);    // unmatched: a second track is born
  EXPECT_EQ(car_tracks_after_a_jump(1.5, bounded), 1u);
}

}  // namespace
}  // namespace motbench
