#pragma once
// DetectionNoise: a measurement covariance per detection for the Mahalanobis and A-LL
// similarities, R_d = s_d R + C_d, from the detection's radar points and/or its score, in place
// of the motion model's one R (the seed paper's eq. 5 assumes a covariance per detection). The
// Kalman update keeps the model's R; only the association's S = H P H^T + R_d changes.
//
// Configuration ("detection_noise" in a mahalanobis or association_log_likelihood similarity):
//   from              "points" (default) | "score" | "points_and_score"
//   reference_points  a box of this many radar points keeps R's scale (default 4):
//                     s = reference_points / n, as the variance of a mean of n points
//   spread            add C = the points' (x, y) sample covariance / n to R's (x, y) block — the
//                     variance of their centroid (default true; needs two points with positions)
//   reference_score   a detection of this score keeps R's scale (default 0.5):
//                     s *= (reference_score / score)^score_power
//   score_power       (default 1)
//   min_scale, max_scale   bounds of s (default 0.25 and 4)
// A box without radar points (or without a radar summary: lidar, labels) takes s = 1 from the
// points part and no spread: it falls back to R.

#include <optional>

#include "core/data/sequence.hpp"
#include "trackers/config/config_node.hpp"
#include "trackers/prediction/motion_model.hpp"

namespace motbench {

struct DetectionNoise {
  bool from_points = true, from_score = false;
  double reference_points = 4;
  bool spread = true;
  double reference_score = 0.5, score_power = 1;
  double min_scale = 0.25, max_scale = 4;

  // s_d, within [min_scale, max_scale].
  double scale(const Detection& detection) const;
  // R_d - R for the model's diagonal R (`variance`): (s_d - 1) R + C_d.
  MeasurementCovariance extra(const Detection& detection, const MeasurementVector& variance) const;
};

// Reads the optional "detection_noise" object of a similarity's node.
std::optional<DetectionNoise> detection_noise_of(const ConfigNode& similarity);

}  // namespace motbench
