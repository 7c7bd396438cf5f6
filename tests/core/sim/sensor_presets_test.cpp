// The sensor presets (core/sim/sensors/*.json) load to exactly the values they had as C++
// assignments before they became JSON: the old builders are kept here as the hand-written
// expectation, and every field of the loaded model is compared with them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/sim/sensor_model.hpp"

namespace motbench::sim {
namespace {

// The values of core/sim/sensor_model.cpp's radar_preset() (commit eca4bbe).
SensorModel old_radar() {
  SensorModel m;
  m.name = "radar";
  m.description =
      "4D imaging radar: recall from the seed paper's PointPillars radar (car 0.45, pedestrian "
      "0.22, cyclist 0.54), noise, clutter and scores from SMURF on View-of-Delft";
  for (ClassSensorModel* c : {&m.car, &m.pedestrian, &m.cyclist}) {
    c->yaw_sigma = 0.4;
    c->yaw_flip_probability = 0.25;
    c->false_score = {0.17, 0.08, 0.1, 1.0};
    c->false_positives.mean_lifetime = 1.5;
    c->false_positives.near_object_distance = {1.0, 5.0};
  }
  m.car.detection_probability = {{0, 0.55}, {25, 0.47}, {50, 0.3}};
  m.car.mean_miss_burst = 5;
  m.car.position_sigma = {0.36, 0.5, 0.3};
  m.car.size_sigma = {0.6, 0.25, 0.3};
  m.car.true_score = {0.42, 0.2, 0.1, 1.0};
  m.car.false_positives.rate = 2.0;
  m.car.false_positives.near_object_fraction = 0.2;
  m.car.false_positives.box_size = {4.2, 1.8, 1.6};
  m.car.doppler = DopplerModel{0.2, 8, 5, 5};

  m.pedestrian.detection_probability = {{0, 0.32}, {20, 0.24}, {50, 0.1}};
  m.pedestrian.mean_miss_burst = 6;
  m.pedestrian.position_sigma = {0.19, 0.22, 0.25};
  m.pedestrian.size_sigma = {0.17, 0.09, 0.12};
  m.pedestrian.true_score = {0.5, 0.22, 0.1, 1.0};
  m.pedestrian.false_positives.rate = 1.5;
  m.pedestrian.false_positives.near_object_fraction = 0.65;
  m.pedestrian.false_positives.box_size = {0.7, 0.6, 1.7};
  m.pedestrian.doppler = DopplerModel{0.2, 3, -5, 4};

  m.cyclist.detection_probability = {{0, 0.65}, {25, 0.56}, {50, 0.35}};
  m.cyclist.mean_miss_burst = 5;
  m.cyclist.position_sigma = {0.45, 0.25, 0.3};
  m.cyclist.size_sigma = {0.22, 0.06, 0.1};
  m.cyclist.true_score = {0.52, 0.21, 0.1, 1.0};
  m.cyclist.false_positives.rate = 1.0;
  m.cyclist.false_positives.near_object_fraction = 0.85;
  m.cyclist.false_positives.box_size = {1.8, 0.7, 1.6};
  m.cyclist.doppler = DopplerModel{0.2, 5, 0, 4};
  return m;
}

// The values of lidar_preset() (commit eca4bbe).
SensorModel old_lidar() {
  SensorModel m;
  m.name = "lidar";
  m.description =
      "lidar: recall from the seed paper's PointPillars lidar (car 0.53, pedestrian 0.57, "
      "cyclist 0.68), small noise, few persistent false positives";
  for (ClassSensorModel* c : {&m.car, &m.pedestrian, &m.cyclist}) {
    c->mean_miss_burst = 1.5;
    c->yaw_sigma = 0.05;
    c->yaw_flip_probability = 0.03;
    c->true_score = {0.75, 0.15, 0.0, 1.0};
    c->false_score = {0.35, 0.15, 0.0, 1.0};
    c->false_positives.mean_lifetime = 8;
    c->false_positives.near_object_fraction = 0.2;
    c->false_positives.near_object_distance = {2.0, 6.0};
  }
  m.car.detection_probability = {{0, 0.62}, {25, 0.55}, {50, 0.38}};
  m.car.position_sigma = {0.12, 0.08, 0.06};
  m.car.size_sigma = {0.15, 0.06, 0.06};
  m.car.false_positives.rate = 0.4;
  m.car.false_positives.box_size = {4.2, 1.8, 1.6};

  m.pedestrian.detection_probability = {{0, 0.68}, {25, 0.58}, {50, 0.35}};
  m.pedestrian.position_sigma = {0.06, 0.06, 0.05};
  m.pedestrian.size_sigma = {0.05, 0.05, 0.05};
  m.pedestrian.yaw_sigma = 0.25;
  m.pedestrian.yaw_flip_probability = 0.15;
  m.pedestrian.false_positives.rate = 0.4;
  m.pedestrian.false_positives.box_size = {0.7, 0.6, 1.7};

  m.cyclist.detection_probability = {{0, 0.78}, {25, 0.7}, {50, 0.5}};
  m.cyclist.position_sigma = {0.1, 0.06, 0.05};
  m.cyclist.size_sigma = {0.08, 0.04, 0.05};
  m.cyclist.false_positives.rate = 0.2;
  m.cyclist.false_positives.box_size = {1.8, 0.7, 1.6};
  return m;
}

// The values of perfect_preset() (commit eca4bbe).
SensorModel old_perfect() {
  SensorModel m;
  m.name = "perfect";
  m.description = "every object in every frame, exact boxes, score 1, no false positives";
  return m;
}

void expect_same_score(const ScoreDistribution& a, const ScoreDistribution& b) {
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.sigma, b.sigma);
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
}

void expect_same_class(const ClassSensorModel& a, const ClassSensorModel& b) {
  EXPECT_EQ(a.detection_probability, b.detection_probability);
  EXPECT_EQ(a.mean_miss_burst, b.mean_miss_burst);
  EXPECT_EQ(a.position_sigma, b.position_sigma);
  EXPECT_EQ(a.size_sigma, b.size_sigma);
  EXPECT_EQ(a.yaw_sigma, b.yaw_sigma);
  EXPECT_EQ(a.yaw_flip_probability, b.yaw_flip_probability);
  SCOPED_TRACE("scores");
  expect_same_score(a.true_score, b.true_score);
  expect_same_score(a.false_score, b.false_score);
  const FalsePositiveModel &f = a.false_positives, &g = b.false_positives;
  EXPECT_EQ(f.rate, g.rate);
  EXPECT_EQ(f.mean_lifetime, g.mean_lifetime);
  EXPECT_EQ(f.near_object_fraction, g.near_object_fraction);
  EXPECT_EQ(f.near_object_distance, g.near_object_distance);
  EXPECT_EQ(f.box_size, g.box_size);
  EXPECT_EQ(a.velocity_sigma, b.velocity_sigma);
  ASSERT_EQ(a.doppler.has_value(), b.doppler.has_value());
  if (a.doppler) {
    EXPECT_EQ(a.doppler->sigma, b.doppler->sigma);
    EXPECT_EQ(a.doppler->mean_points, b.doppler->mean_points);
    EXPECT_EQ(a.doppler->mean_rcs, b.doppler->mean_rcs);
    EXPECT_EQ(a.doppler->rcs_sigma, b.doppler->rcs_sigma);
    EXPECT_EQ(a.doppler->empty_fraction, b.doppler->empty_fraction);
    EXPECT_EQ(a.doppler->false_boxes.has_value(), b.doppler->false_boxes.has_value());
  }
}

TEST(SensorPresets, LoadToExactlyTheValuesOfTheFormerCode) {
  for (const SensorModel& expected : {old_radar(), old_lidar(), old_perfect()}) {
    SCOPED_TRACE(expected.name);
    const SensorModel loaded = sensor_model_preset(expected.name);
    EXPECT_EQ(loaded.name, expected.name);
    EXPECT_EQ(loaded.description, expected.description);
    EXPECT_EQ(loaded.score_units, expected.score_units);
    EXPECT_EQ(loaded.max_range, expected.max_range);
    EXPECT_EQ(loaded.half_field_of_view, expected.half_field_of_view);
    for (Category c : kTrackedCategories) {
      SCOPED_TRACE(std::string(category_name(c)));
      expect_same_class(*loaded.for_category(c), *expected.for_category(c));
    }
    // Every field the JSON writer knows, so a field added later is compared too.
    EXPECT_EQ(sensor_model_to_json(loaded), sensor_model_to_json(expected));
  }
}

TEST(SensorPresets, TheNamesAreTheEmbeddedFiles) {
  EXPECT_EQ(sensor_model_preset_names(), (std::vector<std::string>{"lidar", "perfect", "radar"}));
}

}  // namespace
}  // namespace motbench::sim
