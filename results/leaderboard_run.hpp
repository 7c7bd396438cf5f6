#pragma once
// LeaderboardRun: the main job — every preset (and every tuned study beside them) on every
// available (dataset, detection source) of a split, tracked and evaluated on the parallel runner,
// collected into a Leaderboard, with the run's description (configurations, data, protocol,
// version, threads) for run.json.

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/datasets/dataset_profile.hpp"
#include "core/eval/protocol.hpp"
#include "optim/parallel_runner.hpp"
#include "results/leaderboard.hpp"

namespace motbench {

// `--results NAME=DIR[@DATASET/SOURCE]`: a row NAME read from DIR on the board of that dataset
// and source, or without them on every board all of whose sequences have a file in DIR.
struct ResultsRow {
  std::string name, folder;
  std::string dataset, source;  // both empty: every board the folder covers

  // Parses the option's value; InputError naming `option` when it is not of that form.
  static ResultsRow parse(const std::string& value, const std::string& option = "--results");
};

struct LeaderboardPlan {
  std::vector<std::string> datasets;  // "synthetic", "kitti", "vod" or KITTI-layout folders
  // Tracker presets (catalogue names or .json files, external trackers too), in row order; a
  // row is named as the preset is given (a file by its path).
  std::vector<std::string> presets;
  std::string split = "val";
  std::string data_root;  // where kitti/ and vod/ are (find_data_root())
  // `motbench tune` output folders (results/leaderboard_study.hpp): each is a row
  // "tuned:<folder>" after the presets on the boards of its tuned_on dataset and detections.
  std::vector<std::string> tuned;
  // Folders of results any tracker already wrote (FOLDER/SEQ.txt), each a row after the
  // presets (and studies).
  std::vector<ResultsRow> results;
};

// The parameter set `preset` runs with on a source: the source's (the set of its score units,
// dataset_profile.hpp) when the preset has it; none ("") for a source of unknown units, and for
// a preset file or an external tracker (its thresholds are as its file gives them). Throws
// InputError when a catalogue preset has no set for the source's units rather than run it with
// thresholds in other units.
std::string params_for(const std::string& preset, const SourceProfile& source);

// The settings of one of a dataset profile's evaluations under its protocol (a leaderboard's).
EvalSettings evaluation_settings(const Protocol& protocol, const EvaluationProfile& e);

// `names` in the seed paper's order (ab3dmot, ab3dmot-mh, ab3dmot-all, castrack, simpletrack,
// centerpoint), then the others in their order.
std::vector<std::string> leaderboard_presets(const std::vector<std::string>& names);

// Datasets of `names` whose data is present (synthetic always), and a note for each skipped.
std::vector<std::string> available_datasets(const std::vector<std::string>& names,
                                            const std::string& data_root,
                                            std::vector<std::string>* skipped);

struct LeaderboardProgress {
  // Called once, with a label and the number of work units, before the units run.
  std::function<void(const std::string& label, std::size_t units)> start;
};

// Runs the plan: the boards of each dataset are those of its profile (its sources, each with the
// parameter set of its score units, and its evaluations). Returns nullopt when stopped.
// `run_info` receives the description of the run, with "notes" (what the profiles could not
// tell, e.g. a source of unknown score units) when there are any.
// Throws InputError before loading or tracking anything for a bad study folder, two folders of
// one name, a study tuned on a sequence of a board it would be shown on, a bad dataset.json, or
// a preset without the parameter set of a source's units (params_for).
std::optional<Leaderboard> run_leaderboard(const LeaderboardPlan& plan, const RunControl& control,
                                           const LeaderboardProgress& progress,
                                           nlohmann::ordered_json& run_info);

}  // namespace motbench
