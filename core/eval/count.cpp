#include "core/eval/count.hpp"

namespace motbench {

namespace {

constexpr FieldKind kCount = FieldKind::Count;
constexpr Combination kSummed = Combination::Summed;

constexpr FieldOf<Count> kFields[] = {
    stored_field<Count, &Count::gt_dets>(
        {"num_gt_dets", kCount, kSummed, true, false, "gt detections kept"}),
    stored_field<Count, &Count::tracker_dets>(
        {"num_tracker_dets", kCount, kSummed, true, false, "tracker detections kept"}),
    stored_field<Count, &Count::gt_ids>(
        {"num_gt_ids", kCount, kSummed, true, false, "gt ids kept"}),
    stored_field<Count, &Count::tracker_ids>(
        {"num_tracker_ids", kCount, kSummed, true, false, "tracker ids kept"}),
};

}  // namespace

MetricTable<Count> count_table() {
  return {"count", "TrackEval's Count: detections and ids of each side after preprocessing",
          kFields};
}

Count evaluate_count(const ClassSequenceData& data) {
  return Count{data.num_tracker_dets, data.num_gt_dets, data.num_tracker_ids, data.num_gt_ids};
}

Count combine_count(std::span<const Count> parts) {
  Count r;
  for (const Count& p : parts) {
    r.tracker_dets += p.tracker_dets, r.gt_dets += p.gt_dets;
    r.tracker_ids += p.tracker_ids, r.gt_ids += p.gt_ids;
  }
  return r;
}

}  // namespace motbench
