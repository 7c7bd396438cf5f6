#include "trackers/similarity/distance_bound.hpp"

namespace motbench {

DistanceBound distance_bound_of(const ConfigNode& node) {
  DistanceBound bound;
  if (node.has("max_distance")) bound.max_distance = node.number("max_distance", 0, 1e-6, 1e9);
  return bound;
}

}  // namespace motbench
