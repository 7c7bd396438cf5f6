// `motbench data info`: a quick look at a dataset before tuning — splits, sequences, frames,
// ground-truth objects and tracks per class, detections per frame per class and score quantiles
// of each detection source.
#include <fmt/core.h>

#include <memory>

#include "cli/commands.hpp"
#include "cli/option_lists.hpp"
#include "cli/terminal.hpp"
#include "core/data/dataset_summary.hpp"
#include "core/datasets/dataset_catalogue.hpp"

namespace motbench::cli {

namespace {

struct DataInfoOptions {
  std::string dataset = "synthetic";
  std::string detections;  // comma-separated; empty = every source of the dataset
  std::string split = "all";
  std::string data;
};

void print_summary(const DatasetSummary& s, const DatasetProfile& profile) {
  fmt::print("dataset {}: convention {}, protocol {}\n", s.name, convention_name(s.convention),
             s.protocol);
  std::string splits;
  for (const auto& [name, n] : s.splits)
    splits += fmt::format("{}{} ({} sequences)", splits.empty() ? "" : ", ", name, n);
  fmt::print("splits: {}\n", splits);
  std::string names;
  for (const auto& n : s.sequences) names += (names.empty() ? "" : " ") + n;
  fmt::print("split {}: {} sequences, {} frames: {}\n\n", s.split, s.sequences.size(), s.frames,
             names);

  fmt::print("ground truth       objects   tracks\n");
  for (const auto& [category, count] : s.ground_truth)
    fmt::print("  {:<15}{:>9}{:>9}\n", category_name(category), count.objects, count.tracks);
  for (const SourceSummary& src : s.sources) {
    fmt::print("\ndetections {}: {} of {} sequences, {} frames\n", src.name, src.sequences,
               s.sequences.size(), src.frames);
    const SourceProfile source = profile.source(src.name);
    fmt::print("  score units: {} (parameter set {})\n", score_units_name(source.units),
               source.params.empty() ? "none" : source.params);
    if (src.classes.empty()) {
      fmt::print("  (no detections)\n");
      continue;
    }
    fmt::print(
        "  class          detections per-frame   score: min     10%  median     90%     max\n");
    for (const auto& [category, d] : src.classes) {
      const auto& q = d.score_quantiles;
      fmt::print("  {:<15}{:>10}{:>10.2f}      {:>8.3f}{:>8.3f}{:>8.3f}{:>8.3f}{:>8.3f}\n",
                 category_name(category), d.detections, d.per_frame, q[0], q[1], q[2], q[3], q[4]);
    }
  }
}

void run(const DataInfoOptions& o) {
  const std::string root = o.data.empty() ? find_data_root() : o.data;
  const std::unique_ptr<Dataset> dataset = open_dataset(o.dataset, root);
  const std::vector<std::string> sources =
      o.detections.empty() ? dataset->detection_sources() : comma_list(o.detections);
  Progress progress("reading " + dataset->name());
  const DatasetSummary summary =
      summarize_dataset(*dataset, o.split, sources,
                        [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  progress.finish();
  const DatasetProfile profile = dataset_profile(o.dataset, *dataset);
  print_summary(summary, profile);
  for (const std::string& note : profile.notes) fmt::print(stderr, "motbench: note: {}\n", note);
}

}  // namespace

void add_data_command(CLI::App& app) {
  auto* data = app.add_subcommand("data", "Look at datasets and detection sources.");
  data->require_subcommand(1);
  auto o = std::make_shared<DataInfoOptions>();
  auto* info = data->add_subcommand(
      "info",
      "Print a dataset's splits, sequences and frames, ground-truth objects and tracks per "
      "class, and per detection source the detections per class and frame with score quantiles "
      "(min, 10 %, median, 90 %, max) and its score units and parameter set (the dataset's "
      "profile; a folder's dataset.json). Sources: kitti pointrcnn/labels; vod smurf/labels; "
      "synthetic radar/lidar/labels; a KITTI-layout folder's detections/ sub-folders and labels. "
      "Any dataset also takes labels:drop=CLASS+CLASS:keep-every=N:drop-frames=A-B+C (the "
      "ground truth as detections, thinned) and results:DIR (KITTI tracking results as "
      "detections).");
  info->add_option("--dataset", o->dataset,
                   "kitti, vod, synthetic, or a folder in KITTI layout (label_02/, "
                   "evaluate_tracking.seqmap*, detections/)")
      ->capture_default_str();
  info->add_option("--detections", o->detections,
                   "comma-separated detection sources (default: every source of the dataset)");
  info->add_option("--split", o->split, "split: all, train, val (or any the dataset has)")
      ->capture_default_str();
  add_data_root_option(*info, o->data);
  info->callback([o] { run(*o); });
}

}  // namespace motbench::cli
