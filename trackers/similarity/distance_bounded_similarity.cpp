#include "trackers/similarity/distance_bounded_similarity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motbench {

void DistanceBoundedSimilarity::prepare(std::span<const Track* const> tracks,
                                        std::span<const Detection> detections,
                                        const MotionModel& motion) {
  tracks_ = tracks;
  detections_ = detections;
  inner_->prepare(tracks, detections, motion);
}

bool DistanceBoundedSimilarity::beyond_bound(std::size_t t, std::size_t d) const {
  const double dx = detections_[d].box.x - tracks_[t]->box.x;
  const double dy = detections_[d].box.y - tracks_[t]->box.y;
  return dx * dx + dy * dy > max_distance_ * max_distance_;
}

double DistanceBoundedSimilarity::cost(std::size_t t, std::size_t d) const {
  return beyond_bound(t, d) ? kInfiniteCost : inner_->cost(t, d);
}

double DistanceBoundedSimilarity::full_cost(std::size_t t, std::size_t d) const {
  const double c = inner_->full_cost(t, d);
  if (!beyond_bound(t, d)) return c;
  return std::max(c, std::nextafter(inner_->max_cost(), kInfiniteCost));
}

// The class tracker looks for detections within track_gate(t) + detection_gate(d) of the track:
// capping the track's part keeps every pair inside the bound among the candidates.
double DistanceBoundedSimilarity::track_gate(std::size_t t) const {
  return std::min(inner_->track_gate(t), max_distance_);
}

double max_distance_of(const ConfigNode& node) {
  if (!node.has("max_distance")) return std::numeric_limits<double>::infinity();
  return node.number("max_distance", 0.0, 1e-6, 1e9);
}

std::unique_ptr<Similarity> bound_by_distance(std::unique_ptr<Similarity> inner,
                                              double max_distance) {
  if (!std::isfinite(max_distance)) return inner;
  return std::make_unique<DistanceBoundedSimilarity>(std::move(inner), max_distance);
}

}  // namespace motbench
