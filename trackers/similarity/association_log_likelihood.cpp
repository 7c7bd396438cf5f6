#include "trackers/similarity/association_log_likelihood.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace motbench {

namespace {
const double kGaussianConstant = 7 * std::log(2 * std::numbers::pi);
}  // namespace

double DetectionProbability::operator()(double score) const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Identity:
      return std::clamp(score, min, 1.0);
    case Kind::Logistic:
      return std::max(min, 1 / (1 + std::exp(-(scale * score + offset))));
  }
  return value;
}

void AssociationLogLikelihood::prepare(std::span<const Track* const> tracks,
                                       std::span<const Detection> detections,
                                       const MotionModel& motion) {
  cache_.prepare(tracks, detections, motion, noise_ ? &*noise_ : nullptr);
  gates_.resize(tracks.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    // A pair with Doppler adds ln(2π s) to the cost: the gate allows for it when it is negative.
    const double doppler_term = std::min(0.0, cache_.doppler_log_term(t));
    const double d2_max = threshold_ - cache_.log_det(t) - kGaussianConstant - doppler_term;
    gates_[t] = d2_max > 0 ? std::sqrt(d2_max) * cache_.gate_scale(t) : 0.0;
  }
  log_pd_.resize(detections.size());
  for (std::size_t d = 0; d < detections.size(); ++d)
    log_pd_[d] = std::log(pd_(detections[d].score));
}

double AssociationLogLikelihood::cost(std::size_t t, std::size_t d) const {
  double log_det;
  const double d2 = cache_.squared_distance(t, d, log_det);
  return d2 + log_det + kGaussianConstant - 2 * log_pd_[d];
}

// d^2 >= the (x, y) part of the form, ln |S| and the Doppler term at least their lower bounds,
// -2 ln P_D >= 0; less a margin for rounding.
double AssociationLogLikelihood::pair_cost_bound(std::size_t t, double dx, double dy) const {
  return bound_from_squared_distance(t, cache_.xy_squared_distance_bound(t, dx, dy));
}

double AssociationLogLikelihood::bound_from_squared_distance(std::size_t t, double d2) const {
  const double bound =
      d2 + cache_.log_det(t) + kGaussianConstant + std::min(0.0, cache_.doppler_log_term(t));
  return bound - 1e-9 * (std::abs(bound) + 1);
}

namespace {

DetectionProbability detection_probability_of(const ConfigNode& node) {
  DetectionProbability pd;
  if (!node.has("detection_probability") || node.json().at("detection_probability").is_number()) {
    pd.value = node.number("detection_probability", 0.9, 1e-9, 1.0);
    return pd;
  }
  const ConfigNode p = node.child("detection_probability");
  const std::string kind = p.choice("from_score", {"identity", "logistic"}, "identity");
  pd.kind = kind == "identity" ? DetectionProbability::Kind::Identity
                               : DetectionProbability::Kind::Logistic;
  pd.scale = p.number("scale", 1.0);
  pd.offset = p.number("offset", 0.0);
  pd.min = p.number("min", 1e-3, 1e-12, 1.0);
  p.reject_unknown_keys();
  return pd;
}

}  // namespace

std::unique_ptr<Similarity> make_association_log_likelihood(const ConfigNode& node,
                                                            const MotionModel& motion) {
  if (!motion.has_innovation())
    node.fail("type",
              "association_log_likelihood needs a Kalman motion model (innovation covariance)");
  const double threshold = node.number("threshold", 40.0);
  return std::make_unique<AssociationLogLikelihood>(threshold, detection_probability_of(node),
                                                    detection_noise_of(node));
}

}  // namespace motbench
