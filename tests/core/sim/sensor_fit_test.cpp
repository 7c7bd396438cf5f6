// The sensor fit recovers the parameters of a known model from detections it generated, and a
// fitted model reproduces the recall and false-positive rate it was fitted on: on synthetic
// scenes here, and on the real SMURF detections of View-of-Delft (in the CLI test).
#include <gtest/gtest.h>

#include "core/sim/scenario.hpp"
#include "core/sim/sensor_fit.hpp"
#include "core/sim/sensor_simulation.hpp"

namespace motbench::sim {
namespace {

std::vector<Sequence> simulated(const SensorModel& model, int sequences, std::size_t frames) {
  std::vector<Sequence> out;
  ScenarioOptions o;
  o.num_frames = frames;
  for (int i = 0; i < sequences; ++i) {
    Scenario s = generate_scenario(o, 100 + static_cast<std::uint64_t>(i), "s" + std::to_string(i));
    s.sequence.detections["sensor"] = simulate_detections(
        s.sequence, model, 500 + static_cast<std::uint64_t>(i), s.true_ego_poses);
    out.push_back(std::move(s.sequence));
  }
  return out;
}

TEST(SensorFit, RecoversAKnownModel) {
  SensorModel truth;
  ClassSensorModel& c = truth.car;
  c.detection_probability = {{0, 0.8}, {50, 0.4}};
  c.mean_miss_burst = 3;
  c.position_sigma = {0.3, 0.4, 0.1};
  c.size_sigma = {0.2, 0.1, 0.1};
  c.yaw_sigma = 0.1;
  c.yaw_flip_probability = 0.15;
  c.true_score = {0.6, 0.15, 0.1, 1.0};
  c.false_score = {0.25, 0.1, 0.1, 1.0};
  c.false_positives = {1.2, 3.0, 0.0, {1, 5}, {4.0, 1.8, 1.6}};
  c.doppler = DopplerModel{0.3, 6, -8, 3};
  c.doppler->empty_fraction = 0.2;
  c.doppler->false_boxes = FalseDopplerModel{0.5, 3, 0.05, 0.3, 2.0};
  truth.pedestrian = truth.car;
  truth.pedestrian.false_positives.rate = 0.3;
  truth.pedestrian.doppler.reset();
  // Cyclists: the per-object terms, which the car lacks.
  truth.cyclist = truth.car;
  truth.cyclist.detectability_sigma = 1.0;
  truth.cyclist.position_error_correlation = 0.6;
  truth.cyclist.false_positives.near_object_fraction = 0.8;
  truth.cyclist.false_positives.near_detected_fraction = 0.6;
  truth.cyclist.false_positives.near_follow_fraction = 0.6;
  const std::vector<Sequence> seqs = simulated(truth, 6, 500);
  const SensorFit fit = fit_sensor_model(seqs, "sensor", "fitted");
  const ClassSensorModel& f = fit.model.car;
  EXPECT_EQ(fit.model.name, "fitted");
  // Detection probability 0.8 - 0.008 r at the table's points.
  ASSERT_GE(f.detection_probability.size(), 3u);
  for (const auto& [range, p] : f.detection_probability)
    EXPECT_NEAR(p, 0.8 - 0.008 * range, 0.06) << range;
  EXPECT_NEAR(f.mean_miss_burst, 3.0, 0.35);
  EXPECT_NEAR(f.position_sigma[0], 0.3, 0.02);
  EXPECT_NEAR(f.position_sigma[1], 0.4, 0.03);
  EXPECT_NEAR(f.size_sigma[0], 0.2, 0.015);
  EXPECT_NEAR(f.yaw_sigma, 0.1, 0.01);
  EXPECT_NEAR(f.yaw_flip_probability, 0.15, 0.025);
  EXPECT_NEAR(f.true_score.mean, 0.6, 0.03);
  EXPECT_NEAR(f.true_score.sigma, 0.15, 0.02);
  EXPECT_NEAR(f.false_score.mean, 0.25, 0.04);
  // A few false boxes fall within 2 m of a missed object and count as hits: rate a bit lower.
  EXPECT_NEAR(f.false_positives.rate, 1.2, 0.1);
  EXPECT_NEAR(f.false_positives.mean_lifetime, 3.0, 0.5);
  EXPECT_NEAR(f.false_positives.box_size[0], 4.0, 0.1);
  EXPECT_NEAR(fit.model.pedestrian.false_positives.rate, 0.3, 0.05);
  // The density the rates hold at: the measured boxes of the class per frame.
  const ClassDetectionStatistics& cars = fit.measured.car;
  EXPECT_EQ(f.false_positives.objects_per_frame, double(cars.ground_truth) / double(cars.frames));
  EXPECT_GT(f.false_positives.objects_per_frame, 0.0);
  // The scores' quantiles: the median of the cut normal (0.6, 0.15) on [0.1, 1] is 0.6.
  ASSERT_EQ(f.true_score.quantiles.size(), 21u);
  EXPECT_NEAR(f.true_score.quantiles[10], 0.6, 0.02);
  // Per-object terms: near nothing for the car (independent frames: a spread of 0.35 moves p
  // 0.6 by about 0.1 either way), recovered for the cyclists.
  EXPECT_LT(f.detectability_sigma, 0.35);
  EXPECT_LT(f.position_error_correlation, 0.1);
  const ClassSensorModel& k = fit.model.cyclist;
  EXPECT_NEAR(k.detectability_sigma, 1.0, 0.35);
  EXPECT_NEAR(k.position_error_correlation, 0.6, 0.1);
  EXPECT_NEAR(k.false_positives.near_detected_fraction, 0.6, 0.15);
  // The near false boxes that move with their object: 0.6 of the cyclists'; the car's false
  // boxes all stand still (none placed near objects; a few near one by chance).
  EXPECT_NEAR(k.false_positives.near_follow_fraction, 0.6, 0.15);
  EXPECT_LT(f.false_positives.near_follow_fraction, 0.15);
  // Doppler, from the matched detections' radar summaries; none where the sensor gives none.
  ASSERT_TRUE(f.doppler.has_value());
  EXPECT_NEAR(f.doppler->sigma, 0.3, 0.02);
  EXPECT_NEAR(f.doppler->mean_points, 6, 0.1);
  EXPECT_NEAR(f.doppler->mean_rcs, -8, 0.2);
  EXPECT_NEAR(f.doppler->rcs_sigma, 3, 0.15);
  EXPECT_NEAR(f.doppler->empty_fraction, 0.2, 0.02);
  // The false boxes' reflections. A moving one (no object to follow: N(0, 2)) within 0.25 m/s
  // of zero counts as static: the moving share is 0.3 x P(|N(0, 2)| > 0.25) = 0.3 x 0.9005 =
  // 0.270, their root mean square sqrt(4 (0.9005 + 2 x 0.125 x phi(0.125)) / 0.9005) = 2.107.
  ASSERT_TRUE(f.doppler->false_boxes.has_value());
  const FalseDopplerModel& fd = *f.doppler->false_boxes;
  EXPECT_NEAR(fd.empty_fraction, 0.5, 0.04);
  EXPECT_NEAR(fd.mean_points, 3.0, 0.1);
  EXPECT_NEAR(fd.static_sigma, 0.05, 0.01);
  EXPECT_NEAR(fd.moving_fraction, 0.270, 0.035);
  EXPECT_NEAR(fd.moving_sigma, 2.107, 0.2);
  EXPECT_FALSE(fit.model.pedestrian.doppler.has_value());
}

TEST(SensorFit, RecoversScoresByRangeAndTheirCouplingToDetectability) {
  SensorModel truth;
  ClassSensorModel& c = truth.pedestrian;
  c.detection_probability = {{0, 0.6}};
  c.mean_miss_burst = 2;
  c.position_sigma = {0.2, 0.2, 0.1};
  c.detectability_sigma = 1.0;
  c.true_score = {0.5, 0.2, 0.2, 0.9};
  c.true_score.by_range = {{25.0, {0.7, 0.9}}, {1000.0, {0.2, 0.4}}};
  c.score_detectability_correlation = 0.7;
  const std::vector<Sequence> seqs = simulated(truth, 6, 500);
  const SensorFit fit = fit_sensor_model(seqs, "sensor", "fitted");
  const ScoreDistribution& t = fit.model.pedestrian.true_score;
  // Four bins of equal counts; the median of each is 0.8 within 25 m and 0.3 beyond, except in
  // the bin that spans 25 m (within 0.025: the detections' standardised detectability is near
  // normal, not exactly, SensorSimulation.TrueScoresFollowTheTracksDetectability...).
  ASSERT_EQ(t.by_range.size(), 4u);
  double previous = 0;
  for (const auto& bin : t.by_range) {
    ASSERT_EQ(bin.quantiles.size(), 21u);
    if (bin.max_range <= 25.0) {
      EXPECT_NEAR(bin.quantiles[10], 0.8, 0.025) << bin.max_range;
    } else if (previous > 25.0) {
      EXPECT_NEAR(bin.quantiles[10], 0.3, 0.025) << bin.max_range;
    }
    previous = bin.max_range;
  }
  // The coupling: recovered, and the tracks' recall-score correlation (diluted here by the
  // range, on which the recall does not depend) re-measured on a simulation of the fit.
  EXPECT_NEAR(fit.model.pedestrian.score_detectability_correlation, 0.7, 0.15);
  const DetectionStatistics again = measure_simulated(seqs, fit.model, 77);
  EXPECT_GT(fit.measured.pedestrian.recall_score_correlation, 0.2);
  EXPECT_NEAR(again.pedestrian.recall_score_correlation,
              fit.measured.pedestrian.recall_score_correlation, 0.1);
}

TEST(SensorFit, FittedRadarReproducesRecallAndFalsePositiveRate) {
  // 5,000 frames: one simulation of radar clutter (persistent, partly beside objects) varies
  // by ~4 % per class on 1,800 frames, too close to the 5 % asked for.
  const std::vector<Sequence> seqs = simulated(sensor_model_preset("radar"), 10, 500);
  const SensorFit fit = fit_sensor_model(seqs, "sensor", "radar-fit");
  const DetectionStatistics again = measure_simulated(seqs, fit.model, 99);
  for (Category c : kTrackedCategories) {
    SCOPED_TRACE(std::string(category_name(c)));
    const ClassDetectionStatistics &m = fit.measured.for_category(c), &r = again.for_category(c);
    ASSERT_GT(m.ground_truth, 1000u);
    EXPECT_EQ(r.ground_truth, m.ground_truth);
    EXPECT_NEAR(r.recall(), m.recall(), 0.03);
    EXPECT_NEAR(r.false_positives_per_frame(), m.false_positives_per_frame(),
                0.05 * m.false_positives_per_frame());
  }
}

TEST(SensorFit, MeasureCountsByHand) {
  // One frame: two cars, one detected 0.5 m off, one detection 10 m from anything.
  Sequence s;
  s.timestamps = {0};
  s.ground_truth.resize(1);
  s.detections["d"].resize(1);
  for (double x : {10.0, 20.0}) {
    GroundTruthObject g;
    g.category = Category::Car;
    g.track_id = static_cast<int>(x);
    g.box.x = x;
    s.ground_truth[0].push_back(g);
  }
  Detection d;
  d.category = Category::Car;
  d.box.x = 10.5;
  s.detections["d"][0].push_back(d);
  d.box.x = 30;
  s.detections["d"][0].push_back(d);
  const DetectionStatistics st = measure_detections(std::span(&s, 1), "d");
  EXPECT_EQ(st.car.ground_truth, 2u);
  EXPECT_EQ(st.car.matched, 1u);
  EXPECT_EQ(st.car.false_positives, 1u);
  EXPECT_DOUBLE_EQ(st.car.recall(), 0.5);
  EXPECT_DOUBLE_EQ(st.car.false_positives_per_frame(), 1.0);
  EXPECT_EQ(st.pedestrian.ground_truth, 0u);
}

}  // namespace
}  // namespace motbench::sim
