// `motbench tune`: per-class tuning of a tracker preset on a dataset's training split, scored
// on a held-out split (or k-fold cross-validation), with an NLopt algorithm compared with the
// SOBOL baseline; journaled, resumable, parallel over classes.
#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/evaluation_options.hpp"
#include "cli/option_lists.hpp"
#include "cli/terminal.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/protocol.hpp"
#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"
#include "optim/default_space.hpp"
#include "optim/parallel_runner.hpp"
#include "optim/pipeline_tuning.hpp"
#include "optim/tracking_tuning.hpp"
#include "results/leaderboard_run.hpp"
#include "results/tuning_folder.hpp"
#include "trackers/config/preset_catalog.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench::cli {

namespace {

struct TuneOptions {
  std::string preset = "ab3dmot";
  std::string params = "auto";
  std::string config;  // a JSON layer on the preset and its parameter set, as track's --config
  std::string dataset = "synthetic";
  std::string detections;
  std::vector<std::string> classes;
  bool all_classes = false;
  std::string train = "train", holdout = "val";
  std::size_t folds = 0;
  StudySettings study;  // but its metric, parsed from `metric`
  std::string metric = "HOTA";
  std::string space;
  EvaluationOptions evaluation;
  int threads = 0;
  bool resume = false, no_baseline = false;
  std::string out, data;
  // --search pipeline
  std::string search = "preset";
  std::string presets = "all";
  std::vector<std::string> given;  // --candidates: complete configurations searched as they are
  std::string pipeline_space;
  std::string selection = "one-se";
  std::size_t eta = 3, finalists = 3;
  bool offline = false;
  const CLI::Option* holdout_option = nullptr;  // given on the command line?
};

// --folds replaces --holdout, except under the cv selection rule, which needs folds and scores
// its choice on --holdout (val by default). A bad --selection is refused here, before loading.
void check_validation_flags(const TuneOptions& o) {
  const bool cv = o.search == "pipeline" &&
                  parse_selection_rule(o.selection, "--selection") == SelectionRule::CrossValidated;
  if (o.folds >= 2 && o.holdout_option && o.holdout_option->count() > 0 && !cv)
    throw UsageError("--folds excludes --holdout (but with --search pipeline --selection cv)");
  if (o.selection == "cv" && o.folds < 2)
    throw UsageError("--selection cv needs --folds K (the search is cross-validated on --train)");
  if (o.search == "pipeline" && !o.config.empty())
    throw UsageError(
        "--config layers the preset of --search preset; the pipeline search takes complete "
        "configurations with --candidates");
}

// A split name of the dataset, or a comma-separated list of its sequences.
std::vector<std::string> resolve_sequences(const Dataset& dataset, const std::string& text,
                                           const std::string& option) {
  const auto splits = dataset.splits();
  if (std::find(splits.begin(), splits.end(), text) != splits.end()) return dataset.sequences(text);
  const auto all = dataset.sequences("all");
  const auto names = comma_list(text);
  if (names.empty()) throw InputError(option, "", option, "no sequence given");
  for (const auto& n : names)
    if (std::find(all.begin(), all.end(), n) == all.end())
      throw InputError(
          option, "", option,
          fmt::format("'{}' is neither a split of {} nor one of its sequences", n, dataset.name()));
  return names;
}

// The classes to tune: --class (repeatable), or every class of `tracked` (--all-classes); a
// class outside `tracked` is an error naming `tracker`.
std::vector<Category> tuned_classes(const TuneOptions& o, const std::vector<Category>& tracked,
                                    const std::string& tracker) {
  if (o.all_classes) return tracked;
  std::vector<Category> out;
  for (const auto& name : o.classes) {
    const auto c = parse_tracked_category(name);
    if (!c)
      throw InputError("--class", "", "class",
                       "unknown class " + name + " (expected car, pedestrian, cyclist)");
    if (std::find(tracked.begin(), tracked.end(), *c) == tracked.end())
      throw InputError("--class", "", "class", tracker + " does not track " + name);
    if (std::find(out.begin(), out.end(), *c) == out.end()) out.push_back(*c);
  }
  if (out.empty()) throw UsageError("tune: give --class NAME or --all-classes");
  return out;
}

// What every study of a command line runs on: the dataset and source, the splits, the
// evaluation, and the sequences loaded once for every class.
struct StudyInputs {
  std::unique_ptr<Dataset> dataset;
  std::string source;
  SourceProfile source_profile;  // its score units and their parameter set
  std::vector<std::string> train, holdout;
  EvalSettings evaluation;

