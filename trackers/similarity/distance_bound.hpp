#pragma once
// DistanceBound: a physical bound on a statistical gate. The Mahalanobis and log-likelihood
// gates follow the innovation covariance S, and a track one frame after its birth still has
// the velocity variance of P0 (10^4 in AB3DMOT), so its d <= 11 gate reaches about a kilometre:
// every young track admits every detection of its class in the scene. A detection further than
// `max_distance` metres (BEV) from the track's predicted centre is inadmissible, however wide S.
// Infinite (the default) leaves the presets as published.
//
// Configuration: "max_distance" (metres, > 0) in the similarity's object.

#include <algorithm>
#include <limits>

#include "trackers/config/config_node.hpp"

namespace motbench {

struct DistanceBound {
  double max_distance = std::numeric_limits<double>::infinity();

  bool excludes(double squared_bev_distance) const {
    return squared_bev_distance > max_distance * max_distance;
  }
  double cap(double gate) const { return std::min(gate, max_distance); }
};

DistanceBound distance_bound_of(const ConfigNode& node);

}  // namespace motbench
