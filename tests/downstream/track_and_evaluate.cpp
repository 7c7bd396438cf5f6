// A user's program on the installed motbench libraries (tests/downstream/CMakeLists.txt): opens
// a dataset, tracks the sequences of one split with a preset, writes KITTI tracking results,
// reads them back with the evaluator and prints per class the columns `motbench eval` prints.
//
// usage: track_and_evaluate DATASET SOURCE PRESET PARAMS SPLIT SIMILARITY OUT
//   DATASET is kitti, vod or a folder in KITTI layout; PARAMS and SIMILARITY may be "default".
// Prints one line per class: the class name, then HOTA DetA AssA LocA MOTA MOTP IDSW IDF1 as the
// leaderboards format them, separated by single spaces. ci/install-check compares these lines
// with `motbench eval` on the files `motbench track` writes.
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/data/tracking_results_file.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "core/io/input_error.hpp"
#include "results/leaderboard.hpp"
#include "results/table.hpp"
#include "trackers/tracker_factory.hpp"

namespace fs = std::filesystem;

namespace {

struct Arguments {
  std::string dataset, source, preset, params, split, similarity, out;
};

std::string or_empty(const std::string& value) {
  return value == "default" ? "" : value;
}

// Tracks every sequence of the split that has detections of the source; returns the split's
// sequences for the evaluation (a sequence without results counts as tracked by nothing).
std::vector<motbench::SeqmapEntry> track_split(const Arguments& a,
                                               const motbench::Dataset& dataset) {
  const motbench::TrackerConfig config =
      motbench::load_tracker_config(a.preset, or_empty(a.params));
  std::vector<motbench::SeqmapEntry> sequences;
  for (const std::string& name : dataset.sequences(a.split)) {
    sequences.push_back({name, dataset.num_frames(name)});
    if (!dataset.has_detections(name, a.source)) continue;
    motbench::MultiClassTracker tracker = motbench::build_tracker(config);
    const motbench::Sequence sequence = dataset.load(name, {a.source});
    motbench::write_tracking_results_file((fs::path(a.out) / (name + ".txt")).string(),
                                          tracker.run(sequence, a.source), dataset.convention());
  }
  return sequences;
}

motbench::EvalSettings settings_of(const Arguments& a, const motbench::Dataset& dataset) {
  motbench::EvalSettings settings = motbench::default_settings(
      *motbench::find_protocol(dataset.protocol()), dataset.convention());
  if (a.similarity != "default") {
    const auto kind = motbench::parse_similarity(a.similarity);
    if (!kind) throw std::invalid_argument("unknown similarity " + a.similarity);
    settings.similarity.kind = *kind;
  }
  return settings;
}

void print_classes(const motbench::Evaluation& evaluation) {
  const std::vector<motbench::Column> columns = motbench::leaderboard_columns();
  for (std::size_t c = 0; c < evaluation.settings.classes.size(); ++c) {
    const auto values = motbench::leaderboard_values(evaluation.combined[c]);
    std::string line(motbench::category_name(evaluation.settings.classes[c]));
    for (std::size_t k = 0; k < columns.size(); ++k)
      line += fmt::format(" {}", motbench::format_cell(columns[k], values[k]));
    fmt::print("{}\n", line);
  }
}

void run(const Arguments& a) {
  const std::string data_root = motbench::find_data_root();
  const std::unique_ptr<motbench::Dataset> dataset = motbench::open_dataset(a.dataset, data_root);
  const fs::path root = (a.dataset == "kitti" || a.dataset == "vod")
                            ? fs::path(data_root) / a.dataset
                            : fs::path(a.dataset);
  fs::create_directories(a.out);
  motbench::EvalInputs inputs;
  inputs.gt_dir = (root / "label_02").string();
  inputs.tracks_dir = a.out;
  inputs.sequences = track_split(a, *dataset);
  print_classes(motbench::evaluate_files(inputs, settings_of(a, *dataset)).evaluation);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 8) {
    fmt::print(stderr,
               "usage: track_and_evaluate DATASET SOURCE PRESET PARAMS SPLIT SIMILARITY OUT\n");
    return 2;
  }
  try {
    run(Arguments{argv[1], argv[2], argv[3], argv[4], argv[5], argv[6], argv[7]});
  } catch (const motbench::InputError& e) {
    fmt::print(stderr, "track_and_evaluate: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "track_and_evaluate: {}\n", e.what());
    return 1;
  }
  return 0;
}
