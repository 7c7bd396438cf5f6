// Doppler as a measurement (trackers/prediction/doppler_measurement.hpp), on hand-computed cases:
// the extended Kalman update and the birth velocity worked out on paper; the 8-dimensional
// residual of the similarities against the joint covariance inverted directly; two cars that
// meet on one line of sight while undetected, told apart only with Doppler; and detections
// without radar points, which leave every output as it is without Doppler.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "core/io/input_error.hpp"
#include "trackers/prediction/constant_velocity.hpp"
#include "trackers/prediction/doppler_measurement.hpp"
#include "trackers/scene_stepper.hpp"
#include "trackers/similarity/innovation_cache.hpp"

namespace motbench {
namespace {

using nlohmann::json;
using test::SceneStepper;
using test::tracker_with;

Detection radar_car(double x, double y, std::optional<double> radial_velocity, int points = 5) {
  Detection d;
  d.category = Category::Car;
  d.box = Box{x, y, 0.8, 4.0, 1.8, 1.6, 0.0};
  d.score = 0.9;
  if (radial_velocity) d.radar = RadarSummary{points, *radial_velocity, 0.0, std::nullopt};
  return d;
}

// CV layout [x y z yaw l w h vx vy vz], velocity in m/s (time unit 1 s).
const DopplerMeasurement kDoppler(DopplerSettings{}, ConstantVelocityMotion::kDopplerLayout);

// A CV track at (3, 4) moving at (vx, 0) m/s; position variance `p`, velocity variance `pv`.
Track track_at_3_4(double p, double vx = 1, double pv = 1) {
  Track t;
  t.x(0) = 3;
  t.x(1) = 4;
  t.x(7) = vx;
  t.P(0, 0) = t.P(1, 1) = p;
  t.P(7, 7) = t.P(8, 8) = pv;
  return t;
}

// Track at (3, 4) (range 5, line of sight u = (0.6, 0.8)) moving at (1, 0) m/s; position known
// exactly, velocity variance 1 in x and y. h = u·v = 0.6; h' on the velocity = u; s = R + uᵀ P_v u
// = 0.25 + 0.36 + 0.64 = 1.25. Measured 2.1: K_v = P_v u / s = (0.48, 0.64), v = (1, 0) + K_v
// · 1.5 = (1.72, 0.96); P_v = P_v − P_v u uᵀ P_v / s = [[0.712, −0.384], [−0.384, 0.488]].
TEST(DopplerMeasurement, ExtendedKalmanUpdateByHand) {
  Track t = track_at_3_4(0);
  kDoppler.update(t, radar_car(3, 4, 2.1));
  EXPECT_NEAR(t.x(7), 1.72, 1e-12);
  EXPECT_NEAR(t.x(8), 0.96, 1e-12);
  EXPECT_NEAR(t.P(7, 7), 0.712, 1e-12);
  EXPECT_NEAR(t.P(7, 8), -0.384, 1e-12);
  EXPECT_NEAR(t.P(8, 7), -0.384, 1e-12);
  EXPECT_NEAR(t.P(8, 8), 0.488, 1e-12);
  EXPECT_EQ(t.x(0), 3);  // an exactly known position takes no correction
  EXPECT_EQ(t.x(1), 4);
  // The corrected radial velocity lies between prediction and measurement: 0.6·1.72 + 0.8·0.96.
  EXPECT_NEAR(0.6 * t.x(7) + 0.8 * t.x(8), 1.8, 1e-12);
}

// With the position uncertain, h' on the position is (v − h u) / r = ((1, 0) − 0.6 (0.6, 0.8))
// / 5 = (0.128, −0.096); position variance 2 adds 2 (0.128² + 0.096²) = 0.0512 to s.
TEST(DopplerMeasurement, PositionEntersThroughTheJacobian) {
  const Track t = track_at_3_4(2);
  const auto inn = kDoppler.innovation(t);
  ASSERT_TRUE(inn.has_value());
  EXPECT_NEAR(inn->predicted, 0.6, 1e-12);
  EXPECT_NEAR(inn->variance, 1.25 + 0.0512, 1e-12);
  // Cross covariance with the box measurement [x y z yaw l w h]: P_p h'_p = (0.256, −0.192).
  EXPECT_NEAR(inn->cross(0), 0.256, 1e-12);
  EXPECT_NEAR(inn->cross(1), -0.192, 1e-12);
  for (int m = 2; m < 7; ++m) EXPECT_EQ(inn->cross(m), 0);
  Track at_sensor;
  EXPECT_FALSE(kDoppler.innovation(at_sensor).has_value());  // no line of sight
}

// Birth at (3, 4) with vr = 2: v = 2 u = (1.2, 1.6); P_v = 0.25 u uᵀ + 10000 t tᵀ, t = (−0.8, 0.6).
TEST(DopplerMeasurement, BirthVelocityAlongTheLineOfSight) {
  Track t = track_at_3_4(0, 0, 10000);
  kDoppler.init_velocity(t, radar_car(3, 4, 2.0));
  EXPECT_NEAR(t.x(7), 1.2, 1e-12);
  EXPECT_NEAR(t.x(8), 1.6, 1e-12);
  EXPECT_NEAR(t.P(7, 7), 0.25 * 0.36 + 10000 * 0.64, 1e-9);
  EXPECT_NEAR(t.P(7, 8), 0.25 * 0.48 - 10000 * 0.48, 1e-9);
  EXPECT_NEAR(t.P(8, 8), 0.25 * 0.64 + 10000 * 0.36, 1e-9);
  // In the constant-velocity model's units (time unit 0.1 s) the state velocity is per 0.1 s.
  const DopplerMeasurement per_frame(DopplerSettings{}, ConstantVelocityMotion::kDopplerLayout, 10);
  Track f = track_at_3_4(0, 0, 10000);
  per_frame.init_velocity(f, radar_car(3, 4, 2.0));
  EXPECT_NEAR(f.x(7), 0.12, 1e-12);
  EXPECT_NEAR(f.P(7, 7), 0.25 / 100 * 0.36 + 10000 * 0.64, 1e-9);
}

// The constant-acceleration model (velocity in m/s, state [x y z vx vy vz ...]): born at (3, 4)
// with vr = 2 its velocity is 2 u = (1.2, 1.6); the next update with vr = 2.4 (the box where
// the prediction puts it) raises the radial velocity towards 2.4.
TEST(DopplerMeasurement, ConstantAccelerationModelBirthAndUpdate) {
  const json layer = {{"pipeline",
                       {{"prediction",
                         {{"type", "constant_acceleration"},
                          {"velocity_reinit", false},
                          {"initial_variance", 10},
                          {"process_variance", 1},
                          {"measurement_variance", 0.1},
                          {"reference_point", nullptr},
                          {"time_unit", nullptr},
                          {"heading_correction", nullptr},
                          {"doppler", json::object()}}}}}};
  auto layers = tracker_config_layers("ab3dmot-mh", "");
  layers.push_back({"test", layer});
  const PipelineComponents c =
      build_pipeline(TrackerConfig(std::move(layers)).class_node(Category::Car));
  Track t;
  c.prediction->init(t, radar_car(3, 4, 2.0));
  EXPECT_NEAR(t.x(3), 1.2, 1e-12);
  EXPECT_NEAR(t.x(4), 1.6, 1e-12);
  c.prediction->predict(t, 0.1);
  c.prediction->update(t, radar_car(t.box.x, t.box.y, 2.4));
  const double r = std::hypot(t.x(0), t.x(1));
  const double radial = (t.x(0) * t.x(3) + t.x(1) * t.x(4)) / r;
  EXPECT_GT(radial, 2.0);
  EXPECT_LT(radial, 2.4);
}

TEST(DopplerMeasurement, NoPointsNoFieldOrTooFewPointsMeanNoDoppler) {
  EXPECT_FALSE(kDoppler.of(radar_car(3, 4, std::nullopt)).has_value());
  EXPECT_FALSE(kDoppler.of(radar_car(3, 4, 1.0, 0)).has_value());
  DopplerSettings three;
  three.min_points = 3;
  const DopplerMeasurement strict(three, ConstantVelocityMotion::kDopplerLayout);
  EXPECT_FALSE(strict.of(radar_car(3, 4, 1.0, 2)).has_value());
  EXPECT_EQ(strict.of(radar_car(3, 4, 1.0, 3)), 1.0);
  DopplerSettings relative;
  relative.velocity = DopplerSettings::Velocity::Relative;
  const DopplerMeasurement as_measured(relative, ConstantVelocityMotion::kDopplerLayout);
  EXPECT_FALSE(as_measured.of(radar_car(3, 4, 1.0)).has_value());  // no velocity_r
  Detection d = radar_car(3, 4, 1.0);
  d.radar->mean_relative_radial_velocity = -4.0;
  EXPECT_EQ(as_measured.of(d), -4.0);
}

// The cache's Schur-complement form equals the 8-dimensional quadratic form of the joint
// residual with the joint covariance [[S, c], [cᵀ, s]] inverted directly.
TEST(DopplerMeasurement, SimilarityResidualIsTheJointEightDimensionalForm) {
  const json doppler = {{"pipeline", {{"prediction", {{"doppler", {{"variance", 0.5}}}}}}}};
  auto layers = tracker_config_layers("ab3dmot-mh", "");
  layers.push_back({"test", doppler});
  const TrackerConfig with_doppler(std::move(layers));
  const PipelineComponents c = build_pipeline(with_doppler.class_node(Category::Car));
  const MotionModel& motion = *c.prediction;
  Track t;
  motion.init(t, radar_car(12, 5, 3.0));
  motion.predict(t, 0.1);
  motion.update(t, radar_car(12.4, 5.1, 3.2));
  motion.predict(t, 0.1);
  const std::vector<Detection> detections = {radar_car(12.9, 5.3, 2.5),
                                             radar_car(13, 5, std::nullopt)};
  const Track* tracks[] = {&t};
  InnovationCache cache;
  cache.prepare(tracks, detections, motion);
  const Innovation inn = motion.innovation(t);
  ASSERT_TRUE(inn.doppler.has_value());
  Eigen::Matrix<double, 8, 8> joint = Eigen::Matrix<double, 8, 8>::Zero();
  joint.topLeftCorner<7, 7>() = inn.S;
  joint.block<7, 1>(0, 7) = inn.doppler->cross;
  joint.block<1, 7>(7, 0) = inn.doppler->cross.transpose();
  joint(7, 7) = inn.doppler->variance;
  Eigen::Matrix<double, 8, 1> y;
  y.head<7>() = motion.measurement(detections[0]) - inn.predicted;
  y(3) = fold_half_turn(y(3));
  y(7) = 2.5 - inn.doppler->predicted;
  const double direct = y.dot(joint.ldlt().solve(y));
  EXPECT_NEAR(cache.squared_distance(0, 0), direct, 1e-9 * direct);
  EXPECT_TRUE(cache.uses_doppler(0, 0));
  // The pair's log-determinant: ln |joint| plus the 8th dimension's ln 2π.
  double log_det8 = 0, log_det7 = 0;
  cache.squared_distance(0, 0, log_det8);
  EXPECT_NEAR(log_det8, std::log(2 * std::numbers::pi * joint.determinant()), 1e-9);
  cache.squared_distance(0, 1, log_det7);
  EXPECT_EQ(log_det7, cache.log_det(0));
  // Without radar points the pair keeps the 7-dimensional form.
  EXPECT_FALSE(cache.uses_doppler(0, 1));
  Eigen::Matrix<double, 7, 1> y7 = motion.measurement(detections[1]) - inn.predicted;
  y7(3) = fold_half_turn(y7(3));
  EXPECT_NEAR(cache.squared_distance(0, 1), y7.dot(inn.S.ldlt().solve(y7)), 1e-9);
}

// Car A born at x = 19 driving away at 10 m/s, car B at x = 21 coming towards the radar at
// 10 m/s, both on the line of sight y = 0. Frame 1: both at x = 20, not detected. Frame 2: A at
// 21, B at 19. Without Doppler the tracks still stand where they were born (velocity unknown)
// and each takes the other car's detection; with Doppler each was born with its radial
// velocity, predicts the right side and keeps its car.
std::vector<std::vector<TrackedObject>> crossing_rows(const json& prediction) {
  const json layer = {
      {"pipeline", {{"life", {{"min_hits", 1}, {"max_age", 3}}}, {"prediction", prediction}}}};
  SceneStepper stepper(tracker_with("ab3dmot-all", layer));
  std::vector<std::vector<TrackedObject>> rows;
  rows.push_back(stepper.step({radar_car(19, 0, 10.0), radar_car(21, 0, -10.0)}));
  rows.push_back(stepper.step({}));
  rows.push_back(stepper.step({radar_car(21, 0, 10.0), radar_car(19, 0, -10.0)}));
  return rows;
}

int id_near(const std::vector<TrackedObject>& rows, double x) {
  for (const TrackedObject& o : rows)
    if (std::abs(o.box.x - x) < 0.5) return o.track_id;
  return -1;
}

TEST(DopplerTracking, CarsCrossingOnOneLineOfSightAreToldApartOnlyWithDoppler) {
  const auto plain = crossing_rows(json::object());
  const auto doppler = crossing_rows({{"doppler", json::object()}});
  for (const auto* rows : {&plain, &doppler}) {
    ASSERT_EQ(rows->size(), 3u);
    ASSERT_EQ((*rows)[0].size(), 2u);
    ASSERT_EQ((*rows)[2].size(), 2u);
  }
  const int a = id_near(plain[0], 19), b = id_near(plain[0], 21);
  ASSERT_NE(a, -1);
  ASSERT_NE(b, -1);
  // Without Doppler: A's track takes B's detection at 19 (an identity swap).
  EXPECT_EQ(id_near(plain[2], 19), a);
  EXPECT_EQ(id_near(plain[2], 21), b);
  // With Doppler: A's track follows A to 21.
  EXPECT_EQ(id_near(doppler[0], 19), a);
  EXPECT_EQ(id_near(doppler[2], 21), a);
  EXPECT_EQ(id_near(doppler[2], 19), b);
  // The coasted frame already shows it: A's prediction at 20 (19 + 10 m/s · 0.1 s).
  EXPECT_EQ(id_near(doppler[1], 20), a);
}

bool same_rows(const std::vector<TrackedObject>& a, const std::vector<TrackedObject>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Box &p = a[i].box, &q = b[i].box;
    if (a[i].track_id != b[i].track_id || p.x != q.x || p.y != q.y || p.z != q.z || p.l != q.l ||
        p.w != q.w || p.h != q.h || p.yaw != q.yaw || a[i].score != b[i].score)
      return false;
  }
  return true;
}

// Detections without radar points (or without a radar summary) fall back to the box-only
// filter exactly: same rows, bit for bit, as the same tracker without "doppler".
TEST(DopplerTracking, DetectionsWithoutPointsChangeNothing) {
  for (const std::string preset : {"ab3dmot-mh", "ab3dmot-all"}) {
    const json layer = {{"pipeline", {{"life", {{"min_hits", 1}}}}}};
    json doppler_layer = layer;
    doppler_layer["pipeline"]["prediction"] = {{"doppler", json::object()}};
    SceneStepper plain(tracker_with(preset, layer)), doppler(tracker_with(preset, doppler_layer));
    for (int f = 0; f < 12; ++f) {
      std::vector<Detection> frame = {radar_car(10 + 0.5 * f, 3, std::nullopt),
                                      radar_car(30 - 0.3 * f, -4, 2.0, 0)};
      if (f % 4 == 3) frame.pop_back();
      EXPECT_TRUE(same_rows(plain.step(frame), doppler.step(frame))) << preset << " frame " << f;
    }
  }
}

TEST(DopplerTracking, BadSettingsNameTheirJsonPath) {
  const auto doppler = [](const json& settings) {
    return json{{"pipeline", {{"prediction", {{"doppler", settings}}}}}};
  };
  test::expect_rejected(
      "ab3dmot-mh",
      {{doppler({{"variance", -1}}), "/classes/car/prediction/doppler/variance"},
       {doppler({{"min_points", 0}}), "/classes/car/prediction/doppler/min_points"},
       {doppler({{"velocity", "radial"}}), "/classes/car/prediction/doppler/velocity"},
       {doppler({{"sigma", 1}}), "/classes/car/prediction/doppler/sigma"}});
}

}  // namespace
}  // namespace motbench
