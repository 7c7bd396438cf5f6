// CenterPoint's detection-velocity motion and its association distance on hand-made numbers:
// detections move back by their own velocity, missed tracks coast by theirs, and the other
// velocity sources (zero, finite difference, radar Doppler) do what their names say.
#include <gtest/gtest.h>

#include <vector>

#include "trackers/prediction/detection_velocity.hpp"
#include "trackers/similarity/detection_velocity_distance.hpp"

namespace motbench {
namespace {

Detection at(double x, double y, std::optional<std::array<double, 2>> v = std::nullopt) {
  Detection d;
  d.box = Box{x, y, 0.8, 4, 2, 1.6, 0};
  d.velocity = v;
  return d;
}

double distance(const DetectionVelocityMotion& m, const Track& t, const Detection& d) {
  DetectionVelocityDistance sim(4.0);
  const Track* tracks[] = {&t};
  const std::vector<Detection> dets = {d};
  sim.prepare(tracks, dets, m);
  return sim.cost(0, 0);
}

TEST(CenterPointMotion, DetectionIsMovedBackByItsVelocity) {
  const DetectionVelocityMotion m(VelocitySource::Detection);
  Track t;
  m.init(t, at(10, 0, std::array<double, 2>{5, 0}));
  m.predict(t, 0.1);
  EXPECT_DOUBLE_EQ(t.box.x, 10);  // matched last frame: the track waits for the detection
  // A detection at 10.5 with 5 m/s is at 10.0 a frame earlier; one with 10 m/s at 9.5.
  EXPECT_NEAR(distance(m, t, at(10.5, 0, std::array<double, 2>{5, 0})), 0.0, 1e-12);
  EXPECT_NEAR(distance(m, t, at(10.5, 0, std::array<double, 2>{10, 0})), 0.5, 1e-12);
  EXPECT_NEAR(distance(m, t, at(10.5, 0)), 0.5, 1e-12);  // no velocity: not moved
}

TEST(CenterPointMotion, MissedTracksCoastByTheirVelocity) {
  const DetectionVelocityMotion m(VelocitySource::Detection);
  Track t;
  m.init(t, at(10, 2, std::array<double, 2>{5, -1}));
  m.predict(t, 0.1);  // missed in this frame...
  m.predict(t, 0.1);  // ...so it has moved one frame on when the next one starts
  EXPECT_NEAR(t.box.x, 10.5, 1e-12);
  EXPECT_NEAR(t.box.y, 1.9, 1e-12);
  m.predict(t, 0.1);
  EXPECT_NEAR(t.box.x, 11.0, 1e-12);
  m.update(t, at(11.4, 1.8, std::array<double, 2>{4, 0}));
  EXPECT_DOUBLE_EQ(t.box.x, 11.4);  // a match takes the detection's box
  EXPECT_EQ(m.velocity(t), (std::array<double, 2>{4, 0}));
}

TEST(CenterPointMotion, ZeroVelocityIgnoresTheDetectionsVelocity) {
  const DetectionVelocityMotion m(VelocitySource::Zero);
  Track t;
  m.init(t, at(10, 0, std::array<double, 2>{5, 0}));
  m.predict(t, 0.1);
  m.predict(t, 0.1);
  EXPECT_DOUBLE_EQ(t.box.x, 10);
  EXPECT_NEAR(distance(m, t, at(10.5, 0, std::array<double, 2>{5, 0})), 0.5, 1e-12);
}

TEST(CenterPointMotion, FiniteDifferenceMovesTheTrackInstead) {
  const DetectionVelocityMotion m(VelocitySource::FiniteDifference);
  Track t;
  m.init(t, at(10, 0));
  m.predict(t, 0.1);
  EXPECT_DOUBLE_EQ(t.box.x, 10);  // no velocity yet
  m.update(t, at(11, 0.5));
  EXPECT_NEAR(m.velocity(t)[0], 10, 1e-9);
  EXPECT_NEAR(m.velocity(t)[1], 5, 1e-9);
  m.predict(t, 0.1);
  EXPECT_NEAR(t.box.x, 12, 1e-9);
  m.predict(t, 0.1);  // missed: keeps moving
  EXPECT_NEAR(t.box.x, 13, 1e-9);
  m.update(t, at(13.2, 0.5));  // 2.2 m in 0.2 s since the last match
  EXPECT_NEAR(m.velocity(t)[0], 11, 1e-9);
  EXPECT_NEAR(m.velocity(t)[1], 0, 1e-9);
}

TEST(CenterPointMotion, RadarDopplerPointsAlongTheLineOfSight) {
  const DetectionVelocityMotion m(VelocitySource::RadarDoppler);
  Detection d = at(3, 4);
  EXPECT_EQ(m.detection_velocity(d), (std::array<double, 2>{0, 0}));  // no radar summary
  d.radar = RadarSummary{5, -5.0, 0, std::nullopt};                   // approaching at 5 m/s
  const auto v = m.detection_velocity(d);
  EXPECT_NEAR(v[0], -3, 1e-12);
  EXPECT_NEAR(v[1], -4, 1e-12);
}

TEST(CenterPointMotion, GateCoversTheBackProjection) {
  // The pipeline gates on the unmoved centres: track gate + detection gate must reach as far
  // as the threshold allows after moving the detection back.
  const DetectionVelocityMotion m(VelocitySource::Detection);
  Track t;
  m.init(t, at(0, 0));
  m.predict(t, 0.1);
  DetectionVelocityDistance sim(1.0);
  const Track* tracks[] = {&t};
  const std::vector<Detection> dets = {at(2.9, 0, std::array<double, 2>{20, 0})};
  sim.prepare(tracks, dets, m);
  EXPECT_NEAR(sim.cost(0, 0), 0.9, 1e-12);  // admissible
  EXPECT_GE(sim.track_gate(0) + sim.detection_gate(0), 2.9);
}

}  // namespace
}  // namespace motbench
