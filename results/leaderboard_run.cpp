#include "results/leaderboard_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iterator>
#include <memory>

#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/protocol.hpp"
#include "core/io/input_error.hpp"
#include "core/version.hpp"
#include "optim/track_and_evaluate.hpp"
#include "results/leaderboard_study.hpp"
#include "trackers/config/preset_catalog.hpp"
#include "trackers/sequence_tracking.hpp"

namespace motbench {

std::string params_for(const std::string& preset, const SourceProfile& source) {
  if (source.params.empty() || has_params(source.params, preset)) return source.params;
  // A preset file or an external tracker has no parameter sets: its thresholds are its own.
  if (!preset_json(preset)) return "";
  throw InputError(
      "", "", "params",
      fmt::format("preset {} has no parameter set {} for the {} scores of source {}: its own "
                  "thresholds are in other units (add trackers/params/{}/{}.json)",
                  preset, source.params, score_units_name(source.units), source.name, source.params,
                  preset));
}

EvalSettings evaluation_settings(const Protocol& protocol, const EvaluationProfile& e) {
  EvalSettings s = default_settings(protocol);
  s.similarity.kind = e.similarity;
  if (e.zero_distance) s.similarity.zero_distance = *e.zero_distance;
  if (e.min_height) s.min_height = *e.min_height;
  s.metrics.insert(s.metrics.end(), e.extra_metrics.begin(), e.extra_metrics.end());
  return s;
}

std::vector<std::string> leaderboard_presets(const std::vector<std::string>& names) {
  // The seed paper's order first, then any other preset.
  std::vector<std::string> out;
  for (const char* p :
       {"ab3dmot", "ab3dmot-mh", "ab3dmot-all", "castrack", "simpletrack", "centerpoint"})
    if (std::find(names.begin(), names.end(), p) != names.end()) out.push_back(p);
  for (const std::string& n : names)
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  return out;
}

std::vector<std::string> available_datasets(const std::vector<std::string>& names,
                                            const std::string& data_root,
                                            std::vector<std::string>* skipped) {
  std::vector<std::string> out;
  for (const std::string& name : names) {
    try {
      open_dataset(name, data_root);
      out.push_back(name);
    } catch (const InputError& e) {
      // Only the real datasets may be absent; a folder the user named must exist.
      if (!is_data_root_dataset(name)) throw;
      if (skipped) skipped->push_back(name + ": " + e.what());
    }
  }
  return out;
}

ResultsRow ResultsRow::parse(const std::string& value, const std::string& option) {
  const std::size_t eq = value.find('=');
  ResultsRow r;
  if (eq == std::string::npos || eq == 0 || eq + 1 == value.size())
    throw InputError(option, "", "results",
                     "expected NAME=DIR or NAME=DIR@DATASET/SOURCE, got '" + value + "'");
  r.name = value.substr(0, eq);
  r.folder = value.substr(eq + 1);
  if (const std::size_t at = r.folder.rfind('@'); at != std::string::npos) {
    const std::string board = r.folder.substr(at + 1);
    const std::size_t slash = board.rfind('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == board.size())
      throw InputError(option, "", "results",
                       "expected @DATASET/SOURCE after the folder, got '@" + board + "'");
    r.dataset = board.substr(0, slash);
    r.source = board.substr(slash + 1);
    r.folder = r.folder.substr(0, at);
  }
  if (!std::filesystem::is_directory(r.folder))
    throw InputError(r.folder, "", "results", "not a folder (" + option + " " + value + ")");
  return r;
}

namespace {

const std::vector<Category> kTrackedClasses(std::begin(kTrackedCategories),
                                            std::end(kTrackedCategories));

struct NamedEvaluation {
  std::string label;
  EvalSettings settings;
};

NamedEvaluation named_evaluation(const Protocol& protocol, const EvaluationProfile& e) {
  return {e.label(), evaluation_settings(protocol, e)};
}

// The evaluations of a dataset's leaderboards, as its profile lists them.
std::vector<NamedEvaluation> leaderboard_evaluations(const DatasetProfile& profile) {
  const Protocol protocol = *find_protocol(profile.protocol);
  std::vector<NamedEvaluation> out;
  for (const EvaluationProfile& e : profile.evaluations)
    out.push_back(named_evaluation(protocol, e));
  return out;
}

// The loaded sequences that have detections of `source`, in split order.
std::vector<Sequence> sequences_with(const std::vector<Sequence>& loaded,
                                     const std::string& source) {
  std::vector<Sequence> out;
  for (const Sequence& s : loaded)
    if (s.detections.contains(source)) out.push_back(s);
  return out;
}

}  // namespace

namespace {

struct OpenedDataset {
  std::unique_ptr<Dataset> dataset;
  DatasetProfile profile;
};

// A board's row: what its cells say besides the numbers.
struct BoardRow {
  std::string name;
  std::optional<TunedOn> tuned_on;
  bool offline = false;
  std::string params;  // the parameter set a preset row runs with; "" for others
};

// One (dataset, source) of the run: what its units share and how its cells are labelled.
struct BoardInput {
  std::string dataset, source;
  SensorKind sensor = SensorKind::Other;  // the source's
  std::vector<TrackerConfig> configs;     // the plan's presets, then the studies shown here
  std::vector<BoardRow> rows;             // parallel to configs
  std::vector<Sequence> sequences;
  std::vector<NamedEvaluation> evaluations;
  FileConvention convention = FileConvention::KittiCamera;  // the dataset's
};

// The study folders, read and checked; two folders of one base name would make one row.
std::vector<TunedStudy> read_studies(const std::vector<std::string>& folders) {
  std::vector<TunedStudy> studies;
  for (const std::string& folder : folders) {
    TunedStudy study = read_tuned_study(folder);
    for (const TunedStudy& other : studies)
      if (other.name == study.name)
        throw InputError(folder, "", "",
                         fmt::format("its row would be named {} like that of {}; rename a folder",
                                     study.name, other.folder));
    studies.push_back(std::move(study));
  }
  return studies;
}

// The evaluated classes a configuration does not track (they are evaluated with no tracks).
std::vector<Category> untracked_classes(const TrackerConfig& config) {
  const std::vector<Category> tracked = config.classes();
  std::vector<Category> out;
  for (const Category c : kTrackedClasses)
    if (std::find(tracked.begin(), tracked.end(), c) == tracked.end()) out.push_back(c);
  return out;
}

// Whether a results row belongs on the board: the one it names, or any whose every sequence
// has a file in its folder.
bool shows_results(const ResultsRow& r, const BoardInput& b) {
  if (!r.dataset.empty()) return r.dataset == b.dataset && r.source == b.source;
  return std::all_of(b.sequences.begin(), b.sequences.end(), [&](const Sequence& s) {
    return std::filesystem::is_regular_file(std::filesystem::path(r.folder) / (s.name + ".txt"));
  });
}

TrackerConfig results_config(const ResultsRow& r) {
  return TrackerConfig(
      {ConfigLayer{"--results " + r.name, {{"name", r.name}, {"results", r.folder}}}});
}

// Two rows of one name on a board would be indistinguishable.
void check_unique_rows(const BoardInput& b) {
  for (std::size_t i = 0; i < b.rows.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (b.rows[i].name == b.rows[j].name)
        throw InputError("", "", "name",
                         fmt::format("two rows of the {} / {} board are named {}; give the "
                                     "trackers different names",
                                     b.dataset, b.source, b.rows[i].name));
}

RunRequest request_of(const BoardInput& b) {
  std::vector<EvalSettings> settings;
  for (const NamedEvaluation& e : b.evaluations) settings.push_back(e.settings);
  return RunRequest{b.configs,       b.sequences,         b.source,
                    kTrackedClasses, std::move(settings), b.convention};
}

}  // namespace

std::optional<Leaderboard> run_leaderboard(const LeaderboardPlan& plan, const RunControl& control,
                                           const LeaderboardProgress& progress,
                                           nlohmann::ordered_json& run_info) {
  const auto start = std::chrono::steady_clock::now();
  run_info = {{"software", {{"name", "motbench"}, {"version", kVersion}}},
              {"threads", resolve_threads(control.threads)},
              {"split", plan.split},
              {"presets", plan.presets},
              {"datasets", nlohmann::ordered_json::array()}};
  // Every study is checked, against every board it would be shown on, before any sequence is
  // loaded: a study is never scored on the sequences it was tuned on.
  const std::vector<TunedStudy> studies = read_studies(plan.tuned);
  std::vector<OpenedDataset> datasets;
  for (const std::string& dataset_name : plan.datasets) {
    std::unique_ptr<Dataset> dataset = open_dataset(dataset_name, plan.data_root);
    DatasetProfile profile = dataset_profile(dataset_name, *dataset);
    for (const SourceProfile& source : profile.sources) {
      // A preset without the parameter set of a source's units is refused before any loading.
      for (const std::string& preset : plan.presets) (void)params_for(preset, source);
      for (const TunedStudy& study : studies)
        if (shown_on(study, dataset->name(), source.name))
          check_not_tuned_on(study, sequences_with_detections(*dataset, plan.split, source.name),
                             fmt::format("{} / {} / {}", dataset->name(), source.name, plan.split));
    }
    datasets.push_back({std::move(dataset), std::move(profile)});
  }
  if (!studies.empty()) {
    run_info["tuned"] = nlohmann::ordered_json::array();
    for (const TunedStudy& study : studies)
      run_info["tuned"].push_back({{"name", study.name},
                                   {"folder", study.folder},
                                   {"tuned_on", to_json(study.tuned_on)},
                                   {"offline", study.offline}});
  }

  std::vector<BoardInput> boards;
  nlohmann::ordered_json notes = nlohmann::ordered_json::array();
  for (const auto& [dataset, profile] : datasets) {
    std::vector<std::string> sources;
    for (const SourceProfile& s : profile.sources) sources.push_back(s.name);
    // Every sequence is loaded once with every source it has; sources run on shared copies.
    const auto loaded = load_dataset_sequences(*dataset, dataset->sequences(plan.split), sources,
                                               RunControl{control.threads, control.stop, {}});
    if (!loaded) return std::nullopt;
    for (const std::string& note : profile.notes) notes.push_back(note);

    const std::vector<NamedEvaluation> named = leaderboard_evaluations(profile);
    nlohmann::ordered_json info{{"name", dataset->name()},
                                {"protocol", dataset->protocol()},
                                {"evaluations", nlohmann::ordered_json::array()},
                                {"sources", nlohmann::ordered_json::object()}};
    for (const NamedEvaluation& e : named)
      info["evaluations"].push_back({{"label", e.label},
                                     {"similarity", similarity_name(e.settings.similarity.kind)},
                                     {"zero_distance", e.settings.similarity.zero_distance},
                                     {"min_height", e.settings.min_height}});
    for (const SourceProfile& source : profile.sources) {
      BoardInput b{dataset->name(),
                   source.name,
                   source.sensor,
                   {},
                   {},
                   sequences_with(*loaded, source.name),
                   named,
                   dataset->convention()};
      if (b.sequences.empty()) continue;
      nlohmann::ordered_json source_info{{"params", source.params},
                                         {"score_units", score_units_name(source.units)},
                                         {"sequences", nlohmann::ordered_json::object()},
                                         {"configurations", nlohmann::ordered_json::object()}};
      for (const Sequence& s : b.sequences) source_info["sequences"][s.name] = s.num_frames();
      for (const std::string& preset : plan.presets) {
        const std::string params = params_for(preset, source);
        b.configs.push_back(load_tracker_config(preset, params));
        b.rows.push_back({preset, std::nullopt, is_offline(b.configs.back()), params});
      }
      for (const TunedStudy& study : studies)
        if (shown_on(study, b.dataset, b.source)) {
          b.configs.push_back(study.config);
          b.rows.push_back({study.name, study.tuned_on, study.offline, ""});
        }
      for (const ResultsRow& r : plan.results)
        if (shows_results(r, b)) {
          b.configs.push_back(results_config(r));
          b.rows.push_back({r.name, std::nullopt, false, ""});
        }
      check_unique_rows(b);
      for (std::size_t c = 0; c < b.configs.size(); ++c)
        source_info["configurations"][b.rows[c].name] = b.configs[c].resolved();
      info["sources"][source.name] = std::move(source_info);
      boards.push_back(std::move(b));
    }
    run_info["datasets"].push_back(std::move(info));
  }
  if (!notes.empty()) run_info["notes"] = std::move(notes);

  // Every unit of every board in one batch, so no core idles between boards.
  std::vector<RunRequest> requests;
  std::size_t units = 0;
  for (const BoardInput& b : boards) {
    requests.push_back(request_of(b));
    units += work_units(requests.back()).size();
  }
  if (progress.start) progress.start("leaderboard", units);
  const auto results = run_requests(requests, control);
  if (!results) return std::nullopt;

  Leaderboard board;
  for (std::size_t i = 0; i < boards.size(); ++i) {
    const BoardInput& b = boards[i];
    std::vector<std::string> names;
    std::size_t frames = 0;
    for (const Sequence& s : b.sequences) {
      names.push_back(s.name);
      frames += s.num_frames();
    }
    for (std::size_t e = 0; e < b.evaluations.size(); ++e)
      for (std::size_t c = 0; c < b.configs.size(); ++c)
        board.cells.push_back(LeaderboardCell{
            b.rows[c].name, b.dataset, b.source, plan.split, b.evaluations[e].label, names,
            (*results)[i][c][e], frames, b.rows[c].tuned_on, b.rows[c].offline,
            untracked_classes(b.configs[c]), b.sensor, b.rows[c].params});
  }
  run_info["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return board;
}

}  // namespace motbench
