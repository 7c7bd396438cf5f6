#pragma once
// MahalanobisSimilarity: d = sqrt(y^T S^-1 y) between a detection and a track's predicted
// measurement, S = H P H^T + R, heading residual folded into [-pi/2, pi/2] (Chiu et al.,
// AB3DMOT-MH). Cost = d; admissible when d <= threshold. Gate: the (x, y) part of the
// quadratic form alone is at least ||dxy||^2 / lambda_max(S_xy), so ||dxy|| <= threshold
// * sqrt(lambda_max(S_xy)). Needs a motion model with an innovation covariance.
//
// Configuration (type "mahalanobis"): threshold (default 11); detection_noise (optional, a
// covariance per detection: trackers/similarity/detection_noise.hpp).

#include <cmath>
#include <memory>
#include <optional>

#include "trackers/config/config_node.hpp"
#include "trackers/similarity/innovation_cache.hpp"
#include "trackers/similarity/similarity.hpp"

namespace motbench {

class MahalanobisSimilarity : public Similarity {
 public:
  explicit MahalanobisSimilarity(double threshold,
                                 std::optional<DetectionNoise> noise = std::nullopt)
      : threshold_(threshold), noise_(noise) {}

  void prepare(std::span<const Track* const> tracks, std::span<const Detection> detections,
               const MotionModel& motion) override {
    cache_.prepare(tracks, detections, motion, noise_ ? &*noise_ : nullptr);
  }
  double cost(std::size_t t, std::size_t d) const override {
    return std::sqrt(cache_.squared_distance(t, d));
  }
  double max_cost() const override { return threshold_; }
  double track_gate(std::size_t t) const override { return threshold_ * cache_.gate_scale(t); }
  double detection_gate(std::size_t) const override { return 0; }
  // d >= the (x, y) part of the form, sqrt(dxy^T S_xy^-1 dxy), less a margin for rounding.
  bool has_cost_bound() const override { return true; }
  double pair_cost_bound(std::size_t t, double dx, double dy) const override {
    return std::sqrt(cache_.xy_squared_distance_bound(t, dx, dy));
  }
  BevForm pair_cost_form(std::size_t t) const override { return cache_.xy_form(t); }

 private:
  double threshold_;
  std::optional<DetectionNoise> noise_;
  InnovationCache cache_;
};

std::unique_ptr<Similarity> make_mahalanobis_similarity(const ConfigNode& node,
                                                        const MotionModel& motion);

}  // namespace motbench
