#pragma once
// The folder `motbench tune` writes from its outcomes: for a preset's numbers study.json,
// params.json, tracker.json, summary.md, convergence.svg and report.html; for the pipeline
// search study.json, report.html, tracker.json and summary.md. Each file is written atomically.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/sim/sensor_model.hpp"
#include "optim/pipeline_tuning.hpp"
#include "optim/tuning.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench {

// Where a study ran, as its files record it.
struct StudyOrigin {
  std::string dataset, detections;
  std::string train_split;         // the training split as asked for: a split or sequence list
  std::vector<std::string> train;  // its sequences
  double wall_seconds = 0;         // of the whole command
  // The real source the tuned detections simulate (the folder's dataset.json says so).
  std::optional<sim::FittedOn> simulation_of = std::nullopt;
  // Pipeline search: the given configurations ({"candidate", "file", "tuned_on"}), written as
  // study.json's "given".
  nlohmann::json given = nlohmann::json::array();

  // {"dataset", "detections", "sequences"} and, for a simulation, "simulation_of":
  // {"dataset", "detections"}.
  nlohmann::json tuned_on() const;
};

// A preset's study: `preset` is the configuration tuned (its defaults and name), `params` what
// was layered on it, for the description (the parameter set, '' none, and any config layer).
// Returns the paths that several classes tuned to different values (params.json and tracker.json
// hold the last class's value).
std::vector<std::string> write_tuning_folder(const std::string& folder,
                                             const std::vector<TuningOutcome>& outcomes,
                                             const TrackerConfig& preset, const std::string& params,
                                             const StudyOrigin& origin);

void write_pipeline_tuning_folder(const std::string& folder,
                                  const std::vector<PipelineTuningOutcome>& outcomes,
                                  const StudyOrigin& origin);

}  // namespace motbench
