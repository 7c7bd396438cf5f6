#pragma once
// TunedStudy: a `motbench tune` output folder (tracker.json, study.json) read as a leaderboard
// row "tuned:<folder>", checked up front so that bad input or tuning data on the board fails
// before any tracking.

#include <string>
#include <vector>

#include "results/leaderboard.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench {

struct TunedStudy {
  std::string folder;    // as given
  std::string name;      // "tuned:<folder base name>"
  TrackerConfig config;  // DIR/tracker.json, no parameter set layered
  TunedOn tuned_on;      // study.json's "tuned_on"
  bool offline = false;  // study.json's "offline", or the configuration has an offline filter
};

// Reads DIR/tracker.json and DIR/study.json. InputError naming the file and field for a missing
// file, a missing or ill-typed "tuned_on" (an object {"dataset": string, "detections": string,
// "sequences": [string, ...]} with at least one sequence), or an "offline" that is not a boolean.
TunedStudy read_tuned_study(const std::string& folder);

// Whether the study's row belongs on the board of (dataset, source).
bool shown_on(const TunedStudy& study, const std::string& dataset, const std::string& source);

// InputError naming the folder and the shared sequences when the study was tuned on a sequence
// of the board it is shown on (`board` names it, e.g. "synthetic / lidar, split val").
void check_not_tuned_on(const TunedStudy& study, const std::vector<std::string>& sequences,
                        const std::string& board);

}  // namespace motbench
