#pragma once
// Track-and-evaluate: the runner's unit of work — one tracker configuration, one sequence, one
// class: track that class's detections of one source and evaluate the class — and its fan-out
// over configurations × sequences × classes on the parallel runner. Units write only their own
// slot and are combined in a fixed order, so results never depend on the thread count.

#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/eval/evaluation.hpp"
#include "optim/parallel_runner.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench {

// One unit of work as a plain value; indices refer to the run's configurations and sequences,
// so units can be listed, serialised and spread over the ranks of an MPI job.
struct WorkUnit {
  std::size_t configuration = 0;
  std::size_t sequence = 0;
  Category cls = Category::Car;
};
nlohmann::json to_json(const WorkUnit& unit);

// Tracks class `cls` of `sequence` from detection source `source` with `config` (its class
// pipeline, or its external tracker) once and evaluates it under each of `evaluations` (one
// result each, in order). A class the configuration does not track has no tracks. Throws
// ExternalTrackerFailure when an external tracker fails.
// `convention` is the dataset's file convention, in which an external tracker reads and writes.
std::vector<ClassMetrics> track_and_evaluate(const TrackerConfig& config, const Sequence& sequence,
                                             const std::string& source, Category cls,
                                             std::span<const EvalSettings> evaluations,
                                             FileConvention convention);

// Class `cls` of rows already tracked, evaluated under each of `evaluations`.
std::vector<ClassMetrics> evaluate_class(const Sequence& sequence,
                                         const PerFrame<TrackedObject>& tracks, Category cls,
                                         std::span<const EvalSettings> evaluations);

// Loads the named sequences in parallel, each once, with those of the detection sources that
// the dataset has for it (View-of-Delft has SMURF detections for two clips only). Returns
// nullopt when stopped.
std::optional<std::vector<Sequence>> load_dataset_sequences(const Dataset& dataset,
                                                            const std::vector<std::string>& names,
                                                            const std::vector<std::string>& sources,
                                                            const RunControl& control);

struct RunRequest {
  std::span<const TrackerConfig> configurations;
  std::span<const Sequence> sequences;  // shared read-only by every unit
  std::string source;                   // detection source tracked
  std::vector<Category> classes;        // tracked and evaluated, in this order
  // Protocols and similarities each tracking is evaluated under (their class lists are
  // replaced by `classes`).
  std::vector<EvalSettings> evaluations;
  // The dataset's file convention (Dataset::convention()), in which external trackers read
  // detections and write results.
  FileConvention convention = FileConvention::KittiCamera;
};

// The units of a request in their fixed order: configuration, then sequence, then class.
std::vector<WorkUnit> work_units(const RunRequest& request);

// Result [configuration][evaluation]: sequences combined in request order, classes in the
// request's order. Returns nullopt when stopped before every unit ran. An external tracker
// that writes every class at once runs once per sequence, its rows shared by the class units;
// its failure is thrown as ExternalTrackerFailure (the first in unit order).
using RunResult = std::vector<std::vector<Evaluation>>;
std::optional<RunResult> run_configurations(const RunRequest& request, const RunControl& control);
// Several requests as one batch of units on the runner (no idle tail between requests); one
// RunResult per request, each identical to run_configurations of that request alone. In an MPI
// job (optim/distributed/cluster.hpp) every rank calls it alike: the units are spread over the
// ranks and every rank returns the same result, bit for bit the single process's.
std::optional<std::vector<RunResult>> run_requests(std::span<const RunRequest> requests,
                                                   const RunControl& control);

}  // namespace motbench
