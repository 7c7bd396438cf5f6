#include "trackers/similarity/mahalanobis.hpp"

#include <limits>

namespace motbench {

std::unique_ptr<Similarity> make_mahalanobis_similarity(const ConfigNode& node,
                                                        const MotionModel& motion) {
  if (!motion.has_innovation())
    node.fail("type", "mahalanobis needs a Kalman motion model (innovation covariance)");
  const double threshold = node.number("threshold", 11.0, 0.0, std::numeric_limits<double>::max());
  return std::make_unique<MahalanobisSimilarity>(threshold, detection_noise_of(node));
}

}  // namespace motbench
