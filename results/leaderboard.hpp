#pragma once
// Leaderboard: evaluated (tracker, dataset, detection source, evaluation) cells turned into the
// per-class leaderboards (rows: trackers; columns: HOTA DetA AssA LocA MOTA MOTP IDSW IDF1),
// the seed paper's Table 4 (approach x detections) and Table 5 (association metric x class)
// layouts, and their files: leaderboard.md / .csv / .json and report.html.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/sim/sensor_model.hpp"

#include "core/datasets/dataset_profile.hpp"
#include "core/eval/evaluation.hpp"
#include "results/table.hpp"

namespace motbench {

// What a tuned row (a `motbench tune` study) was tuned on: study.json's "tuned_on".
struct TunedOn {
  std::string dataset;     // "kitti", "synthetic", ...
  std::string detections;  // the detection source, "pointrcnn", "lidar", ...
  std::vector<std::string> sequences;
  // Tuned on detections simulated by a model of this real source: shown on its boards.
  std::optional<sim::FittedOn> simulation_of = std::nullopt;
  // Classes for which the study chose a configuration given to it as it was (`tune
  // --candidates`), whose numbers were tuned elsewhere: (class, candidate), e.g. ("pedestrian",
  // "given:s_fp").
  std::vector<std::pair<std::string, std::string>> given = {};
  bool operator==(const TunedOn&) const = default;
};
// {"dataset", "detections", "sequences"[, "simulation_of": {"dataset", "detections"}][,
// "given": [{"class", "candidate"}, ...]]}, as leaderboard.json and run.json write it.
nlohmann::ordered_json to_json(const TunedOn& on);

struct LeaderboardCell {
  std::string tracker;     // preset name, or "tuned:<study folder>" for a tuned row
  std::string dataset;     // "synthetic", "kitti", "vod"
  std::string source;      // "labels", "lidar", "radar", "pointrcnn", "smurf"
  std::string split;       // "val"
  std::string evaluation;  // label of the evaluation setting, e.g. "3d-iou" or "2d-iou"
  std::vector<std::string> sequences;
  Evaluation result;
  std::size_t frames = 0;           // over the sequences
  std::optional<TunedOn> tuned_on;  // a tuned row's training data; none for a preset
  // The tracker filters tracks with later frames (an offline track filter): its row is shown
  // after the online rows and never marked best, as it competes under other rules.
  bool offline = false;
  // Classes of the evaluation the tracker's configuration does not track (they have no tracks),
  // so that no gain over a preset is claimed for them. Empty: it tracks every class.
  std::vector<Category> untracked;
  // The kind of sensor of the source (its dataset's profile): the seed paper's Table 4 and 5.
  SensorKind sensor = SensorKind::Other;
  // The parameter set a preset row ran with (its source's units); "" for other rows or none.
  std::string params;
};

struct Leaderboard {
  std::vector<LeaderboardCell> cells;  // in run order: dataset, source, evaluation, tracker
};

// A row's label in the tables: the tracker, then "(tuned on <dataset> <n> sequences)" for a
// tuned row and "(offline)" for an offline one ("(tuned on kitti 8 sequences; offline)").
std::string row_label(const LeaderboardCell& cell);

// The (dataset, source, evaluation) triples present, in run order.
struct BoardKey {
  std::string dataset, source, evaluation;
  bool operator==(const BoardKey&) const = default;
};

// The standard leaderboard columns (trackeval_layout): HOTA DetA AssA LocA MOTA MOTP IDSW IDF1.
std::vector<Column> leaderboard_columns();
// The eight leaderboard values of one class's metrics (fractions; IDSW a count).
std::vector<std::optional<double>> leaderboard_values(const ClassMetrics& m);

// "Label", "Lidar" or "Radar" for a cell's sensor kind (the seed paper's Table 4 rows); the
// source's name when the kind is Other.
std::string detection_kind(const LeaderboardCell& cell);

// One table per class (car, pedestrian, cyclist) and the class average, for one
// (dataset, source, evaluation); rows are trackers in run order, offline ones last and unranked
// (every table below orders and ranks rows so).
std::vector<Table> per_class_tables(const Leaderboard& lb, const std::string& dataset,
                                    const std::string& source, const std::string& evaluation);
// AB3DMOT's layout (ab3dmot_layout) per class, for a board whose cells were evaluated with its
// metrics (KITTI's 3d-iou boards); empty otherwise.
std::vector<Table> ab3dmot_tables(const Leaderboard& lb, const BoardKey& key);
// HOTA per class and the class average, rows trackers: what the terminal shows at the end.
Table class_hota_table(const Leaderboard& lb, const BoardKey& key);
// Table 4: rows "tracker / Label|Lidar|Radar", columns HOTA DetA AssA MOTA MOTP (class
// average) for one dataset and evaluation. Empty when the dataset has one kind of detections.
Table table4(const Leaderboard& lb, const std::string& dataset, const std::string& evaluation);
// Table 5: rows "IoU|Mahalanobis|A-LL / class" from the trackers ab3dmot, ab3dmot-mh and
// ab3dmot-all on the dataset's radar source. Empty when those trackers or a radar source are
// missing.
Table table5(const Leaderboard& lb, const std::string& dataset, const std::string& evaluation);

std::vector<BoardKey> board_keys(const Leaderboard& lb);
// The cells of one board in row order: run order, offline rows after the online ones.
std::vector<const LeaderboardCell*> board_cells(const Leaderboard& lb, const BoardKey& key);

std::string leaderboard_markdown(const Leaderboard& lb);
// One row per (dataset, source, split, evaluation, class, tracker) with the eight values.
std::string leaderboard_csv(const Leaderboard& lb);
nlohmann::ordered_json leaderboard_json(const Leaderboard& lb);
// A self-contained HTML page: every table, HOTA per tracker and class as bars, HOTA over alpha.
std::string leaderboard_html(const Leaderboard& lb, const nlohmann::ordered_json& run_info);

// Writes leaderboard.md, leaderboard.csv, leaderboard.json, report.html and run.json into
// `dir` (each atomically).
void write_leaderboard(const std::string& dir, const Leaderboard& lb,
                       const nlohmann::ordered_json& run_info);

}  // namespace motbench
