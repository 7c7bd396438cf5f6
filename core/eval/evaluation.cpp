#include "core/eval/evaluation.hpp"

#include <tbb/parallel_for.h>

#include <stdexcept>

#include "core/eval/metric_registry.hpp"

namespace motbench {

ClassMetrics evaluate_sequence_class(const SequenceView& sequence, Category cls,
                                     const EvalSettings& settings) {
  // TrackEval's metrics share its preprocessing; they are skipped when none is reported.
  ClassMetrics out;
  if (reports_trackeval_metric(settings))
    out = evaluate_class_metrics(preprocess(sequence, cls, settings));
  if (settings.reports("samota")) out.samota = keep_samota(sequence, cls, settings.samota);
  return out;
}

SequenceMetrics evaluate_sequence(const SequenceView& sequence, const EvalSettings& settings,
                                  ClassOrder order) {
  SequenceMetrics out{std::string(sequence.name), sequence.num_frames(), {}};
  const std::size_t nc = settings.classes.size();
  out.classes.resize(nc);
  const auto one = [&](std::size_t c) {
    out.classes[c] = evaluate_sequence_class(sequence, settings.classes[c], settings);
  };
  if (order == ClassOrder::Parallel)
    tbb::parallel_for(std::size_t{0}, nc, one);
  else
    for (std::size_t c = 0; c < nc; ++c) one(c);
  return out;
}

Evaluation combine_sequences(const EvalSettings& settings, std::vector<SequenceMetrics> sequences) {
  Evaluation e;
  e.settings = settings;
  e.sequences = std::move(sequences);
  const std::size_t nc = settings.classes.size();
  for (const SequenceMetrics& s : e.sequences)
    if (s.classes.size() != nc)
      throw std::invalid_argument("combine_sequences: sequence " + s.name + " has " +
                                  std::to_string(s.classes.size()) + " classes, expected " +
                                  std::to_string(nc));
  // Classes side by side, each into its own slot (sAMOTA's passes make a class's combination
  // as costly as its evaluation).
  e.combined.resize(nc);
  tbb::parallel_for(std::size_t{0}, nc, [&](std::size_t c) {
    std::vector<ClassMetrics> parts;
    parts.reserve(e.sequences.size());
    for (const SequenceMetrics& s : e.sequences) parts.push_back(s.classes[c]);
    e.combined[c] = combine_class_metrics(parts);
  });
  e.class_averaged = average_class_metrics(e.combined);
  e.detection_averaged = detection_average_class_metrics(e.combined);
  return e;
}

Evaluation evaluate(std::span<const SequenceView> sequences, const EvalSettings& settings) {
  // One task per (sequence, class), each writing its own slot: no order dependence.
  const std::size_t nc = settings.classes.size();
  std::vector<SequenceMetrics> results(sequences.size());
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    results[i].name = std::string(sequences[i].name);
    results[i].num_frames = sequences[i].num_frames();
    results[i].classes.resize(nc);
  }
  tbb::parallel_for(std::size_t{0}, sequences.size() * nc, [&](std::size_t k) {
    const std::size_t i = k / nc, c = k % nc;
    results[i].classes[c] = evaluate_sequence_class(sequences[i], settings.classes[c], settings);
  });
  return combine_sequences(settings, std::move(results));
}

}  // namespace motbench
