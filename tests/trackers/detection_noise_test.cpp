// Per-detection measurement covariance (trackers/similarity/detection_noise.hpp): R_d from a
// hand-made point set and from scores, the fallback without points, each pair's Mahalanobis /
// A-LL form against S = H P H^T + R_d inverted directly, and gate bounds that hold for every
// pair.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/io/input_error.hpp"
#include "trackers/scene_stepper.hpp"
#include "trackers/similarity/detection_noise.hpp"
#include "trackers/similarity/innovation_cache.hpp"

namespace motbench {
namespace {

using nlohmann::json;

// Four points (1, 0), (-1, 0), (0, 2), (0, -2) around the box centre: mean 0, sample covariance
// xx = (1 + 1) / 3, xy = 0, yy = (4 + 4) / 3.
RadarSummary four_points() {
  RadarSummary r;
  r.num_points = 4;
  r.point_covariance_xy = std::array<double, 3>{2.0 / 3, 0.0, 8.0 / 3};
  return r;
}

Detection pedestrian(double x, double y, double score, std::optional<RadarSummary> radar) {
  Detection d;
  d.category = Category::Pedestrian;
  d.box = Box{x, y, 0.9, 0.6, 0.6, 1.7, 0.0};
  d.score = score;
  d.radar = radar;
  return d;
}

const MeasurementVector kVariance = (MeasurementVector() << 1, 2, 3, 4, 5, 6, 7).finished();

TEST(DetectionNoise, PointsGiveTheVarianceOfTheirMean) {
  DetectionNoise n;
  n.reference_points = 8;  // four points: s = 8 / 4 = 2
  const Detection d = pedestrian(5, 1, 0.5, four_points());
  EXPECT_DOUBLE_EQ(n.scale(d), 2.0);
  const MeasurementCovariance e = n.extra(d, kVariance);
  // (s - 1) R, plus the centroid's covariance (points' covariance / 4) on (x, y).
  EXPECT_DOUBLE_EQ(e(0, 0), 1 + (2.0 / 3) / 4);
  EXPECT_DOUBLE_EQ(e(1, 1), 2 + (8.0 / 3) / 4);
  EXPECT_DOUBLE_EQ(e(0, 1), 0.0);
  for (int i = 2; i < 7; ++i) EXPECT_DOUBLE_EQ(e(i, i), kVariance(i));
  n.spread = false;
  EXPECT_DOUBLE_EQ(n.extra(d, kVariance)(0, 0), 1.0);
}

TEST(DetectionNoise, ScoresScaleAndBoundsHold) {
  DetectionNoise n;
  n.from_points = false;
  n.from_score = true;
  EXPECT_DOUBLE_EQ(n.scale(pedestrian(0, 0, 0.25, four_points())), 2.0);  // 0.5 / 0.25
  EXPECT_DOUBLE_EQ(n.scale(pedestrian(0, 0, 0.05, std::nullopt)), 4.0);   // 10, capped
  EXPECT_DOUBLE_EQ(n.scale(pedestrian(0, 0, 1.0, std::nullopt)), 0.5);
  n.from_points = true;  // points_and_score: 4 / 4 points, then the score's factor
  EXPECT_DOUBLE_EQ(n.scale(pedestrian(0, 0, 0.25, four_points())), 2.0);
}

TEST(DetectionNoise, WithoutPointsTheModelsRIsKept) {
  const DetectionNoise n;
  for (const auto& radar :
       {std::optional<RadarSummary>{}, std::optional<RadarSummary>{RadarSummary{}}}) {
    const Detection d = pedestrian(5, 1, 0.9, radar);
    EXPECT_EQ(n.scale(d), 1.0);
    EXPECT_EQ(n.extra(d, kVariance), MeasurementCovariance::Zero());
  }
}

// ab3dmot-mh / ab3dmot-all with detection noise, and two predicted tracks.
struct Scene {
  PipelineComponents components;
  std::vector<Track> tracks;
  std::vector<Detection> detections;
};

Scene scene(const std::string& preset, const json& noise, const json& prediction = json::object()) {
  json similarity = {{"detection_noise", noise}};
  json layer = {{"pipeline", {{"similarity", similarity}}}};
  if (!prediction.empty()) layer["pipeline"]["prediction"] = prediction;
  auto layers = tracker_config_layers(preset, "");
  layers.push_back({"test", layer});
  const TrackerConfig config(std::move(layers));
  Scene s{build_pipeline(config.class_node(Category::Pedestrian)), {}, {}};
  const MotionModel& motion = *s.components.prediction;
  RadarSummary moving = four_points();
  moving.mean_radial_velocity = 1.2;
  for (double x : {6.0, 9.0}) {
    Track t;
    motion.init(t, pedestrian(x, 1, 0.9, moving));
    motion.predict(t, 0.1);
    motion.update(t, pedestrian(x + 0.1, 1.05, 0.9, moving));
    motion.predict(t, 0.1);
    s.tracks.push_back(t);
  }
  RadarSummary two = four_points();
  two.num_points = 2;
  two.mean_radial_velocity = 0.8;
  s.detections = {pedestrian(6.3, 1.1, 0.9, moving), pedestrian(8.8, 0.9, 0.3, two),
                  pedestrian(7.5, 1.4, 0.6, std::nullopt)};
  return s;
}

TEST(DetectionNoise, EachPairUsesItsOwnCovarianceAndTheGatesBoundEveryPair) {
  const json noise = {{"from", "points_and_score"}};
  for (const json& prediction : {json::object(), json{{"doppler", json::object()}}}) {
    SCOPED_TRACE(prediction.dump());
    Scene s = scene("ab3dmot-mh", noise, prediction);
    const MotionModel& motion = *s.components.prediction;
    DetectionNoise n;
    n.from_score = true;
    std::vector<const Track*> tracks;
    for (const Track& t : s.tracks) tracks.push_back(&t);
    InnovationCache cache;
    cache.prepare(tracks, s.detections, motion, &n);
    for (std::size_t t = 0; t < tracks.size(); ++t)
      for (std::size_t d = 0; d < s.detections.size(); ++d) {
        const Innovation inn = motion.innovation(*tracks[t]);
        const MeasurementCovariance S =
            inn.S + n.extra(s.detections[d], motion.measurement_variance());
        MeasurementVector y = motion.measurement(s.detections[d]) - inn.predicted;
        y(3) = fold_half_turn(y(3));
        const std::optional<double> vr = motion.doppler(s.detections[d]);
        double direct, direct_log_det;
        if (inn.doppler && vr) {  // the joint 8-dimensional form, inverted directly
          Eigen::Matrix<double, 8, 8> joint;
          joint << S, inn.doppler->cross, inn.doppler->cross.transpose(), inn.doppler->variance;
          Eigen::Matrix<double, 8, 1> y8;
          y8 << y, *vr - inn.doppler->predicted;
          direct = y8.dot(joint.inverse() * y8);
          direct_log_det = std::log(2 * std::numbers::pi * joint.determinant());
        } else {
          direct = y.dot(S.inverse() * y);
          direct_log_det = std::log(S.determinant());
        }
        double log_det = 0;
        EXPECT_NEAR(cache.squared_distance(t, d, log_det), direct, 1e-9 * direct);
        EXPECT_NEAR(log_det, direct_log_det, 1e-9);
        // The per-track gate values bound the pair's: ln |S| (plus the Doppler term when
        // negative, as A-LL's gate adds it) from below, S's (x, y) extent from above.
        EXPECT_LE(cache.log_det(t) + std::min(0.0, cache.doppler_log_term(t)), log_det + 1e-12);
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(S.topLeftCorner<2, 2>());
        EXPECT_GE(cache.gate_scale(t) + 1e-12, std::sqrt(xy.eigenvalues().maxCoeff()));
      }
  }
}

TEST(DetectionNoise, SimilaritiesReadTheirSettingsAndNameBadOnes) {
  // A-LL through the pipeline: its cost is d^2 + ln |S_d| + 7 ln 2π - 2 ln P_D, P_D = 0.9.
  Scene s = scene("ab3dmot-all", {{"reference_points", 2}, {"spread", false}});
  std::vector<const Track*> tracks{&s.tracks[0], &s.tracks[1]};
  Similarity& similarity = *s.components.similarity;
  similarity.prepare(tracks, s.detections, *s.components.prediction);
  DetectionNoise n;
  n.reference_points = 2;
  n.spread = false;
  InnovationCache cache;
  cache.prepare(tracks, s.detections, *s.components.prediction, &n);
  double log_det = 0;
  const double d2 = cache.squared_distance(0, 0, log_det);
  EXPECT_NEAR(similarity.cost(0, 0),
              d2 + log_det + 7 * std::log(2 * std::numbers::pi) - 2 * std::log(0.9), 1e-9);
  const auto noise = [](const json& settings) {
    return json{{"pipeline", {{"similarity", {{"detection_noise", settings}}}}}};
  };
  test::expect_rejected(
      "ab3dmot-mh",
      {{noise({{"from", "rcs"}}), "/classes/car/similarity/detection_noise/from"},
       {noise({{"min_scale", 0}}), "/classes/car/similarity/detection_noise/min_scale"},
       {noise({{"sigma", 1}}), "/classes/car/similarity/detection_noise/sigma"}});
}

}  // namespace
}  // namespace motbench
