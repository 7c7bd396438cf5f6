#pragma once
// DistanceBoundedSimilarity: any similarity with a physical bound on its gate. A pair whose
// detection lies further than `max_distance` metres (BEV) from the track's predicted centre is
// inadmissible, whatever the inner similarity says. Why: the Mahalanobis and log-likelihood
// gates follow the innovation covariance S, and a track one frame after its birth still has
// P0's velocity variance (10^4 in AB3DMOT), so its d <= 11 gate reaches about a kilometre and
// every young track admits every detection of its class: cost quadratic in the objects.
//
// Configuration: "max_distance" (metres, > 0) in any similarity's object. Absent (every preset)
// means no bound and no wrapper: the presets track exactly as published.

#include <memory>

#include "trackers/config/config_node.hpp"
#include "trackers/similarity/similarity.hpp"

namespace motbench {

class DistanceBoundedSimilarity : public Similarity {
 public:
  DistanceBoundedSimilarity(std::unique_ptr<Similarity> inner, double max_distance)
      : inner_(std::move(inner)), max_distance_(max_distance) {}

  void prepare(std::span<const Track* const> tracks, std::span<const Detection> detections,
               const MotionModel& motion) override;
  double cost(std::size_t t, std::size_t d) const override;
  // Beyond the bound: the inner true cost, but never admissible (finite, for assigners that
  // solve on every pair).
  double full_cost(std::size_t t, std::size_t d) const override;
  double max_cost() const override { return inner_->max_cost(); }
  double track_gate(std::size_t t) const override;
  double detection_gate(std::size_t d) const override { return inner_->detection_gate(d); }
  bool has_cost_bound() const override { return inner_->has_cost_bound(); }
  // The inner bound: beyond max_distance the pairs are outside track_gate, which the search
  // for the cheapest pairs honours.
  double pair_cost_bound(std::size_t t, double dx, double dy) const override {
    return inner_->pair_cost_bound(t, dx, dy);
  }
  BevForm pair_cost_form(std::size_t t) const override { return inner_->pair_cost_form(t); }

 private:
  bool beyond_bound(std::size_t t, std::size_t d) const;

  std::unique_ptr<Similarity> inner_;
  double max_distance_;
  std::span<const Track* const> tracks_;
  std::span<const Detection> detections_;
};

// The similarity's "max_distance", infinity when absent.
double max_distance_of(const ConfigNode& node);
// Wraps `inner` for a finite bound; returns it unchanged for an infinite one.
std::unique_ptr<Similarity> bound_by_distance(std::unique_ptr<Similarity> inner,
                                              double max_distance);

}  // namespace motbench
