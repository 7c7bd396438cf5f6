// Sensor-model JSON: presets round-trip exactly, bad files are rejected naming the JSON path,
// and the presets keep the orderings the seed paper reports between radar and lidar.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/input_error.hpp"
#include "core/sim/sensor_model.hpp"

namespace motbench::sim {
namespace {

TEST(SensorModel, PresetsRoundTripThroughJson) {
  for (const std::string& name : sensor_model_preset_names()) {
    const nlohmann::json j = sensor_model_to_json(sensor_model_preset(name));
    EXPECT_EQ(sensor_model_to_json(sensor_model_from_json(j, "x.json")), j) << name;
    EXPECT_EQ(j.at("name"), name);
  }
}

TEST(SensorModel, MissingFieldsAreThePerfectSensor) {
  const SensorModel m = sensor_model_from_json(
      nlohmann::json::parse(R"({"classes": {"car": {"yaw_sigma": 0.2}}})"), "f");
  EXPECT_EQ(m.car.yaw_sigma, 0.2);
  EXPECT_EQ(m.car.detection_probability_at(30), 1.0);
  EXPECT_EQ(m.pedestrian.false_positives.rate, 0.0);
  EXPECT_EQ(m.cyclist.true_score.mean, 1.0);
}

void expect_error(const char* text, const std::string& where) {
  try {
    sensor_model_from_json(nlohmann::json::parse(text), "model.json");
    FAIL() << "accepted " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "model.json");
    EXPECT_EQ(e.where(), where) << e.what();
  }
}

TEST(SensorModel, BadFilesNameTheJsonPath) {
  expect_error(R"({"clases": {}})", "/clases");
  expect_error(R"({"classes": {"truck": {}}})", "/classes/truck");
  expect_error(R"({"classes": {"car": {"yaw_sigma": -1}}})", "/classes/car/yaw_sigma");
  expect_error(R"({"classes": {"car": {"detection_probability": [[0, 1.5]]}}})",
               "/classes/car/detection_probability/0");
  expect_error(R"({"classes": {"car": {"detection_probability": [[10, 0.5], [5, 0.4]]}}})",
               "/classes/car/detection_probability/1");
  expect_error(R"({"classes": {"pedestrian": {"false_positives": {"rate": "many"}}}})",
               "/classes/pedestrian/false_positives/rate");
  expect_error(R"({"classes": {"car": {"position_sigma": [0.1, 0.2]}}})",
               "/classes/car/position_sigma");
  EXPECT_THROW(sensor_model_preset("sonar"), InputError);
}

TEST(SensorModel, PerObjectTermsRoundTripAndAreOffByDefault) {
  const nlohmann::json j = nlohmann::json::parse(R"({"classes": {"pedestrian": {
      "detectability_sigma": 1.2, "position_error_correlation": 0.7,
      "true_score": {"mean": 0.4, "sigma": 0.2, "min": 0.1, "max": 0.9,
                     "quantiles": [0.1, 0.3, 0.3, 0.9]},
      "false_positives": {"rate": 2, "near_detected_fraction": 0.9, "near_follow_fraction": 0.5,
                          "objects_per_frame": 3.5}}}})");
  const SensorModel m = sensor_model_from_json(j, "f");
  EXPECT_EQ(m.pedestrian.detectability_sigma, 1.2);
  EXPECT_EQ(m.pedestrian.position_error_correlation, 0.7);
  EXPECT_EQ(m.pedestrian.true_score.quantiles, (std::vector<double>{0.1, 0.3, 0.3, 0.9}));
  EXPECT_EQ(m.pedestrian.false_positives.near_detected_fraction, 0.9);
  EXPECT_EQ(m.pedestrian.false_positives.near_follow_fraction, 0.5);
  EXPECT_EQ(m.pedestrian.false_positives.objects_per_frame, 3.5);
  const nlohmann::json out = sensor_model_to_json(m);
  EXPECT_EQ(sensor_model_to_json(sensor_model_from_json(out, "g")), out);
  EXPECT_EQ(out["classes"]["pedestrian"]["detectability_sigma"], 1.2);
  // Off: not written, so a model without them (the presets) writes the JSON it always did.
  EXPECT_EQ(m.car.detectability_sigma, 0.0);
  EXPECT_EQ(m.car.position_error_correlation, 0.0);
  EXPECT_TRUE(m.car.true_score.quantiles.empty());
  for (const char* key : {"detectability_sigma", "position_error_correlation"})
    EXPECT_FALSE(out["classes"]["car"].contains(key)) << key;
  EXPECT_FALSE(out["classes"]["car"]["false_positives"].contains("near_detected_fraction"));
  EXPECT_FALSE(out["classes"]["car"]["false_positives"].contains("near_follow_fraction"));
  EXPECT_FALSE(out["classes"]["car"]["false_positives"].contains("objects_per_frame"));
  EXPECT_FALSE(out["classes"]["car"]["true_score"].contains("quantiles"));
}

