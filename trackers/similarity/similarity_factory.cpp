#include "trackers/similarity/similarity_factory.hpp"

#include "trackers/config/component_table.hpp"
#include "trackers/similarity/aggregated_pairwise_cost.hpp"
#include "trackers/similarity/association_log_likelihood.hpp"
#include "trackers/similarity/center_distance.hpp"
#include "trackers/similarity/confidence_weighted_distance.hpp"
#include "trackers/similarity/detection_velocity_distance.hpp"
#include "trackers/similarity/distance_bounded_similarity.hpp"
#include "trackers/similarity/mahalanobis.hpp"
#include "trackers/similarity/overlap_similarity.hpp"

namespace motbench {

namespace {

template <OverlapKind K>
std::unique_ptr<Similarity> overlap(const ConfigNode& node, const MotionModel&) {
  return make_overlap_similarity(K, node);
}

template <bool ThreeD>
std::unique_ptr<Similarity> center_distance(const ConfigNode& node, const MotionModel&) {
  return make_center_distance_similarity(ThreeD, node);
}

std::unique_ptr<Similarity> confidence_weighted_distance(const ConfigNode& node,
                                                         const MotionModel&) {
  return make_confidence_weighted_distance(node);
}

}  // namespace

std::unique_ptr<Similarity> make_similarity(const ConfigNode& node, const MotionModel& motion) {
  using Maker = ComponentMaker<Similarity, const MotionModel&>;
  static constexpr Maker kTable[] = {
      {"iou_3d", &overlap<OverlapKind::Iou3d>},
      {"bev_iou", &overlap<OverlapKind::BevIou>},
      {"giou_3d", &overlap<OverlapKind::Giou3d>},
      {"bev_giou", &overlap<OverlapKind::BevGiou>},
      {"center_distance_bev", &center_distance<false>},
      {"center_distance_3d", &center_distance<true>},
      {"mahalanobis", &make_mahalanobis_similarity},
      {"aggregated_pairwise_cost", &make_aggregated_pairwise_cost},
      {"association_log_likelihood", &make_association_log_likelihood},
      {"detection_velocity_distance", &make_detection_velocity_distance},
      {"confidence_weighted_distance", &confidence_weighted_distance},
  };
  // Read before the component, which rejects keys nobody read.
  const double max_distance = max_distance_of(node);
  return bound_by_distance(make_component(kTable, "similarity", node, motion), max_distance);
}

}  // namespace motbench
