#include "optim/selection_rule.hpp"

#include <stdexcept>
#include <tuple>

#include "optim/tracking_objective.hpp"

namespace motbench {

SelectionOutcome one_standard_error_choice(std::span<const SelectionCandidate> candidates,
                                           Metric metric, const BootstrapSettings& settings) {
  if (candidates.empty()) throw std::invalid_argument("one_standard_error_choice: no candidate");
  const std::size_t n = candidates.front().per_sequence.size();
  for (const SelectionCandidate& c : candidates)
    if (c.per_sequence.empty() || c.per_sequence.size() != n)
      throw std::invalid_argument("one_standard_error_choice: candidate " + c.name + " has " +
                                  std::to_string(c.per_sequence.size()) + " sequences, " +
                                  candidates.front().name + " has " + std::to_string(n));

  SelectionOutcome out;
  for (const SelectionCandidate& c : candidates)
    out.scores.push_back(scores_of(combine_class_metrics(c.per_sequence)).get(metric));
  for (std::size_t c = 1; c < candidates.size(); ++c)
    if (out.scores[c] > out.scores[out.best]) out.best = c;

  out.standard_errors.assign(candidates.size(), 0.0);
  for (std::size_t c = 0; c < candidates.size(); ++c)
    if (c != out.best)
      out.standard_errors[c] = paired_bootstrap(candidates[out.best].per_sequence,
                                                candidates[c].per_sequence, metric, settings)
                                   .standard_error;

  // Lower complexity, then higher score, then lower index; the best is always within.
  auto key = [&](std::size_t c) { return std::tuple(candidates[c].complexity, -out.scores[c], c); };
  out.chosen = out.best;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const bool within = out.scores[out.best] - out.scores[c] <= out.standard_errors[c];
    if (within && key(c) < key(out.chosen)) out.chosen = c;
  }
  return out;
}

}  // namespace motbench