TEST(SensorModel, ScoresByRangeAndTheirDetectabilityCouplingRoundTrip) {
  const nlohmann::json j = nlohmann::json::parse(R"({"classes": {"pedestrian": {
      "score_detectability_correlation": 0.8,
      "true_score": {"mean": 0.4, "sigma": 0.2, "min": 0.1, "max": 0.9, "quantiles": [0.1, 0.9],
                     "by_range": [{"max_range": 10, "quantiles": [0.5, 0.9]},
                                  {"max_range": 30, "quantiles": [0.1, 0.4, 0.6]}]}}}})");
  const SensorModel m = sensor_model_from_json(j, "f");
  const ScoreDistribution& t = m.pedestrian.true_score;
  EXPECT_EQ(m.pedestrian.score_detectability_correlation, 0.8);
  ASSERT_EQ(t.by_range.size(), 2u);
  // Up to 10 m the first bin, up to 30 m the second, and beyond it the last one too.
  EXPECT_EQ(t.quantiles_at(10.0), (std::vector<double>{0.5, 0.9}));
  EXPECT_EQ(t.quantiles_at(10.5), (std::vector<double>{0.1, 0.4, 0.6}));
  EXPECT_EQ(t.quantiles_at(80.0), (std::vector<double>{0.1, 0.4, 0.6}));
  EXPECT_EQ(m.car.true_score.quantiles_at(5.0), m.car.true_score.quantiles);
  const nlohmann::json out = sensor_model_to_json(m);
  EXPECT_EQ(sensor_model_to_json(sensor_model_from_json(out, "g")), out);
  EXPECT_EQ(out["classes"]["pedestrian"]["true_score"]["by_range"][1]["max_range"], 30.0);
  // Off: not written.
  EXPECT_FALSE(out["classes"]["car"].contains("score_detectability_correlation"));
  EXPECT_FALSE(out["classes"]["car"]["true_score"].contains("by_range"));
}

TEST(SensorModel, BadPerObjectTermsNameTheJsonPath) {
  expect_error(R"({"classes": {"car": {"detectability_sigma": -1}}})",
               "/classes/car/detectability_sigma");
  expect_error(R"({"classes": {"car": {"position_error_correlation": 1}}})",
               "/classes/car/position_error_correlation");
  expect_error(R"({"classes": {"car": {"false_positives": {"near_detected_fraction": 1.5}}}})",
               "/classes/car/false_positives/near_detected_fraction");
  expect_error(R"({"classes": {"car": {"false_positives": {"near_follow_fraction": -0.1}}}})",
               "/classes/car/false_positives/near_follow_fraction");
  expect_error(R"({"classes": {"car": {"false_positives": {"objects_per_frame": -1}}}})",
               "/classes/car/false_positives/objects_per_frame");
  expect_error(R"({"classes": {"car": {"true_score": {"quantiles": [0.5]}}}})",
               "/classes/car/true_score/quantiles");
  expect_error(R"({"classes": {"car": {"false_score": {"quantiles": [0.5, 0.4]}}}})",
               "/classes/car/false_score/quantiles/1");
  expect_error(R"({"classes": {"car": {"true_score": {"quantiles": [0.1, "x"]}}}})",
               "/classes/car/true_score/quantiles/1");
  expect_error(R"({"classes": {"car": {"score_detectability_correlation": 1.5}}})",
               "/classes/car/score_detectability_correlation");
  expect_error(R"({"classes": {"car": {"true_score": {"by_range": []}}}})",
               "/classes/car/true_score/by_range");
  expect_error(R"({"classes": {"car": {"true_score": {"by_range": [
                   {"max_range": 20, "quantiles": [0, 1]}, {"max_range": 20, "quantiles": [0, 1]}]}}}})",
               "/classes/car/true_score/by_range/1/max_range");
  expect_error(R"({"classes": {"car": {"true_score": {"by_range": [
                   {"max_range": 20, "quantiles": [0.5]}]}}}})",
               "/classes/car/true_score/by_range/0/quantiles");
  expect_error(R"({"classes": {"car": {"true_score": {"by_range": [{"range": 20}]}}}})",
               "/classes/car/true_score/by_range/0/range");
}

