// `motbench eval`: TrackEval's HOTA, CLEAR and Identity of a folder of tracker files against
// ground truth, per class, with the KITTI or View-of-Delft protocol and any similarity.
#include <fmt/format.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/evaluation_options.hpp"
#include "cli/option_lists.hpp"
#include "cli/terminal.hpp"
#include "core/data/kitti_layout_dataset.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/metric_registry.hpp"
#include "core/eval/results_json.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "optim/track_and_evaluate.hpp"
#include "results/board_layout.hpp"
#include "results/leaderboard.hpp"
#include "results/table.hpp"
#include "trackers/sequence_tracking.hpp"

namespace motbench::cli {

namespace {

namespace fs = std::filesystem;

struct EvalOptions {
  std::string gt_dir, dataset, data, split = "val", seqmap, tracker_dir, detections, out;
  int threads = 0;
  EvaluationOptions evaluation;
  std::string classes;
  std::string metrics;
};

// Ground truth folder, sequences and default protocol of `--dataset NAME|DIR --split S`; returns
// the convention its files are written in (a folder `simulate --from vod` wrote is in the KITTI
// camera frame with KITTI type names, though evaluated under the vod protocol's rules).
FileConvention resolve_dataset(const EvalOptions& o, EvalInputs& in, std::string& protocol) {
  const std::string data_root = o.data.empty() ? find_data_root() : o.data;
  const std::unique_ptr<Dataset> dataset = open_dataset(o.dataset, data_root);
  const std::optional<std::string> root = files_root(*dataset);
  if (!root)
    throw UsageError(fmt::format(
        "--dataset {} has no label files; export it first ('motbench simulate')", o.dataset));
  if (in.gt_dir.empty()) in.gt_dir = (fs::path(*root) / "label_02").string();
  if (!in.seqmap) {
    std::vector<SeqmapEntry> entries;
    for (const std::string& name : dataset->sequences(o.split))
      entries.push_back(SeqmapEntry{name, dataset->num_frames(name)});
    in.sequences = std::move(entries);
  }
  if (protocol.empty()) protocol = dataset->protocol();
  return dataset->convention();
}

EvalSettings settings_of(const EvalOptions& o, const std::string& protocol_name) {
  EvalSettings s = evaluation_settings(o.evaluation, protocol_name);
  if (!o.classes.empty()) s.classes = class_list(o.classes, "--classes");
  if (!o.metrics.empty()) s.metrics = parse_metric_list(o.metrics, "--metrics");
  return s;
}

// The reported columns of a board layout, formatted as the leaderboard's tables format them.
std::string table(const Evaluation& e, const BoardLayout& full_layout) {
  BoardLayout layout{full_layout.name, {}};
  for (const MetricField* f : full_layout.fields)
    if (e.settings.reports(f->metric)) layout.fields.push_back(f);
  if (layout.fields.empty()) return "";
  const std::vector<Column> columns = layout.columns();
  auto line = [&columns](std::string_view name, auto cell) {
    std::string out = fmt::format("{:<12}", name);
    for (std::size_t k = 0; k < columns.size(); ++k)
      out += fmt::format("{:>{}}", cell(k), columns[k].percent ? 8 : 7);
    return out + "\n";
  };
  std::string out = line("class", [&](std::size_t k) { return columns[k].name; });
  auto row = [&](std::string_view name, const ClassMetrics& m) {
    if (!layout.shows(m)) return;
    const auto values = layout.values(m);
    out += line(name, [&](std::size_t k) { return format_cell(columns[k], values[k]); });
  };
  for (std::size_t c = 0; c < e.settings.classes.size(); ++c)
    row(category_name(e.settings.classes[c]), e.combined[c]);
  if (e.settings.classes.size() > 1) {
    row("class avg", e.class_averaged);
    row("det avg", e.detection_averaged);
  }
  return out;
}

// Prints the table (and writes --out) of an evaluation; warnings go to stderr.
void report(const EvalOptions& o, const FileEvaluation& result,
            const nlohmann::ordered_json& inputs) {
  for (const std::string& w : result.warnings) fmt::print(stderr, "motbench: warning: {}\n", w);
  const EvalSettings& settings = result.evaluation.settings;
  fmt::print("{} protocol, {} similarity{}, {} sequences\n", settings.protocol.name,
             similarity_name(settings.similarity.kind),
             settings.similarity.kind == SimilarityKind::CenterDistance
                 ? fmt::format(" (d0 {} m)", settings.similarity.zero_distance)
                 : std::string(),
             result.evaluation.sequences.size());
  fmt::print("{}", table(result.evaluation, trackeval_layout()));
  if (settings.reports("samota")) {
    const SamotaSettings& a = settings.samota;
    fmt::print("AB3DMOT evaluate.py, {} IoU {:g}\n",
               a.dimension == SamotaDimension::ThreeD ? "3D" : "2D", a.min_overlap);
    fmt::print("{}", table(result.evaluation, ab3dmot_layout()));
  }
  if (!o.out.empty()) {
    write_file_atomically(
        o.out, evaluation_to_json(result.evaluation, inputs, result.warnings).dump(2) + "\n");
    fmt::print("wrote {}\n", o.out);
  }
}

// `--tracker FILE.json`: a tracker (an external one, or a preset file) run on the split's
// sequences that have `--detections`, evaluated in memory as a leaderboard evaluates it.
FileEvaluation track_and_evaluate_split(const EvalOptions& o, std::string& protocol) {
  if (o.dataset.empty() || o.detections.empty())
    throw UsageError("--tracker FILE.json runs a tracker: give --dataset and --detections");
  const TrackerConfig config = load_tracker_config(o.tracker_dir);
  check_runnable(config);
  const std::unique_ptr<Dataset> dataset =
      open_dataset(o.dataset, o.data.empty() ? find_data_root() : o.data);
  if (protocol.empty()) protocol = dataset->protocol();
  const std::vector<std::string> names = sequences_with_detections(*dataset, o.split, o.detections);
  if (names.empty())
    throw InputError(
        o.dataset, "", "--detections",
        fmt::format("no sequence of split '{}' has '{}' detections", o.split, o.detections));
  install_stop_handler();
  const RunControl control{o.threads, &stop_flag(), {}};
  const auto sequences = load_dataset_sequences(*dataset, names, {o.detections}, control);
  if (!sequences) throw std::runtime_error("stopped before every sequence was loaded");
  const EvalSettings settings = settings_of(o, protocol);
  const RunRequest request{std::span<const TrackerConfig>(&config, 1),
                           *sequences,
                           o.detections,
                           settings.classes,
                           {settings},
                           dataset->convention()};
  const auto result = run_configurations(request, control);
  if (!result) throw std::runtime_error("stopped before every sequence was evaluated");
  return FileEvaluation{std::move(result->at(0).at(0)), {}};
}

void run(const EvalOptions& o) {
  if (o.tracker_dir.ends_with(".json")) {
    std::string protocol = o.evaluation.protocol;
    const FileEvaluation result = track_and_evaluate_split(o, protocol);
    report(o, result,
           {{"tracker", o.tracker_dir},
            {"dataset", o.dataset},
            {"detections", o.detections},
            {"split", o.split}});
    return;
  }
  EvalInputs in;
  in.gt_dir = o.gt_dir;
  in.tracks_dir = o.tracker_dir;
  if (!o.seqmap.empty()) in.seqmap = o.seqmap;
  std::string protocol = o.evaluation.protocol;
  std::optional<FileConvention> files;
  if (!o.dataset.empty()) files = resolve_dataset(o, in, protocol);
  if (in.gt_dir.empty()) throw UsageError("give the ground truth: --gt DIR or --dataset NAME|DIR");
  if (!fs::is_directory(o.tracker_dir))
    throw InputError(o.tracker_dir, "", "--tracker", "not a folder");
  if (protocol.empty()) protocol = "kitti";
  EvalSettings settings = settings_of(o, protocol);
  if (files) settings.protocol.convention = *files;

  const FileEvaluation result = evaluate_files(in, settings);
  nlohmann::ordered_json inputs = {{"gt", in.gt_dir}, {"tracker", in.tracks_dir}};
  if (in.seqmap) inputs["seqmap"] = *in.seqmap;
  if (!o.dataset.empty()) inputs["dataset"] = o.dataset, inputs["split"] = o.split;
  report(o, result, inputs);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto opts = std::make_shared<EvalOptions>();
  auto* cmd = app.add_subcommand(
      "eval",
      "Evaluate tracker output (KITTI tracking results: TRACKER/SEQ.txt, 18 columns, score last)\n"
      "against ground truth with TrackEval's HOTA, CLEAR and Identity metrics, per class, and\n"
      "on request AB3DMOT's sAMOTA / AMOTA / AMOTP (its evaluate.py, exactly).\n"
      "Prints HOTA DetA AssA LocA MOTA MOTP IDSW IDF1 per class (percent; IDSW a count), and\n"
      "sAMOTA AMOTA AMOTP MOTA IDS FRAG with samota; --out writes every field (TrackEval's\n"
      "names, fractions), combined, per sequence and the 19 per-alpha curves, and per class an\n"
      "object \"sAMOTA\" (evaluate.py's names; its recall rows under \"curves\").\n"
      "A missing tracker file counts as an empty one (warning). Bad input: one line naming\n"
      "file, line and field, exit code 2.\n"
      "Example: motbench eval --dataset kitti --split val --tracker out/ab3dmot --sim 3d-iou "
      "--out eval.json");
  cmd->add_option("--gt", opts->gt_dir,
                  "Ground-truth folder (label_02 style: GT/SEQ.txt, 17 or 18 columns)");
  cmd->add_option(
      "--dataset", opts->dataset,
      "Instead of --gt: kitti, vod (real data, $MOTBENCH_DATA or ../shared/data) or a "
      "folder in KITTI layout; its label_02, the sequences of --split and its protocol");
  add_data_root_option(*cmd, opts->data);
  cmd->add_option("--split", opts->split, "Split of --dataset (default val)");
  cmd->add_option("--seqmap", opts->seqmap,
                  "Seqmap file (lines 'SEQ empty 000000 NFRAMES'): the sequences and frame counts; "
                  "without it (and without --dataset) every GT/*.txt, frames up to the last seen");
  cmd->add_option("--tracker,--tracks", opts->tracker_dir,
                  "Tracker folder (TRACKER/SEQ.txt), or a tracker .json (an external tracker's "
                  "definition or a preset file): it is run on --detections of the --dataset "
                  "split and evaluated, nothing written but --out")
      ->required();
  cmd->add_option("--detections", opts->detections,
                  "With --tracker FILE.json: the detection source it tracks (kitti: pointrcnn; "
                  "vod: smurf; synthetic: radar, lidar; any: labels)");
  cmd->add_option("--threads", opts->threads,
                  "With --tracker FILE.json: sequences tracked in parallel (default: all cores)");
  add_evaluation_options(*cmd, opts->evaluation);
  cmd->add_option("--classes", opts->classes,
                  "Comma-separated classes (default car,pedestrian,cyclist)");
  cmd->add_option("--metrics", opts->metrics, [] {
    std::string help = "Comma-separated metrics reported (default hota,clear,identity):";
    for (const MetricEntry& m : metric_registry())
      if (m.selectable) help += fmt::format(" {} ({});", m.name, m.description);
    help.back() = '.';
    return help;
  }());
  cmd->add_option("--out,--json", opts->out, "Write the full results as JSON (atomically)");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace motbench::cli
