#pragma once
// The similarity components by configuration "type": iou_3d, bev_iou, giou_3d, bev_giou,
// center_distance_bev, center_distance_3d, mahalanobis, association_log_likelihood, ...
// Some need the class's motion model (its innovation covariance). Any of them takes
// "max_distance", a physical bound on its gate (distance_bounded_similarity.hpp).

#include <memory>

#include "trackers/config/config_node.hpp"
#include "trackers/prediction/motion_model.hpp"
#include "trackers/similarity/similarity.hpp"

namespace motbench {

std::unique_ptr<Similarity> make_similarity(const ConfigNode& node, const MotionModel& motion);

}  // namespace motbench
