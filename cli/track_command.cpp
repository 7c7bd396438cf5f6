// `motbench track`: runs a tracker configuration (preset + params + config file) over the
// sequences of a dataset and writes KITTI-format results, one file per sequence with every class.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/option_lists.hpp"
#include "cli/terminal.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "optim/distributed/bytes.hpp"
#include "optim/distributed/cluster.hpp"
#include "trackers/config/preset_catalog.hpp"
#include "trackers/sequence_tracking.hpp"

namespace motbench::cli {

namespace {

namespace fs = std::filesystem;

struct TrackOptions {
  std::string dataset = "synthetic", detections, preset, params, config, split = "val", out;
  std::vector<std::string> sequences;
  int threads = 0;
  bool print_config = false, list_presets = false;
};

void list_presets() {
  const std::vector<std::string> sets = params_names();
  std::size_t width = 12;
  for (const std::string& name : preset_names()) width = std::max(width, name.size());
  for (const std::string& name : preset_names()) {
    const auto json = nlohmann::json::parse(*preset_json(name));
    std::vector<std::string> with;
    for (const std::string& set : sets)
      if (has_params(set, name)) with.push_back(set);
    fmt::print("{:<{}}{}\n{:<{}}params: {}\n", name, width + 2, json.value("description", ""), "",
               width + 2,
               with.empty() ? std::string("none") : fmt::format("{}", fmt::join(with, ", ")));
  }
}

void run(const TrackOptions& o) {
  if (o.list_presets) {
    list_presets();
    return;
  }
  if (o.preset.empty()) throw UsageError("track: give --preset NAME (see --list-presets)");
  const TrackerConfig config = load_tracker_config(o.preset, o.params, o.config);
  check_runnable(config);  // configuration errors surface before any work
  if (o.print_config) {
    fmt::print("{}\n", config.resolved().dump(2));
    if (o.out.empty()) return;
  }
  if (o.out.empty()) throw UsageError("track: give --out DIR (or --print-config)");

  const std::unique_ptr<Dataset> dataset = open_dataset(o.dataset, find_data_root());
  const std::string source = o.detections.empty() ? default_source(*dataset) : o.detections;
  std::vector<std::string> names = o.sequences;
  if (names.empty()) {
    for (const std::string& s : dataset->sequences(o.split)) {
      if (dataset->has_detections(s, source))
        names.push_back(s);
      else
        fmt::print(stderr, "motbench: warning: sequence {} has no '{}' detections, skipped\n", s,
                   source);
    }
    if (names.empty())
      throw InputError(
          o.dataset, "", "--detections",
          fmt::format("no sequence of split '{}' has '{}' detections", o.split, source));
  }
  fs::create_directories(o.out);

  install_stop_handler();
  Progress progress("track " + config.name());
  RunControl control;
  control.threads = o.threads;
  control.stop = &stop_flag();
  control.progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };
  // In an MPI job the sequences are spread over the ranks; rank 0 writes every file, its own as
  // they are tracked, the others' as their text arrives.
  const Cluster& cluster = Cluster::world();
  const auto path_of = [&](std::size_t i) {
    return (fs::path(o.out) / (names[i] + ".txt")).string();
  };
  const SpreadResult tracked = run_spread(
      assign_ranks(std::vector<double>(names.size(), 1.0), cluster.size()),
      [&](std::size_t i) {
        const Sequence sequence = dataset->load(names[i], {source});
        const PerFrame<TrackedObject> out =
            track_sequence(config, sequence, source, dataset->convention());
        std::string text = format_tracking_results(out, dataset->convention());
        std::size_t rows = 0;
        for (const auto& f : out) rows += f.size();
        ByteWriter result;
        result.put<std::uint64_t>(out.size());
        result.put<std::uint64_t>(rows);
        if (cluster.is_root())
          write_file_atomically(path_of(i), text);
        else
          result.put_string(text);
        return result.take();
      },
      control, fmt::format("{}|{}|{}", config.name(), source, fmt::join(names, ",")));
  progress.finish();
  if (!tracked.complete) throw std::runtime_error("stopped before every sequence was tracked");
  std::size_t total_frames = 0, total_rows = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    ByteReader in(tracked.results[i]);
    total_frames += in.get<std::uint64_t>();
    total_rows += in.get<std::uint64_t>();
    if (!in.at_end()) write_file_atomically(path_of(i), in.get_string());
  }
  fmt::print("{}: {} sequences, {} frames, {} rows written to {}\n", config.name(), names.size(),
             total_frames, total_rows, o.out);
}

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    if (end > start) out.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

void add_track_command(CLI::App& app) {
  auto opts = std::make_shared<TrackOptions>();
  auto sequences = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "track",
      "Track the detections of a dataset with a tracker configuration and write KITTI tracking\n"
      "results, OUT/SEQ.txt per sequence (18 columns, score last; every class in one file, track\n"
      "ids unique), ready for 'motbench eval'. The configuration is layered: the preset, then\n"
      "--params (a parameter set per dataset and detector), then --config (your JSON file).\n"
      "Configuration errors name the JSON path and exit 2.\n"
      "Example: motbench track --dataset kitti --detections pointrcnn --preset ab3dmot "
      "--params kitti-pointrcnn --split val --out out/ab3dmot");
  cmd->add_option("--dataset", opts->dataset, kDatasetHelp);
  cmd->add_option("--detections", opts->detections,
                  "Detection source (kitti: pointrcnn; vod: smurf; synthetic: radar, lidar; any: "
                  "labels, results:DIR). Default: the dataset's first source");
  cmd->add_option("--preset", opts->preset,
                  "Preset name (see --list-presets), a preset .json, or an external tracker's "
                  ".json (a definition with a \"command\"; README, External trackers)");
  cmd->add_option(
      "--params", opts->params,
      "Parameter set (kitti-pointrcnn, vod-smurf) or a .json file overriding the preset");
  cmd->add_option("--config", opts->config, "Your JSON layer on top (same form as a preset)");
  cmd->add_option("--split", opts->split, "Split of the dataset (default val)");
  cmd->add_option("--sequences", *sequences, "Comma-separated sequences instead of the split's");
  cmd->add_option("--threads", opts->threads, "Sequences tracked in parallel (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", opts->out, "Output folder (created; files written atomically)");
  cmd->add_flag("--print-config", opts->print_config,
                "Print the resolved configuration (JSON, one full pipeline per class); without "
                "--out nothing is tracked");
  cmd->add_flag("--list-presets", opts->list_presets,
                "List the presets with their description and parameter sets");
  cmd->callback([opts, sequences] {
    opts->sequences = split_list(*sequences);
    run(*opts);
  });
}

}  // namespace motbench::cli
