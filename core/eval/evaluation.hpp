#pragma once
// Evaluation of a set of sequences in memory: each sequence evaluated per class (in parallel,
// independently), then combined over sequences in the given order and over classes, so the
// result is the same whatever the number of threads.

#include <span>
#include <string>
#include <vector>

#include "core/eval/class_metrics.hpp"
#include "core/eval/protocol.hpp"

namespace motbench {

// One class of one sequence: the runner's unit of work.
ClassMetrics evaluate_sequence_class(const SequenceView& sequence, Category cls,
                                     const EvalSettings& settings);

// One sequence, every class of the settings (in their order).
struct SequenceMetrics {
  std::string name;
  std::size_t num_frames = 0;
  std::vector<ClassMetrics> classes;  // parallel to EvalSettings::classes
};

// Classes one after another (the unit a benchmark or a worker thread measures), or side by
// side (oneTBB; each class fills its own slot, so the result is the same).
enum class ClassOrder { Serial, Parallel };

SequenceMetrics evaluate_sequence(const SequenceView& sequence, const EvalSettings& settings,
                                  ClassOrder order = ClassOrder::Serial);

struct Evaluation {
  EvalSettings settings;
  std::vector<SequenceMetrics> sequences;  // in input order
  std::vector<ClassMetrics> combined;      // per class, over all sequences
  ClassMetrics class_averaged;             // TrackEval's cls_comb_cls_av
  ClassMetrics detection_averaged;         // TrackEval's cls_comb_det_av
};

// Combines already evaluated sequences (all with the settings' classes), in their order.
Evaluation combine_sequences(const EvalSettings& settings, std::vector<SequenceMetrics> sequences);

// Evaluates and combines; sequences are evaluated in parallel (oneTBB).
Evaluation evaluate(std::span<const SequenceView> sequences, const EvalSettings& settings);

}  // namespace motbench