TEST(SensorModel, EmptyBoxesAndTheFalseBoxesOwnReflectionsRoundTripAndAreOffByDefault) {
  const nlohmann::json j = nlohmann::json::parse(R"({"classes": {"pedestrian": {"doppler": {
      "sigma": 0.5, "mean_points": 4.7, "empty_fraction": 0.1,
      "false_boxes": {"empty_fraction": 0.44, "mean_points": 2.2, "static_sigma": 0.008,
                      "moving_fraction": 0.19, "moving_sigma": 1.4}}},
      "car": {"doppler": {"sigma": 0.1}}}})");
  const SensorModel m = sensor_model_from_json(j, "f");
  const DopplerModel& d = *m.pedestrian.doppler;
  EXPECT_EQ(d.empty_fraction, 0.1);
  ASSERT_TRUE(d.false_boxes.has_value());
  EXPECT_EQ(d.false_boxes->empty_fraction, 0.44);
  EXPECT_EQ(d.false_boxes->mean_points, 2.2);
  EXPECT_EQ(d.false_boxes->static_sigma, 0.008);
  EXPECT_EQ(d.false_boxes->moving_fraction, 0.19);
  EXPECT_EQ(d.false_boxes->moving_sigma, 1.4);
  const nlohmann::json out = sensor_model_to_json(m);
  EXPECT_EQ(sensor_model_to_json(sensor_model_from_json(out, "g")), out);
  EXPECT_EQ(out["classes"]["pedestrian"]["doppler"]["false_boxes"]["moving_sigma"], 1.4);
  // Off: not written, so a model without them writes the JSON it always did.
  EXPECT_EQ(m.car.doppler->empty_fraction, 0.0);
  EXPECT_FALSE(m.car.doppler->false_boxes.has_value());
  EXPECT_FALSE(out["classes"]["car"]["doppler"].contains("empty_fraction"));
  EXPECT_FALSE(out["classes"]["car"]["doppler"].contains("false_boxes"));
}

TEST(SensorModel, BadReflectionTermsNameTheJsonPath) {
  expect_error(R"({"classes": {"car": {"doppler": {"empty_fraction": 1.5}}}})",
               "/classes/car/doppler/empty_fraction");
  expect_error(R"({"classes": {"car": {"doppler": {"false_boxes": {"mean_points": 0.5}}}}})",
               "/classes/car/doppler/false_boxes/mean_points");
  expect_error(R"({"classes": {"car": {"doppler": {"false_boxes": {"moving_fraction": -1}}}}})",
               "/classes/car/doppler/false_boxes/moving_fraction");
  expect_error(R"({"classes": {"car": {"doppler": {"false_boxes": {"sigma": 1}}}}})",
               "/classes/car/doppler/false_boxes/sigma");
}

TEST(SensorModel, QuantileTablesInterpolateLinearly) {
  const std::vector<double> q{0.1, 0.2, 0.9};  // at probabilities 0, 0.5, 1
  EXPECT_DOUBLE_EQ(quantile_at(q, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(quantile_at(q, 0.25), 0.15);
  EXPECT_DOUBLE_EQ(quantile_at(q, 0.5), 0.2);
  EXPECT_DOUBLE_EQ(quantile_at(q, 0.75), 0.55);
  EXPECT_DOUBLE_EQ(quantile_at(q, 1.0), 0.9);
}

TEST(SensorModel, DetectionProbabilityInterpolatesLinearly) {
  ClassSensorModel c;
  c.detection_probability = {{10, 0.8}, {30, 0.4}};
  EXPECT_DOUBLE_EQ(c.detection_probability_at(0), 0.8);
  EXPECT_DOUBLE_EQ(c.detection_probability_at(20), 0.6);
  EXPECT_DOUBLE_EQ(c.detection_probability_at(25), 0.5);
  EXPECT_DOUBLE_EQ(c.detection_probability_at(60), 0.4);
}

TEST(SensorModel, RadarIsHarderThanLidarAsInTheSeedPaper) {
  const SensorModel radar = sensor_model_preset("radar"), lidar = sensor_model_preset("lidar");
  // Pedestrians are much harder than cars on radar (paper: 12.5 / 22.0 vs 36.3 / 44.5 mAP).
  EXPECT_LT(radar.pedestrian.detection_probability_at(20),
            0.6 * radar.car.detection_probability_at(20));
  for (Category c : kTrackedCategories) {
    const ClassSensorModel &r = *radar.for_category(c), &l = *lidar.for_category(c);
    EXPECT_LT(r.detection_probability_at(20), l.detection_probability_at(20));
    EXPECT_GT(r.false_positives.rate, 2 * l.false_positives.rate);  // more clutter
    EXPECT_LT(r.false_positives.mean_lifetime,
              l.false_positives.mean_lifetime);               // mostly single-frame
    EXPECT_GT(r.position_sigma[0], 2 * l.position_sigma[0]);  // larger variance
    EXPECT_GT(r.mean_miss_burst, l.mean_miss_burst);          // longer gaps
    EXPECT_TRUE(r.doppler.has_value());
  }
}

}  // namespace
}  // namespace motbench::sim
