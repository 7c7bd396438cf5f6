#pragma once
// Objective: what a study optimises — the scores of a tracker configuration on a set of
// sequences of one class. It must be deterministic (the same configuration and sequences give
// the same scores), since studies cache and journal its results. The runner provides the real
// one (track + evaluate, sequences in parallel); tests use synthetic functions.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/eval/class_metrics.hpp"
#include "optim/scores.hpp"

namespace motbench {

using Objective =
    std::function<Scores(const nlohmann::json& config, const std::vector<std::string>& sequences)>;

// The same, per sequence: the class's metrics of each sequence in the order given (for
// bootstrap intervals over sequences).
using SequenceObjective = std::function<std::vector<ClassMetrics>(
    const nlohmann::json& config, const std::vector<std::string>& sequences)>;

}  // namespace motbench