  nlohmann::json data(const std::string& params) const {
    return {{"dataset", dataset->name()},
            {"detections", source},
            {"params", params},
            {"protocol", evaluation.protocol.name},
            {"similarity", similarity_name(evaluation.similarity.kind)},
            {"zero_distance", evaluation.similarity.zero_distance},
            {"min_height", evaluation.min_height}};
  }
  StudyOrigin origin(const std::string& train_split, double wall_seconds) const {
    return {dataset->name(), source, train_split, train, wall_seconds, source_profile.simulates};
  }
};

StudyInputs open_inputs(const TuneOptions& o) {
  StudyInputs in;
  in.dataset = open_dataset(o.dataset, o.data.empty() ? find_data_root() : o.data);
  const auto sources = in.dataset->detection_sources();
  in.source = o.detections.empty() ? sources.front() : o.detections;
  if (std::find(sources.begin(), sources.end(), in.source) == sources.end())
    throw InputError(
        "--detections", "", "detections",
        fmt::format("dataset {} has no detection source '{}'", in.dataset->name(), in.source));
  const DatasetProfile profile = dataset_profile(o.dataset, *in.dataset);
  in.source_profile = profile.source(in.source);
  if (in.source_profile.units == ScoreUnits::Unknown)
    for (const std::string& note : profile.notes) fmt::print(stderr, "motbench: note: {}\n", note);
  in.train = resolve_sequences(*in.dataset, o.train, "--train");
  if (o.folds < 2 || o.selection == "cv")
    in.holdout = resolve_sequences(*in.dataset, o.holdout, "--holdout");
  in.evaluation = evaluation_settings(o.evaluation, in.dataset->protocol());
  // A study of an optional metric's field (sAMOTA) has that metric evaluated too.
  const std::string metric(metric_family(parse_metric(o.metric)));
  if (!in.evaluation.reports(metric)) in.evaluation.metrics.push_back(metric);
  return in;
}

// Loads the training and held-out sequences (each once), with a progress line.
std::shared_ptr<const TrackingData> load_inputs(const StudyInputs& in, const RunControl& control) {
  std::vector<std::string> needed = in.train;
  for (const auto& h : in.holdout)
    if (std::find(needed.begin(), needed.end(), h) == needed.end()) needed.push_back(h);
  Progress loading("loading " + std::to_string(needed.size()) + " sequences");
  RunControl c = control;
  c.progress = [&](std::size_t done, std::size_t total) { loading.update(done, total); };
  auto loaded = load_tracking_data(*in.dataset, needed, in.source, in.evaluation, c);
  loading.finish();
  if (!loaded) throw UsageError("tune stopped while loading the sequences; nothing written");
  return *loaded;
}

// Runs the studies with a progress line counting fresh evaluations against `planned`; Ctrl-C
// ends them with a message saying where the journals are.
template <class Run>
auto run_studies(const std::string& label, std::size_t planned, const std::string& out, Run&& run) {
  Progress progress(label);
  std::atomic<std::size_t> done{0};
  const EvaluationDone counted = [&] { progress.update(std::min(++done, planned), planned); };
  try {
    auto outcomes = run(counted);
    progress.finish();
    return outcomes;
  } catch (const TrackingStopped&) {
    progress.finish();
    throw UsageError(
        fmt::format("tune stopped after {} new evaluations; they are kept in {}/"
                    "journal-*.jsonl: run again with --resume to continue",
                    done.load(), out));
  }
}

// --out, or studies/<name>-<class|all>.
std::string study_folder(const TuneOptions& o, const std::string& name,
                         const std::vector<Category>& classes) {
  if (!o.out.empty()) return o.out;
  return "studies/" + name + "-" +
         (classes.size() == 1 ? std::string(category_name(classes[0])) : std::string("all"));
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The library names a study's settings by their field; this command line by its flags. A field
// spelt as its flag (train: --train) is named by main for every command; here are the others.
[[noreturn]] void rethrow_naming_flag(const InputError& e) {
  constexpr std::pair<std::string_view, const char*> kFlags[] = {
      {"algorithm", "--algo"}, {"local_algorithm", "--local-algo"}};
  if (e.file().empty() && e.where().empty())
    for (const auto& [field, flag] : kFlags)
      if (e.field() == field) throw InputError(flag, "", e.field(), e.message());
  throw;
}

// The space a preset's study searches: --space or the preset's own, with the offline filter's
// threshold under --offline; every class checked before any study starts (a study takes minutes).
ParameterSpace study_space(const TuneOptions& o, const StudyInputs& in, const TrackerConfig& config,
                           const std::string& params, const std::vector<Category>& classes) {
  std::optional<ParameterSpace> space =
      o.space.empty() ? default_space(o.preset, params) : ParameterSpace::load(o.space);
  if (!space)
    throw InputError("--space", "", "space",
                     "preset " + o.preset + " ships no parameter space: give --space FILE");
  if (o.offline && config.external())
    throw UsageError(
        "--offline adds AB3DMOT's track filter to built-in pipelines; an external "
        "tracker declares \"offline\": true in its definition instead");
  if (o.offline)
    for (Category c : classes)
      space = with_offline_filter(*space, std::string(category_name(c)), in.source_profile.params);
  for (Category c : classes)
    (void)class_space(*space, std::string(category_name(c)), config.resolved(),
                      "preset " + o.preset + (params.empty() ? "" : " with params " + params));
  return *space;
}

// What the study of every class shares, from the command line.
TuningTask common_task(const TuneOptions& o, const StudyInputs& in, const TrackerConfig& config,
                       const std::string& params, const std::vector<Category>& classes) {
  TuningTask t;
  t.preset = o.preset;
  t.config = config.resolved();
  t.space = study_space(o, in, config, params, classes);
  t.train = in.train;
  t.holdout = in.holdout;
  t.folds = o.folds;
  t.settings = o.study;
  t.settings.metric = parse_metric(o.metric);
  t.baseline = !o.no_baseline;
  t.data = in.data(params);
  t.resume = o.resume;
  t.bootstrap.seed = o.study.seed;
  return t;
}

void print_outcomes(const std::vector<TuningOutcome>& outcomes, Metric metric) {
  for (const auto& t : outcomes) {
    fmt::print("{}: train {} {:.4f} -> {:.4f}", t.cls, metric_name(metric),
               t.train_default.get(metric), t.train_tuned.get(metric));
    if (t.holdout_default)
      fmt::print(", holdout {:.4f} -> {:.4f}", t.holdout_default->get(metric),
                 t.holdout_tuned->get(metric));
    if (t.cv_default)
      fmt::print(", cross-validated {:.4f} -> {:.4f}", t.cv_default->get(metric),
                 t.cv_tuned->get(metric));
    fmt::print(" ({} evaluations{}, {} new, {:.1f} s)\n", t.study.evaluations.size(),
               t.study.failures() ? fmt::format(", {} failed", t.study.failures()) : "",
               t.fresh_evaluations, t.wall_seconds);
  }
}

// What was layered on the preset, for the tuned files' description.
std::string layers_described(const std::string& params, const std::string& config) {
  if (config.empty()) return params;
  return (params.empty() ? "none" : params) + ", config " + config;
}

void run(const TuneOptions& o) {
  install_stop_handler();
  const auto started = std::chrono::steady_clock::now();
  const StudyInputs in = open_inputs(o);
  const std::string params =
      o.params == "auto" ? params_for(o.preset, in.source_profile) : o.params;
  const TrackerConfig config = load_tracker_config(o.preset, params, o.config);
  const std::vector<Category> classes = tuned_classes(o, config.classes(), "preset " + o.preset);
  const TuningTask common = common_task(o, in, config, params, classes);
  const std::string out = study_folder(o, std::filesystem::path(o.preset).stem().string(), classes);
  std::filesystem::create_directories(out);
  const std::vector<TuningTask> tasks = class_tasks(common, classes, out);

  const RunControl control{o.threads, &stop_flag(), {}};
  const auto loaded = load_inputs(in, control);
  std::size_t planned = 0;
  for (const auto& t : tasks) planned += planned_evaluations(t);
  const auto outcomes = run_studies(
      fmt::format("tune {} ({} classes, {})", o.preset, classes.size(), o.study.algorithm), planned,
      out, [&](const EvaluationDone& counted) {
        return run_tracking_tunings(tasks, loaded, control, counted);
      });

  const double wall = seconds_since(started);
  const std::vector<std::string> conflicts = write_tuning_folder(
      out, outcomes, config, layers_described(params, o.config), in.origin(o.train, wall));
  print_outcomes(outcomes, common.settings.metric);
  for (const auto& c : conflicts)
    fmt::print(stderr,
               "motbench: {} was tuned by several classes to different values; the last "
               "class's value is in params.json\n",
               c);
  fmt::print(
      "wrote {0}/study.json, params.json, tracker.json, summary.md, convergence.svg, report.html "
      "({1:.1f} s)\n",
      out, wall);
}

// A configuration of --candidates: the file, its name in the search and, when a study.json sits
// beside it, what that study tuned it on.
struct GivenConfiguration {
  std::string file, name;
  nlohmann::json resolved;
  nlohmann::json tuned_on;  // null: not known
};

// "given:<study folder>" for a study's tracker.json, else "given:<file stem>".
std::string given_name(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  const std::string folder = std::filesystem::absolute(file).parent_path().filename().string();
  return stem == "tracker" && !folder.empty() ? folder : stem;
}

// The sequences of this study that must not have tuned a given configuration: the held-out
// split, or with --folds every training sequence (each is held out once).
void check_not_tuned_on_held_out(const GivenConfiguration& g, const TuneOptions& o,
                                 const StudyInputs& in) {
  if (g.tuned_on.is_null() || g.tuned_on.value("dataset", "") != in.dataset->name()) return;
  const std::vector<std::string>& held_out = o.folds >= 2 ? in.train : in.holdout;
  for (const auto& s : g.tuned_on.value("sequences", std::vector<std::string>()))
    if (std::find(held_out.begin(), held_out.end(), s) != held_out.end())
      throw InputError(g.file, "", "candidates",
                       fmt::format("tuned on sequence {} of {}, which this study holds out", s,
                                   in.dataset->name()));
}

std::vector<GivenConfiguration> given_configurations(const TuneOptions& o, const StudyInputs& in) {
  std::vector<GivenConfiguration> out;
  for (const std::string& list : o.given)
    for (const std::string& file : comma_list(list)) {
      GivenConfiguration g{file, given_name(file), {}, nullptr};
      const TrackerConfig config = load_tracker_config(file);
      if (config.external())
        throw UsageError("--candidates: " + file +
                         " is an external tracker; the pipeline search runs built-in pipelines");
      g.resolved = config.resolved();
      for (const auto& other : out)
        if (other.name == g.name)
          throw UsageError("--candidates: " + other.file + " and " + file +
                           " would both be named given:" + g.name);
      const auto study = std::filesystem::path(file).parent_path() / "study.json";
      if (std::filesystem::exists(study)) {
        const auto j = parse_json_document(study.string(), read_text_file(study.string()));
        g.tuned_on = j.value("tuned_on", nlohmann::json());
      }
      check_not_tuned_on_held_out(g, o, in);
      out.push_back(std::move(g));
    }
  return out;
}

// The candidates of one class: every preset of --presets (with its parameter set and space),
// the given configurations that hold the class, then every combination of the pipeline space
// that can work.
// `uncalibrated`: a sequence of the study without a KITTI calibration ('' when all have one),
// which a pipeline in CasTrack's KITTI lidar frame cannot track.
std::vector<PipelineCandidate> pipeline_candidates(const TuneOptions& o,
                                                   const SourceProfile& source,
                                                   const std::vector<GivenConfiguration>& given,
                                                   const std::string& uncalibrated,
                                                   const PipelineSpace& pipelines, Category c,
                                                   std::vector<RejectedCombination>* rejected) {
  const std::string cls(category_name(c));
  std::vector<PipelineCandidate> out;
  const auto trackable = [&](const std::string& name, const nlohmann::json& resolved) {
    if (uncalibrated.empty() || resolved.at("classes").at(cls).value("frame", "") != "kitti_lidar")
      return true;
    if (rejected)
      rejected->push_back({name,
                           "tracks in the KITTI lidar frame, which needs the KITTI "
                           "calibration that sequence " +
                               uncalibrated +
                               " has not (a layer {\"pipeline\": {\"frame\": \"dataset\"}} "
                               "tracks in the folder's own frame)"});
    return false;
  };
  const auto names = o.presets == "all" ? leaderboard_presets(preset_names())
                                        : leaderboard_presets(comma_list(o.presets));
  for (const auto& preset : names) {
    const std::string params = params_for(preset, source);
    const TrackerConfig config = load_tracker_config(preset, params);
    if (config.external())
      throw UsageError("--presets: " + preset +
                       " is an external tracker; the pipeline search combines built-in "
                       "components (tune it with --search preset)");
    const nlohmann::json& resolved = config.resolved();
    if (!resolved.at("classes").contains(cls) || !trackable("preset:" + preset, resolved)) continue;
    const auto space = default_space(preset, params).value_or(ParameterSpace());
    out.push_back(preset_candidate(preset, params, resolved, space, cls));
  }
  for (const GivenConfiguration& g : given)
    if (g.resolved.at("classes").contains(cls) && trackable("given:" + g.name, g.resolved))
      out.push_back(given_candidate(g.name, g.file, g.resolved, cls));
  for (auto& combination : pipelines.combinations(cls, rejected))
    out.push_back(std::move(combination));
  if (o.offline)
    for (auto& candidate : out)
      candidate.space = with_offline_filter(candidate.space, cls, source.params);
  return out;
}

// The pipeline search of one class, from the command line.
PipelineTuningTask pipeline_task(const TuneOptions& o, const StudyInputs& in,
                                 const std::vector<GivenConfiguration>& given,
                                 const std::string& uncalibrated, const PipelineSpace& pipelines,
                                 Category c, const std::string& out) {
  PipelineTuningTask t;
  t.cls = std::string(category_name(c));
  t.candidates =
      pipeline_candidates(o, in.source_profile, given, uncalibrated, pipelines, c, &t.rejected);
  t.train = in.train;
  t.holdout = in.holdout;
  t.folds = o.folds;
  t.settings.max_evaluations = o.study.max_evaluations;
  t.settings.eta = o.eta;
  t.settings.finalists = o.finalists;
  t.settings.study = o.study;
  t.settings.study.max_seconds = 0;  // --time-budget limits a preset's study only
  t.settings.threads = resolve_threads(o.threads);
  t.settings.study.metric = parse_metric(o.metric);
  t.selection = parse_selection_rule(o.selection, "--selection");
  t.bootstrap.seed = o.study.seed;
  t.data = in.data(in.source_profile.params);
  t.journal_path = out + "/journal-" + t.cls + ".jsonl";
  t.resume = o.resume;
  return t;
}

void print_outcomes(const std::vector<PipelineTuningOutcome>& outcomes, Metric metric) {
  for (const auto& t : outcomes) {
    fmt::print("{}: {} (default {}): train {} {:.4f} -> {:.4f}", t.cls,
               t.candidates[t.choice.chosen].name, t.candidates[t.choice.default_candidate].name,
               metric_name(metric), t.choice.train_default.get(metric),
               t.choice.train_tuned.get(metric));
    if (t.holdout_tuned)
      fmt::print(", holdout {:.4f} -> {:.4f} (gain {:+.4f} [{:+.4f}, {:+.4f}])",
                 t.holdout_default->get(metric), t.holdout_tuned->get(metric),
                 t.holdout_gain->estimate, t.holdout_gain->lower, t.holdout_gain->upper);
    if (t.cv_pooled_tuned)
      fmt::print(", cross-validated (pooled) {:.4f} -> {:.4f}", t.cv_pooled_default->get(metric),
                 t.cv_pooled_tuned->get(metric));
    fmt::print(" ({} candidates, {} evaluations, {} new, {:.1f} s)\n", t.candidates.size(),
               t.choice.search.evaluations, t.fresh_evaluations, t.wall_seconds);
  }
}

void run_pipeline(const TuneOptions& o) {
  install_stop_handler();
  const auto started = std::chrono::steady_clock::now();
  const StudyInputs in = open_inputs(o);
  const std::string& unit_params = in.source_profile.params;
  const PipelineSpace pipelines =
      o.pipeline_space.empty()
          ? PipelineSpace::embedded(unit_params.empty() ? "vod-smurf" : unit_params)
          : PipelineSpace::parse(
                parse_json_document(o.pipeline_space, read_text_file(o.pipeline_space)),
                o.pipeline_space);
  const std::vector<Category> classes = tuned_classes(
      o, {Category::Car, Category::Pedestrian, Category::Cyclist}, "the pipeline search");
  const std::string out = study_folder(o, "pipeline", classes);
  std::filesystem::create_directories(out);
  const std::vector<GivenConfiguration> given = given_configurations(o, in);
  const RunControl control{o.threads, &stop_flag(), {}};
  const auto loaded = load_inputs(in, control);
  std::string uncalibrated;
  for (const Sequence& s : loaded->sequences)
    if (!s.calibration && uncalibrated.empty()) uncalibrated = s.name;
  std::vector<PipelineTuningTask> tasks;
  for (Category c : classes)
    tasks.push_back(pipeline_task(o, in, given, uncalibrated, pipelines, c, out));
  std::size_t candidates = 0, planned = 0;
  for (const auto& t : tasks) {
    candidates += t.candidates.size();
    planned += planned_evaluations(t);
  }
  const auto outcomes = run_studies(
      fmt::format("pipeline search ({} classes, {} candidates)", tasks.size(), candidates), planned,
      out, [&](const EvaluationDone& counted) {
        return run_tracking_pipeline_tunings(tasks, loaded, control, counted);
      });

  const double wall = seconds_since(started);
  StudyOrigin origin = in.origin(o.train, wall);
  for (const GivenConfiguration& g : given)
    origin.given.push_back(
        {{"candidate", "given:" + g.name}, {"file", g.file}, {"tuned_on", g.tuned_on}});
  write_pipeline_tuning_folder(out, outcomes, origin);
  print_outcomes(outcomes, parse_metric(o.metric));
  fmt::print("wrote {0}/study.json, tracker.json, summary.md, report.html ({1:.1f} s)\n", out,
             wall);
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto o = std::make_shared<TuneOptions>();
  auto* cmd = app.add_subcommand(
      "tune",
      "Tune a preset per class: search the parameter space (thresholds, gates, life-cycle counts, "
      "noise) for the point maximising the metric of the class on the training sequences, then "
      "score defaults and tuned point on the held-out split (or by k-fold cross-validation). "
      "Every study is compared with a SOBOL search of the same budget (unless "
      "--no-baseline). Writes to --out: "
      "study.json (space, algorithm, budget, data, evaluations, wall time, best parameters, "
      "train.default/train.tuned/holdout.default/holdout.tuned scores, holdout.gain: paired "
      "bootstrap interval, tuned_on, offline), params.json (a complete parameter file: `motbench "
      "track --preset P --params params.json`), tracker.json (the same as one configuration: "
      "`motbench track --preset OUT/tracker.json`), journal-<class>.jsonl "
      "(one evaluation per line; --resume continues it; while a pipeline search's rung runs on "
      "threads, its evaluations wait in journal-<class>.jsonl.inflight, which --resume also "
      "takes in), convergence.svg, summary.md and "
      "report.html (convergence, each parameter against the score; for the pipeline search the "
      "combinations tried).");
  cmd->add_option("--preset", o->preset,
                  "tracker preset (a catalogue name or a .json file), or an external tracker's "
                  ".json definition (give --space; its paths point into it, e.g. /config/x)")
      ->capture_default_str();
  cmd->add_option("--params", o->params,
                  "parameter set (catalogue name or .json file) layered on the preset; 'auto' = "
                  "the set of the source's score units, from its dataset's profile "
                  "(kitti-pointrcnn for logits: pointrcnn; vod-smurf for probabilities: smurf, "
                  "radar, lidar, labels, a folder's dataset.json), none for unknown units; a "
                  "catalogue preset without that set is refused; '' = none")
      ->capture_default_str();
  cmd->add_option("--config", o->config,
                  "your JSON layer on the preset and --params (as track's), e.g. "
                  "{\"pipeline\": {\"frame\": \"dataset\"}} to tune castrack on a folder "
                  "without KITTI calibration; the study tunes the layered configuration, and "
                  "params.json and tracker.json hold it");
  cmd->add_option("--dataset", o->dataset, "synthetic, kitti, vod or a KITTI-layout folder")
      ->capture_default_str();
  cmd->add_option("--detections", o->detections,
                  "detection source (default: the dataset's first, e.g. radar, pointrcnn)");
  auto* cls = cmd->add_option("--class", o->classes,
                              "class to tune (car, pedestrian, cyclist); "
                              "repeat for several");
  cmd->add_flag("--all-classes", o->all_classes,
                "tune every class the preset tracks, as parallel studies")
      ->excludes(cls);
  cmd->add_option("--train", o->train, "training split, or comma-separated sequences")
      ->capture_default_str();
  auto* holdout =
      cmd->add_option("--holdout", o->holdout, "held-out split, or comma-separated sequences")
          ->capture_default_str();
  cmd->add_option("--folds", o->folds,
                  "k-fold cross-validation by sequence over the training split, instead of "
                  "--holdout (with --search pipeline --selection cv: as well as --holdout)")
      ->check(CLI::Range(2, 100));
  o->holdout_option = holdout;
  cmd->add_option("--algo", o->study.algorithm,
                  "LN_COBYLA, LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, GN_DIRECT_L, GN_CRS2_LM, "
                  "GN_ISRES, GN_ESCH, GN_MLSL_LDS, SOBOL or RANDOM")
      ->capture_default_str();
  cmd->add_option("--local-algo", o->study.local_algorithm, "local optimiser of GN_MLSL_LDS")
      ->capture_default_str();
  cmd->add_option("--budget", o->study.max_evaluations,
                  "distinct points evaluated per study (pipeline search: about this many per "
                  "class over all candidates, at least one each)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--time-budget", o->study.max_seconds,
                  "seconds of evaluation per study (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--restarts", o->study.restarts, "optimiser runs sharing the budget")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--metric", o->metric,
                  "maximised: " + metric_choices() +
                      " (sAMOTA: AB3DMOT's, 3D IoU 0.25 unless --samota-dim / --samota-iou)")
      ->capture_default_str();
  cmd->add_option("--space", o->space,
                  "parameter space JSON file (default: the preset's, optim/spaces/)");
  add_evaluation_options(*cmd, o->evaluation);
  cmd->add_option("--seed", o->study.seed, "seed of restarts and stochastic algorithms")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores)")->capture_default_str();
  cmd->add_flag("--resume", o->resume,
                "continue the journals in --out: nothing evaluated is evaluated again");
  cmd->add_flag("--no-baseline", o->no_baseline, "skip the SOBOL baseline study");
  cmd->add_option("--out", o->out, "output folder (default: studies/<preset>-<class|all>)");
  add_data_root_option(*cmd, o->data);
  cmd->add_option("--search", o->search,
                  "'preset': search one preset's numbers; 'pipeline': per class, search the "
                  "choice of component of every stage (preprocessing, prediction, similarity, "
                  "association, life cycle, report rule) with their numbers, the presets' own "
                  "configurations among the candidates, by successive halving")
      ->check(CLI::IsMember({"preset", "pipeline"}))
      ->capture_default_str();
  cmd->add_option("--presets", o->presets,
                  "pipeline search: presets among the candidates ('all' or a comma list)")
      ->capture_default_str();
  cmd->add_option("--candidates", o->given,
                  "pipeline search: complete configurations (e.g. another study's tracker.json, "
                  "run with no parameter set) added as candidates 'given:NAME' for the classes "
                  "they hold, evaluated as they are (no numbers searched) and ranked by one-se "
                  "as simple as a preset as shipped; refused if the study.json beside one says "
                  "it was tuned on a sequence of this dataset that this study holds out");
  cmd->add_option("--pipeline-space", o->pipeline_space,
                  "pipeline search: component catalogue JSON (default: optim/pipelines/"
                  "<params>.json of the source's score units)");
  cmd->add_option("--selection", o->selection,
                  "pipeline search: 'one-se' = the simplest of the finalists, presets and "
                  "--candidates within one bootstrap standard error of the best training score; "
                  "'best' = the best; 'cv' (with --folds K, and --holdout as well) = the one-se "
                  "pick, unless a preset's own or a given configuration scores at least as well "
                  "on --train as the whole search scores cross-validated (folds pooled)")
      ->capture_default_str();
  cmd->add_option("--eta", o->eta, "pipeline search: successive halving keeps 1/eta per rung")
      ->check(CLI::Range(2, 10))
      ->capture_default_str();
  cmd->add_option("--finalists", o->finalists,
                  "pipeline search: halving stops at this many candidates")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_flag("--offline", o->offline,
                "also search AB3DMOT's offline track filter (drop tracks whose mean score is "
                "low); non-causal, so results are labelled offline");
  cmd->callback([o] {
    try {
      check_validation_flags(*o);
      if (o->search == "pipeline")
        run_pipeline(*o);
      else
        run(*o);
    } catch (const InputError& e) {
      rethrow_naming_flag(e);
    }
  });
}

}  // namespace motbench::cli
