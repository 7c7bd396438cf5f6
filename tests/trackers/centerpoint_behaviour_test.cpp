// CenterPoint's defining behaviour on small hand-made scenes, through the centerpoint preset
// built by the normal factory (greedy on BEV distance after moving each detection back by its
// velocity x dt; car 4 m, pedestrian 1 m; max_age 3; coasted tracks not reported): coasting by
// velocity, the empty-frame rule, and each velocity source (the detection's own, zero, the
// track's finite difference, radar Doppler) doing what it says on objects too fast for the
// distance threshold without it.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "trackers/scene_stepper.hpp"

namespace motbench {
namespace {

Detection object(Category c, double x, double y, std::optional<std::array<double, 2>> v = {}) {
  Detection d;
  d.category = c;
  d.box =
      c == Category::Car ? Box{x, y, 0.8, 4.0, 1.8, 1.6, 0.0} : Box{x, y, 0.9, 0.6, 0.6, 1.8, 0};
  d.score = 1;
  d.velocity = v;
  return d;
}

// A car at 50 m/s along x (5 m per frame, more than the 4 m threshold), with its velocity.
Detection fast_car(int frame) {
  return object(Category::Car, 10.0 + 5 * frame, 0, std::array<double, 2>{50, 0});
}
// A parked car, so that no frame is without car detections (the empty-frame rule is per class).
Detection parked_car() {
  return object(Category::Car, 30, 20);
}

// Ids reported on the road y = 0 (the fast car's; the parked car is at y = 20).
std::set<int> ids_on_the_road(const std::vector<TrackedObject>& objects) {
  std::set<int> ids;
  for (const TrackedObject& o : objects)
    if (std::abs(o.box.y) < 5) ids.insert(o.track_id);
  return ids;
}

// Ids the fast car was reported under over `frames` frames (-1 for a frame it was not).
std::vector<int> fast_car_ids(test::SceneStepper& scene, int frames, int missed_frame = -1) {
  std::vector<int> ids;
  for (int f = 0; f < frames; ++f) {
    std::vector<Detection> dets = {parked_car()};
    if (f != missed_frame) dets.push_back(fast_car(f));
    const auto out = scene.step(dets);
    const auto car = ids_on_the_road(out);
    EXPECT_LE(car.size(), 1u);
    ids.push_back(car.empty() ? -1 : *car.begin());
  }
  return ids;
}

TEST(CenterPointBehaviour, DetectionVelocityKeepsAFastCarInOneTrack) {
  test::SceneStepper scene(build_tracker("centerpoint"));
  const auto ids = fast_car_ids(scene, 4);
  EXPECT_EQ(std::set<int>(ids.begin(), ids.end()).size(), 1u);
}

TEST(CenterPointBehaviour, ZeroVelocityLosesTheFastCarEveryFrame) {
  test::SceneStepper scene(build_tracker("centerpoint", "kitti-pointrcnn"));
  const auto ids = fast_car_ids(scene, 4);
  EXPECT_EQ(std::set<int>(ids.begin(), ids.end()).size(), 4u);  // a new track each frame
}

TEST(CenterPointBehaviour, CoastedTracksMoveByTheirVelocityAndAreNotReported) {
  test::SceneStepper scene(build_tracker("centerpoint"));
  const auto ids = fast_car_ids(scene, 6, 3);
  EXPECT_EQ(ids[3], -1);  // missed: coasting, not reported
  // Frame 4: the track has coasted 5 m to 30, where the detection at 30 + 5 moved back by
  // 50 m/s x 0.1 s meets it; without coasting it would be 10 m away.
  EXPECT_EQ(ids[4], ids[0]);
  EXPECT_EQ(ids[5], ids[0]);
  const auto cars = scene.tracks(Category::Car);
  EXPECT_EQ(cars.size(), 2u);  // the fast car and the parked one
}

TEST(CenterPointBehaviour, CoastedTracksDieAtMaxAge) {
  test::SceneStepper scene(build_tracker("centerpoint"));
  scene.step({parked_car(), fast_car(0)});
  for (int f = 1; f <= 2; ++f) {
    EXPECT_EQ(scene.step({parked_car()}).size(), 1u);   // only the parked car is reported
    EXPECT_EQ(scene.tracks(Category::Car).size(), 2u);  // the fast one still coasts
  }
  scene.step({parked_car()});  // third miss: max_age 3
  EXPECT_EQ(scene.tracks(Category::Car).size(), 1u);
}

TEST(CenterPointBehaviour, AFrameWithoutDetectionsEndsEveryTrack) {
  const auto id_after_empty_frame = [](MultiClassTracker tracker) {
    test::SceneStepper scene(std::move(tracker));
    const int id = scene.step({parked_car()}).at(0).track_id;
    scene.step({});
    return scene.step({parked_car()}).at(0).track_id == id;
  };
  EXPECT_FALSE(id_after_empty_frame(build_tracker("centerpoint")));  // the original's rule
  EXPECT_TRUE(id_after_empty_frame(test::tracker_with(
      "centerpoint", {{"pipeline", {{"life", {{"empty_frame_ends_tracks", false}}}}}})));
}

TEST(CenterPointBehaviour, FiniteDifferenceCarriesATrackThroughAMiss) {
  // A pedestrian at 8 m/s (0.8 m per frame, inside the 1 m threshold) without velocities;
  // missed in frame 4, it is 1.6 m from its last detection in frame 5. A standing pedestrian
  // keeps the class's frames from being empty (an empty frame would end the tracks).
  const auto ids_with = [](const std::string& velocity) {
    test::SceneStepper scene(test::tracker_with(
        "centerpoint", {{"pipeline", {{"prediction", {{"velocity", velocity}}}}}}));
    std::vector<int> ids;
    for (int f = 0; f < 7; ++f) {
      std::vector<Detection> dets = {object(Category::Pedestrian, 20, 10)};
      if (f != 4) dets.push_back(object(Category::Pedestrian, 5 + 0.8 * f, -3));
      int id = -1;
      for (const TrackedObject& o : scene.step(dets))
        if (o.box.y < 0) id = o.track_id;
      ids.push_back(id);
    }
    return ids;
  };
  const auto fd = ids_with("finite_difference");
  EXPECT_EQ(fd[4], -1);
  EXPECT_EQ(fd[5], fd[0]);  // moved on by 8 m/s x 0.2 s: 0 m away
  EXPECT_EQ(fd[6], fd[0]);
  const auto zero = ids_with("zero");
  EXPECT_EQ(zero[3], zero[0]);  // 0.8 m per frame is inside 1 m
  EXPECT_NE(zero[5], zero[0]);  // 1.6 m after the miss is not
}

TEST(CenterPointBehaviour, RadarDopplerMovesDetectionsBackAlongTheLineOfSight) {
  // A car driving straight away from the radar at 50 m/s along the line of sight (3, 4)/5:
  // 5 m per frame, seen only as its radial velocity.
  const auto distinct_ids = [](const std::string& velocity) {
    test::SceneStepper scene(test::tracker_with(
        "centerpoint", {{"pipeline", {{"prediction", {{"velocity", velocity}}}}}}));
    std::set<int> ids;
    for (int f = 0; f < 4; ++f) {
      const double r = 10 + 5 * f;
      Detection d = object(Category::Car, 0.6 * r, 0.8 * r);
      d.radar = RadarSummary{12, 50.0, 1.0, std::nullopt};
      for (const TrackedObject& o : scene.step({d})) ids.insert(o.track_id);
    }
    return ids.size();
  };
  EXPECT_EQ(distinct_ids("radar_doppler"), 1u);
  EXPECT_EQ(distinct_ids("detection"), 4u);  // no box velocity: treated as standing still
}

TEST(CenterPointBehaviour, VodSmurfParamsFollowAWalkerThroughMissedFrames) {
  // Finite-difference velocity, no end on empty frames, pedestrians within 1.5 m, scores from
  // 0.2: a pedestrian at 8 m/s missed for two frames (no detections at all) keeps its track.
  test::SceneStepper scene(build_tracker("centerpoint", "vod-smurf"));
  const auto walker = [](int f, double score) {
    Detection d = object(Category::Pedestrian, 5 + 0.8 * f, -3);
    d.score = score;
    return d;
  };
  const int id = scene.step({walker(0, 0.5)}).at(0).track_id;
  for (int f = 1; f < 4; ++f) EXPECT_EQ(scene.step({walker(f, 0.5)}).at(0).track_id, id);
  EXPECT_TRUE(scene.step({}).empty());
  EXPECT_TRUE(scene.step({walker(5, 0.1)}).empty());  // below 0.2: dropped
  EXPECT_EQ(scene.step({walker(6, 0.5)}).at(0).track_id, id);
}

}  // namespace
}  // namespace motbench
