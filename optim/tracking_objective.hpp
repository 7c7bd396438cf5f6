#pragma once
// TrackingObjective: the real Objective of a study — a tracker configuration tracked and
// evaluated for one class on named sequences of a dataset, through run_configurations (the
// sequences in parallel on the runner's arena). The sequences are loaded once and shared by the
// objectives of every class; scores are those `motbench eval` reports (HOTA = mean over alpha).

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/eval/evaluation.hpp"
#include "optim/parallel_runner.hpp"
#include "optim/scores.hpp"

namespace motbench {

// Thrown by an objective when the run's stop flag was set (Ctrl-C) before its evaluation
// finished: what was evaluated before is in the journal.
struct TrackingStopped : std::runtime_error {
  TrackingStopped() : std::runtime_error("stopped before the evaluation finished") {}
};

// Every sequence a study may evaluate, with the detection source tracked and the evaluation
// settings (protocol and similarity; classes are set per objective).
struct TrackingData {
  std::vector<Sequence> sequences;
  std::string source;
  EvalSettings evaluation;
  FileConvention convention = FileConvention::KittiCamera;  // the dataset's
};

// Loads `names` (each once, in parallel) with detection source `source`. Nothing when stopped.
std::optional<std::shared_ptr<const TrackingData>> load_tracking_data(
    const Dataset& dataset, std::vector<std::string> names, const std::string& source,
    const EvalSettings& evaluation, const RunControl& control);

class TrackingObjective {
 public:
  TrackingObjective(std::shared_ptr<const TrackingData> data, Category cls, RunControl control);

  // Tracks `cls` of `sequences` (names of loaded sequences, in the order given) with `config`
  // (a resolved tracker configuration, used as the only layer). Throws InputError for an
  // unknown sequence or a bad configuration, TrackingStopped when stopped. An external
  // tracker's failure is a failed Scores (Scores::failure), so a study records it and goes on.
  Scores operator()(const nlohmann::json& config, const std::vector<std::string>& sequences) const;
  // The class's metrics of each sequence, in the order given (for bootstrap intervals).
  // Throws ExternalTrackerFailure.
  std::vector<ClassMetrics> per_sequence(const nlohmann::json& config,
                                         const std::vector<std::string>& sequences) const;

 private:
  Evaluation evaluation(const nlohmann::json& config,
                        const std::vector<std::string>& sequences) const;

  struct Subsets;  // the loaded sequences of each list of names asked for, built once
  std::shared_ptr<const TrackingData> data_;
  std::shared_ptr<Subsets> subsets_;
  Category cls_;
  RunControl control_;
};

}  // namespace motbench
