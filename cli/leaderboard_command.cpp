// `motbench leaderboard`: the main job — every preset (and any tuned study) on every available
// dataset and detection source, per-class HOTA leaderboards, the seed paper's Table 4 / Table 5
// layouts, report.html.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/option_lists.hpp"
#include "cli/terminal.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/io/text_file.hpp"
#include "results/ego_motion_board.hpp"
#include "results/leaderboard_gain.hpp"
#include "results/leaderboard_run.hpp"
#include "trackers/config/preset_catalog.hpp"

namespace motbench::cli {

namespace {

struct LeaderboardOptions {
  std::string datasets = "all";
  std::string presets = "all";
  std::string split = "val";
  std::string out = "out/leaderboard";
  std::string data;
  std::vector<std::string> tuned, results;
  int threads = 0;
  bool ego_motion_board = false;
  double ego_translation_noise = 0.05, ego_yaw_noise = 0.002;
};

// The seed paper's Table 3 on the synthetic benchmark: OUT/ego_motion.md and .json, printed.
void write_ego_motion_board(const LeaderboardOptions& o, const LeaderboardPlan& plan,
                            RunControl control) {
  EgoMotionBoardOptions board;
  board.split = o.split;
  board.translation_noise = o.ego_translation_noise;
  board.yaw_noise = o.ego_yaw_noise;
  board.presets.clear();
  for (const std::string& p : plan.presets)
    if (preset_json(p)) board.presets.push_back(p);  // catalogue presets: they have parameter sets
  if (board.presets.empty()) throw UsageError("--ego-motion-board: no catalogue preset to run");
  Progress bar("ego-motion board");
  control.progress = [&](std::size_t done, std::size_t total) { bar.update(done, total); };
  const std::optional<Table> t = run_ego_motion_board(board, control);
  bar.finish();
  if (!t) throw UsageError("interrupted");
  write_file_atomically((std::filesystem::path(o.out) / "ego_motion.md").string(),
                        to_markdown(*t) + "\n");
  write_file_atomically((std::filesystem::path(o.out) / "ego_motion.json").string(),
                        to_json(*t).dump(2) + "\n");
  fmt::print("{}\nwrote {}/ego_motion.md, ego_motion.json\n", to_markdown(*t), o.out);
}

void run(const LeaderboardOptions& o) {
  install_stop_handler();
  LeaderboardPlan plan;
  plan.data_root = o.data.empty() ? find_data_root() : o.data;
  plan.split = o.split;
  plan.presets = o.presets == "all" ? leaderboard_presets(preset_names()) : comma_list(o.presets);
  std::vector<std::string> skipped;
  const std::vector<std::string> wanted =
      o.datasets == "all" ? builtin_dataset_names() : comma_list(o.datasets);
  plan.datasets = available_datasets(wanted, plan.data_root, &skipped);
  for (const std::string& t : o.tuned)
    for (const std::string& folder : comma_list(t)) plan.tuned.push_back(folder);
  for (const std::string& r : o.results) plan.results.push_back(ResultsRow::parse(r));
  for (const std::string& s : skipped) fmt::print(stderr, "motbench: skipped {}\n", s);
  if ((plan.presets.empty() && plan.tuned.empty() && plan.results.empty()) || plan.datasets.empty())
    throw UsageError("nothing to run: no preset or no available dataset");

  std::unique_ptr<Progress> bar;
  RunControl control{o.threads, &stop_flag(), {}};
  LeaderboardProgress progress;
  progress.start = [&](const std::string& label, std::size_t) {
    bar = std::make_unique<Progress>(label);
  };
  control.progress = [&](std::size_t done, std::size_t total) {
    if (bar) bar->update(done, total);
  };
  nlohmann::ordered_json run_info;
  const auto board = run_leaderboard(plan, control, progress, run_info);
  bar.reset();
  if (!board) {
    fmt::print(stderr, "motbench: leaderboard stopped; nothing written\n");
    throw UsageError("interrupted");
  }
  if (run_info.contains("notes"))
    for (const auto& note : run_info["notes"])
      fmt::print(stderr, "motbench: note: {}\n", note.get<std::string>());
  // A study tuned on data this run does not show has no row; say so rather than drop it quietly.
  if (run_info.contains("tuned"))
    for (const auto& study : run_info["tuned"]) {
      const std::string name = study["name"].get<std::string>();
      if (std::none_of(board->cells.begin(), board->cells.end(),
                       [&](const LeaderboardCell& c) { return c.tracker == name; }))
        fmt::print(stderr, "motbench: {} ({}) has no row: no board of {} / {} in this run\n", name,
                   study["folder"].get<std::string>(),
                   study["tuned_on"]["dataset"].get<std::string>(),
                   study["tuned_on"]["detections"].get<std::string>());
    }
  std::filesystem::create_directories(o.out);
  write_leaderboard(o.out, *board, run_info);
  for (const BoardKey& key : board_keys(*board)) {
    const Table t = class_hota_table(*board, key);
    fmt::print("{}\n", to_markdown(t));
    for (const std::string& line : preset_gain_lines(*board, key)) fmt::print("{}\n\n", line);
  }
  fmt::print(
      "\nwrote {0}/leaderboard.md, leaderboard.csv, leaderboard.json, report.html, run.json "
      "({1:.1f} s, {2} threads)\n",
      o.out, run_info["wall_seconds"].get<double>(), run_info["threads"].get<int>());
  if (o.ego_motion_board) write_ego_motion_board(o, plan, control);
}

}  // namespace

void add_leaderboard_command(CLI::App& app) {
  auto o = std::make_shared<LeaderboardOptions>();
  auto* cmd = app.add_subcommand(
      "leaderboard",
      "Track and evaluate every preset on every available (dataset, detection source) of a "
      "split and write per-class HOTA leaderboards (HOTA DetA AssA LocA MOTA MOTP IDSW IDF1), "
      "the seed paper's Table 4 (approach x Label/Lidar/Radar) and Table 5 (IoU / Mahalanobis / "
      "A-LL x class) layouts, report.html (tables and SVG charts, self-contained) and run.json "
      "(configurations, data, protocol, version, threads, wall time). Sources and evaluations "
      "come from each dataset's profile: synthetic labels/lidar/radar; kitti labels/pointrcnn; "
      "vod labels/smurf; a folder every source it has, with the score units its dataset.json "
      "declares (motbench simulate writes it). Presets use the parameter set of their source's "
      "score units (kitti-pointrcnn for logits: PointRCNN; vod-smurf for probabilities: SMURF, "
      "synthetic, labels); a catalogue preset without that set is refused (exit 2), and a "
      "source of unknown units runs the presets' own thresholds with a note. Each dataset is "
      "evaluated under its protocol: kitti with 2D IoU and with 3D IoU without the height rule, "
      "vod with BEV centre distance (d0 = 4 m), synthetic with 3D IoU and with BEV centre "
      "distance, a folder with its protocol's similarity. "
      "Studies of motbench tune join as rows tuned:FOLDER (--tuned); offline trackers are listed "
      "last and never marked best.");
  cmd->add_option("--datasets", o->datasets,
                  "comma-separated: synthetic, kitti, vod or KITTI-layout folders; 'all' = every "
                  "built-in dataset whose data is present")
      ->capture_default_str();
  cmd->add_option("--presets", o->presets,
                  "comma-separated preset names or .json files (built-in pipelines or external "
                  "trackers: a definition with a \"command\", see README), or 'all'; a row is "
                  "named as given")
      ->capture_default_str();
  cmd->add_option("--split", o->split, "split of every dataset (train, val, all)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  add_data_root_option(*cmd, o->data);
  cmd->add_option(
      "--tuned", o->tuned,
      "study folder written by motbench tune (repeatable or comma-separated): its "
      "tracker.json becomes the row tuned:FOLDER (its base name) on the boards of the dataset "
      "and detections of study.json's tuned_on (and, for a study of simulated detections, "
      "of the real source they simulate: tuned_on's simulation_of, marked 'tuned on a "
      "simulation of'); refused (exit 2) if tuned on a sequence such a board shows; an "
      "offline study is listed last, never bold");
  cmd->add_option("--results", o->results,
                  "NAME=DIR[@DATASET/SOURCE] (repeatable): results any tracker already wrote "
                  "(DIR/SEQ.txt, KITTI tracking format, the dataset's convention) as the row "
                  "NAME, on the board of DATASET/SOURCE, or without it on every board all of "
                  "whose sequences have a file in DIR");
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores)")->capture_default_str();
  cmd->add_flag(
      "--ego-motion-board", o->ego_motion_board,
      "also the seed paper's Table 3 on the synthetic benchmark (labels source, --split): "
      "each catalogue preset with the true ego motion, a stationary ego and poses "
      "estimated with noise; HOTA DetA AssA MOTA MOTP of the class average, in "
      "OUT/ego_motion.md and ego_motion.json");
  cmd->add_option("--ego-translation-noise", o->ego_translation_noise,
                  "noise of the estimated poses for --ego-motion-board, m per frame (random walk)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--ego-yaw-noise", o->ego_yaw_noise, "the same, rad per frame")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->callback([o] { run(*o); });
}

}  // namespace motbench::cli
