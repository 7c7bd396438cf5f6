#pragma once
// Count: how many detections and distinct ids each side has for one class after preprocessing
// (TrackEval's Count), per sequence and summed.

#include <span>

#include "core/eval/class_sequence_data.hpp"
#include "core/eval/metric_field.hpp"

namespace motbench {

struct Count {
  long tracker_dets = 0, gt_dets = 0, tracker_ids = 0, gt_ids = 0;
};

Count evaluate_count(const ClassSequenceData& data);
// Over sequences and over classes alike: sums.
Count combine_count(std::span<const Count> parts);
// Its fields, with TrackEval's names, in the order of its output.
MetricTable<Count> count_table();

}  // namespace motbench
