#pragma once
// Identity: TrackEval's identity metrics for one class (IDF1, IDR, IDP from the best one-to-one
// matching of whole gt and tracker trajectories) for one sequence, and combined.

#include <span>

#include "core/eval/class_sequence_data.hpp"
#include "core/eval/metric_field.hpp"

namespace motbench {

struct Identity {
  double idtp = 0, idfn = 0, idfp = 0;  // counts
  double idf1 = 0, idr = 0, idp = 0;
};

// `threshold`: the similarity a detection pair needs to count for its trajectories (0.5).
Identity evaluate_identity(const ClassSequenceData& data, double threshold = 0.5);
Identity combine_identity(std::span<const Identity> parts);
Identity average_identity(std::span<const Identity> classes);
// Its fields, with TrackEval's names, in the order of its output.
MetricTable<Identity> identity_table();

}  // namespace motbench
