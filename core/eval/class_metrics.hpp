#pragma once
// ClassMetrics: every metric family of one class — HOTA, CLEAR, Identity, Count and, when asked
// for, AB3DMOT's sAMOTA — for one sequence, or combined. This is the evaluator's unit of work: a
// plain value that combines with other sequences' values in a fixed order (the TrackEval families
// round-trip through JSON; sAMOTA's kept sequences do not, see samota.hpp).

#include <optional>
#include <span>

#include "core/eval/class_sequence_data.hpp"
#include "core/eval/clear.hpp"
#include "core/eval/count.hpp"
#include "core/eval/hota.hpp"
#include "core/eval/identity.hpp"
#include "core/eval/samota.hpp"

namespace motbench {

struct ClassMetrics {
  Hota hota;
  Clear clear;
  Identity identity;
  Count count;
  std::optional<Samota> samota;  // evaluated only when asked for (EvalSettings::metrics)
};

ClassMetrics evaluate_class_metrics(const ClassSequenceData& data);
// One class over sequences, in the order given (also TrackEval's detection average over classes).
ClassMetrics combine_class_metrics(std::span<const ClassMetrics> parts);
// TrackEval's class average: the mean of each score over classes.
ClassMetrics average_class_metrics(std::span<const ClassMetrics> classes);
// TrackEval's detection average: the classes combined like sequences. evaluate.py has no such
// average (its thresholds are per class), so it holds no sAMOTA.
ClassMetrics detection_average_class_metrics(std::span<const ClassMetrics> classes);

}  // namespace motbench
