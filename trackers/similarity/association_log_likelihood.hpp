#pragma once
// AssociationLogLikelihood (A-LL, Altendorfer et al.): the negative log-likelihood of a pairing,
//   cost = -2 ln(P_D N(y; 0, S)) = d^2 + ln|S| + n ln(2 pi) - 2 ln P_D,   n = 7,
// with d^2 = y^T S^-1 y as for the Mahalanobis similarity. (The seed paper prints ln|S^-1|;
// the log-likelihood has +ln|S|, which is what this computes.) Admissible when
// cost <= threshold. Gate: with P_D <= 1, d^2 <= threshold - ln|S| - n ln(2 pi), then as for
// Mahalanobis.
//
// Configuration (type "association_log_likelihood"):
//   threshold              maximum cost (default 40)
//   detection_probability  a number in (0, 1] (default 0.9), or an object
//                          {"from_score": "identity" | "logistic", "scale": a, "offset": b,
//                           "min": m}: P_D = clamp(score) or 1 / (1 + exp(-(a score + b))),
//                          never below m (default 1e-3).
//   detection_noise        optional: a covariance per detection
//                          (trackers/similarity/detection_noise.hpp)

#include <memory>
#include <optional>

#include "trackers/config/config_node.hpp"
#include "trackers/similarity/innovation_cache.hpp"
#include "trackers/similarity/similarity.hpp"

namespace motbench {

// P_D as a function of the detection score.
struct DetectionProbability {
  enum class Kind { Constant, Identity, Logistic } kind = Kind::Constant;
  double value = 0.9;  // Constant
  double scale = 1, offset = 0, min = 1e-3;

  double operator()(double score) const;
};

class AssociationLogLikelihood : public Similarity {
 public:
  AssociationLogLikelihood(double threshold, DetectionProbability pd,
                           std::optional<DetectionNoise> noise = std::nullopt)
      : threshold_(threshold), pd_(pd), noise_(noise) {}

  void prepare(std::span<const Track* const> tracks, std::span<const Detection> detections,
               const MotionModel& motion) override;
  double cost(std::size_t t, std::size_t d) const override;
  double max_cost() const override { return threshold_; }
  double track_gate(std::size_t t) const override { return gates_[t]; }
  double detection_gate(std::size_t) const override { return 0; }
  bool has_cost_bound() const override { return true; }
  double pair_cost_bound(std::size_t t, double dx, double dy) const override;
  BevForm pair_cost_form(std::size_t t) const override { return cache_.xy_form(t); }

 private:
  double threshold_;
  DetectionProbability pd_;
  std::optional<DetectionNoise> noise_;
  InnovationCache cache_;
  std::vector<double> gates_, log_pd_;

  // cost >= this for a pair whose d^2 is at least d2.
  double bound_from_squared_distance(std::size_t t, double d2) const;
};

std::unique_ptr<Similarity> make_association_log_likelihood(const ConfigNode& node,
                                                            const MotionModel& motion);

}  // namespace motbench
