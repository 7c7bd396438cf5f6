#include "trackers/similarity/detection_noise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motbench {

namespace {

bool has_points(const Detection& d) {
  return d.radar && d.radar->num_points > 0;
}

}  // namespace

double DetectionNoise::scale(const Detection& d) const {
  double s = 1;
  if (from_points && has_points(d)) s = reference_points / d.radar->num_points;
  if (from_score) s *= std::pow(reference_score / std::max(d.score, 1e-12), score_power);
  return std::clamp(s, min_scale, max_scale);
}

MeasurementCovariance DetectionNoise::extra(const Detection& d,
                                            const MeasurementVector& variance) const {
  MeasurementCovariance e = MeasurementCovariance::Zero();
  e.diagonal() = (scale(d) - 1) * variance;
  if (from_points && spread && has_points(d) && d.radar->point_covariance_xy) {
    const auto& c = *d.radar->point_covariance_xy;
    const double n = d.radar->num_points;
    e(0, 0) += c[0] / n;
    e(0, 1) += c[1] / n;
    e(1, 0) += c[1] / n;
    e(1, 1) += c[2] / n;
  }
  return e;
}

std::optional<DetectionNoise> detection_noise_of(const ConfigNode& similarity) {
  const std::optional<ConfigNode> node = similarity.optional_child("detection_noise");
  if (!node) return std::nullopt;
  DetectionNoise n;
  const std::string from = node->choice("from", {"points", "score", "points_and_score"}, "points");
  n.from_points = from != "score";
  n.from_score = from != "points";
  constexpr double kMax = std::numeric_limits<double>::max();
  n.reference_points = node->number("reference_points", n.reference_points, 1e-9, kMax);
  n.spread = node->boolean("spread", n.spread);
  n.reference_score = node->number("reference_score", n.reference_score, 1e-9, kMax);
  n.score_power = node->number("score_power", n.score_power, 0, 100);
  n.min_scale = node->number("min_scale", n.min_scale, 1e-6, kMax);
  n.max_scale = node->number("max_scale", n.max_scale, n.min_scale, kMax);
  node->reject_unknown_keys();
  return n;
}

}  // namespace motbench
