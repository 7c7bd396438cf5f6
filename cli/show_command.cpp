// `motbench show`: one sequence seen from above — ground truth, detections, one tracker or two
// side by side and the evaluator's verdict on every object — written as one HTML page.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/evaluation_options.hpp"
#include "cli/option_lists.hpp"
#include "core/data/kitti_layout_dataset.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "results/sequence_view.hpp"
#include "trackers/sequence_tracking.hpp"

namespace motbench::cli {

namespace {

namespace fs = std::filesystem;

// Where one panel's tracks come from: a folder of results, or a configuration run here.
struct TrackerSource {
  std::string dir, preset, params, config;
  bool given() const { return !dir.empty() || !preset.empty(); }
};

struct ShowOptions {
  std::string dataset = "synthetic", data, detections, sequence, classes, out = "view.html";
  TrackerSource tracker, compare;
  EvaluationOptions evaluation;
};

// The tracker's rows of the sequence: read from DIR/SEQ.txt in the dataset's convention (boxes
// as in memory: the protocol's camera-frame rounding is applied by the evaluation), or tracked.
ViewedTracker load_tracks(const TrackerSource& t, const Dataset& dataset, const Sequence& seq,
                          const std::string& source, const EvalSettings& settings) {
  if (!t.dir.empty()) {
    if (!fs::is_directory(t.dir)) throw InputError(t.dir, "", "--tracker", "not a folder");
    Protocol files = settings.protocol;
    files.camera_frame_decimals.reset();
    const std::string path = (fs::path(t.dir) / (seq.name + ".txt")).string();
    if (!fs::exists(path)) throw InputError(path, "", "--tracker", "no results for the sequence");
    return {fs::path(t.dir).filename().string(), read_tracker_file(path, files, seq.num_frames())};
  }
  const TrackerConfig config = load_tracker_config(t.preset, t.params, t.config);
  check_runnable(config);
  return {config.name(), track_sequence(config, seq, source, dataset.convention())};
}

// The options that chose a panel's tracks; `prefix` is "" or "compare-".
void append_source(std::string& s, const TrackerSource& t, const std::string& prefix) {
  if (!t.dir.empty())
    s += fmt::format(" --{}", prefix.empty() ? "tracker " + t.dir : "compare " + t.dir);
  if (!t.preset.empty()) s += fmt::format(" --{}preset {}", prefix, t.preset);
  if (!t.params.empty()) s += fmt::format(" --{}params {}", prefix, t.params);
  if (!t.config.empty()) s += fmt::format(" --{}config {}", prefix, t.config);
}

// The page shows how it was made; rebuilt from the options so the bytes do not depend on how
// the command was spelt.
std::string command_line(const ShowOptions& o, const std::string& source) {
  std::string s = fmt::format("motbench show --dataset {} --detections {} --sequence {}", o.dataset,
                              source, o.sequence);
  append_source(s, o.tracker, "");
  append_source(s, o.compare, "compare-");
  if (!o.classes.empty()) s += " --class " + o.classes;
  return s;
}

void run(const ShowOptions& o) {
  if (o.tracker.dir.empty() == o.tracker.preset.empty())
    throw UsageError("show: give one of --tracker DIR or --preset NAME");
  if (!o.compare.dir.empty() && !o.compare.preset.empty())
    throw UsageError("show: give one of --compare DIR or --compare-preset NAME");
  const auto start = std::chrono::steady_clock::now();
  const std::string data_root = o.data.empty() ? find_data_root() : o.data;
  const std::unique_ptr<Dataset> dataset = open_dataset(o.dataset, data_root);
  const std::string source = o.detections.empty() ? default_source(*dataset) : o.detections;
  if (o.sequence.empty()) throw UsageError("show: give --sequence NAME");
  if (!dataset->has_detections(o.sequence, source))
    throw InputError(o.dataset, o.sequence, "--detections",
                     fmt::format("sequence {} has no '{}' detections", o.sequence, source));
  const Sequence seq = dataset->load(o.sequence, {source});

  SequenceViewPage page;
  page.settings = evaluation_settings(o.evaluation, dataset->protocol());
  page.settings.protocol.convention = dataset->convention();
  if (!o.classes.empty()) page.settings.classes = class_list(o.classes, "--class");
  page.title = fmt::format("{} {} {}", o.dataset, source, o.sequence);
  page.command = command_line(o, source);
  page.sequence = &seq;
  page.source = source;
  page.trackers.push_back(load_tracks(o.tracker, *dataset, seq, source, page.settings));
  if (o.compare.given())
    page.trackers.push_back(load_tracks(o.compare, *dataset, seq, source, page.settings));
  if (const auto root = files_root(*dataset)) {  // a radar/SEQ.json beside its files
    const fs::path radar = fs::path(*root) / "radar" / (o.sequence + ".json");
    if (fs::exists(radar)) page.radar = read_radar_points(radar.string(), seq.num_frames());
  }
  const std::string html = sequence_view_html(page);
  write_file_atomically(o.out, html);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("wrote {} ({} frames, {:.1f} KB{}) in {:.2f} s\n", o.out, seq.num_frames(),
             static_cast<double>(html.size()) / 1024,
             page.radar.empty() ? "" : ", with radar points", seconds);
}

void add_source_options(CLI::App& cmd, TrackerSource& t, const std::string& prefix) {
  const std::string p = prefix.empty() ? "" : prefix + "-";
  cmd.add_option("--" + p + "params", t.params,
                 "With --" + p + "preset: parameter set (kitti-pointrcnn, vod-smurf) or .json");
  cmd.add_option("--" + p + "config", t.config, "With --" + p + "preset: your JSON layer on top");
}

}  // namespace

void add_show_command(CLI::App& app) {
  auto o = std::make_shared<ShowOptions>();
  auto* cmd = app.add_subcommand(
      "show",
      "Write one self-contained HTML page (no network; open it from disk) showing a sequence\n"
      "from above, frame by frame: ground truth, detections (score as opacity), the tracks with\n"
      "their ids and trails, range rings and the ego vehicle, radar points with their Doppler\n"
      "where the dataset has them (radar/SEQ.json), and the evaluation's verdict on every object\n"
      "(CLEAR's matching at alpha 0.5: true positive, false positive, missed, ID switch),\n"
      "listed per frame. A slider, play / pause and the arrow keys move through the frames; a\n"
      "timeline of FP / FN / IDSW per frame jumps to a frame on click. With --compare or\n"
      "--compare-preset, two trackers side by side on the same view.\n"
      "Example: motbench show --dataset kitti --detections pointrcnn --sequence 0001 "
      "--preset ab3dmot --params kitti-pointrcnn --compare-preset castrack --class car");
  cmd->add_option("--dataset", o->dataset, kDatasetHelp);
  add_data_root_option(*cmd, o->data);
  cmd->add_option("--detections", o->detections,
                  "Detection source drawn and tracked (default: the dataset's first source)");
  cmd->add_option("--sequence", o->sequence, "The sequence to show")->required();
  cmd->add_option("--tracker", o->tracker.dir,
                  "Folder of KITTI tracking results (DIR/SEQ.txt) to show");
  cmd->add_option("--preset", o->tracker.preset,
                  "Instead of --tracker: a preset (or preset / external tracker .json) run here");
  add_source_options(*cmd, o->tracker, "");
  cmd->add_option("--compare", o->compare.dir, "A second results folder, shown beside the first");
  cmd->add_option("--compare-preset", o->compare.preset, "A second preset, shown beside the first");
  add_source_options(*cmd, o->compare, "compare");
  cmd->add_option("--class", o->classes,
                  "Comma-separated classes shown and evaluated (default car,pedestrian,cyclist)");
  add_evaluation_options(*cmd, o->evaluation);
  cmd->add_option("--out", o->out, "The HTML file (default view.html; written atomically)");
  cmd->callback([o] { run(*o); });
}

}  // namespace motbench::cli
