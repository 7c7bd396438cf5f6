// Every preset ships a default parameter space, and every embedded space validates against the
// resolved configuration it was written for (the preset, with its parameter set when the space
// lives in a parameter set's folder): each path exists and holds a value of its type, or names
// the value that stands for its absence. Every space holds, for every class, the input score
// threshold of each score_threshold stage and the report threshold, in the score units of the
// detector the parameter set is for (PointRCNN logits or probabilities); its defaults lie within
// its bounds; and a path's "absent" value means what the missing path means: the configuration
// with every parameter written at its current value tracks exactly as the configuration itself.
#include "optim/default_space.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "core/data/tracking_results_file.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/sim/synthetic_dataset.hpp"
#include "support/paths.hpp"
#include "trackers/config/preset_catalog.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {
namespace {

void expect_valid(const ParameterSpace& space, const TrackerConfig& config,
                  const std::string& what) {
  const auto tracked = config.classes();
  for (Category c : tracked) {
    const ParameterSpace s = space.for_class(std::string(category_name(c)));
    EXPECT_GE(s.size(), 2u) << what << " " << category_name(c);
    EXPECT_NO_THROW(s.validate(config.resolved(), what)) << what << " " << category_name(c);
  }
}

// The score units of a detector, as its parameter set says: the range its scores take and the
// range a score threshold may sensibly span.
struct ScoreUnits {
  std::string name;
  double lowest;           // no detection scores below this
  double lowest_bound;     // a threshold's lower bound is not below this
  double highest;          // nor its upper bound above this
  double min_upper_bound;  // the report threshold reaches at least this
};

// PointRCNN on KITTI: logits from -0.85 to 16.3 (README, `motbench data info`).
const ScoreUnits kLogits{"PointRCNN logits", -0.85, -5, 16.3, 3};
// SMURF, the synthetic sensors and labels as detections: probabilities in [0.1, 1].
const ScoreUnits kProbabilities{"probabilities", 0, 0, 1, 0.5};

// The units of the scores a (parameter set, preset) pair tracks: the parameter set's detector;
// without a parameter set the preset's own defaults (CasTrack's are PointRCNN logits, the other
// presets have no score threshold and the generic spaces use probabilities).
const ScoreUnits& units_of(const std::string& params, const std::string& preset) {
  if (params == "kitti-pointrcnn") return kLogits;
  if (params == "vod-smurf") return kProbabilities;
  return preset == "castrack" ? kLogits : kProbabilities;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A parameter whose value is a detection score (a threshold on one).
bool is_score_parameter(const Parameter& p) {
  for (const char* tail : {"/min_score", "/init_score", "/post_score", "/birth_min_score"})
    if (ends_with(p.path, tail)) return true;
  return false;
}

const Parameter* find_path(const ParameterSpace& s, const std::string& path) {
  for (const Parameter& p : s.parameters())
    if (p.path == path) return &p;
  return nullptr;
}

// The thresholds every space must hold, in the units of its detector, and defaults in bounds.
void expect_thresholds(const ParameterSpace& space, const TrackerConfig& config,
                       const ScoreUnits& units, const std::string& what) {
  const nlohmann::json& resolved = config.resolved();
  for (Category c : config.classes()) {
    const std::string cls(category_name(c));
    const std::string at = what + " " + cls + " (" + units.name + ")";
    const ParameterSpace s = space.for_class(cls);
    const std::string prefix = "/classes/" + cls;

    // The report threshold: absent stands for no threshold and is the lower bound.
    const Parameter* report = find_path(s, prefix + "/report/min_score");
    if (!report) {
      ADD_FAILURE() << at << ": no parameter at " << prefix << "/report/min_score";
    } else {
      ASSERT_TRUE(report->absent.has_value()) << at << ": report/min_score needs \"absent\"";
      EXPECT_LE(*report->absent, units.lowest) << at << ": absent must mean no threshold";
      EXPECT_EQ(report->lower, *report->absent) << at;
      EXPECT_GE(report->upper, units.min_upper_bound) << at;
    }

    // The input score threshold of every score_threshold stage of the class.
    const auto& stages = resolved["classes"][cls]["preprocessing"];
    int thresholds = 0;
    for (std::size_t i = 0; i < stages.size(); ++i) {
      if (stages[i].value("type", "") != "score_threshold") continue;
      ++thresholds;
      const std::string path = prefix + "/preprocessing/" + std::to_string(i) + "/min_score";
      const Parameter* p = find_path(s, path);
      if (!p) {
        ADD_FAILURE() << at << ": no input score threshold at " << path;
        continue;
      }
      if (!stages[i].contains("min_score")) {
        // The component's default is no threshold: absent must drop no detection.
        ASSERT_TRUE(p->absent.has_value()) << at << ": " << path << " is missing: needs \"absent\"";
        EXPECT_LE(*p->absent, units.lowest) << at << " " << path;
        EXPECT_GE(*p->absent, p->lower) << at << " " << path;
      }
    }
    EXPECT_GE(thresholds, 1) << at << ": the preset has no score_threshold stage";

    // Every score parameter in the units of the detector (a generic space of the wrong units
    // used for a parameter set fails here).
    for (const Parameter& p : s.parameters()) {
      if (!is_score_parameter(p)) continue;
      EXPECT_GE(p.lower, units.lowest_bound) << at << " " << p.path;
      EXPECT_LE(p.upper, units.highest) << at << " " << p.path;
    }
    if (&units == &kLogits) {
      const Parameter* p = find_path(s, prefix + "/report/min_score");
      if (p) {
        EXPECT_GT(p->upper, 1.0) << at << ": a logit threshold reaching only 1";
      }
    }

    // The configuration's values (absent ones included) lie within the bounds.
    const std::vector<double> values = s.read(resolved);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Parameter& p = s.parameters()[i];
      EXPECT_GE(values[i], p.lower) << at << " " << p.path;
      EXPECT_LE(values[i], p.upper) << at << " " << p.path;
    }
  }
}

// The configuration with every parameter of every class written at its current value (the
// missing paths created at their "absent" values).
nlohmann::json applied_at_current_values(const ParameterSpace& space, const TrackerConfig& config) {
  nlohmann::json out = config.resolved();
  for (Category c : config.classes()) {
    const ParameterSpace s = space.for_class(std::string(category_name(c)));
    out = s.apply(out, s.read(config.resolved()));
  }
  return out;
}

TEST(DefaultSpace, EveryPresetShipsOneThatValidatesAgainstItsConfiguration) {
  ASSERT_FALSE(preset_names().empty());
  for (const std::string& preset : preset_names()) {
    const auto space = default_space(preset);
    ASSERT_TRUE(space.has_value()) << "no optim/spaces/" << preset << ".json";
    // A preset that extends another tunes the other's space.
    EXPECT_EQ(space->preset(), extended_preset(preset).value_or(preset));
    expect_valid(*space, load_tracker_config(preset), preset);
  }
}

TEST(DefaultSpace, TheSpaceChosenForEveryParameterSetValidates) {
  for (const std::string& params : params_names())
    for (const std::string& preset : preset_names()) {
      if (!has_params(params, preset)) continue;
      const auto space = default_space(preset, params);
      ASSERT_TRUE(space.has_value()) << preset;
      expect_valid(*space, load_tracker_config(preset, params), params + "/" + preset);
    }
}

TEST(DefaultSpace, EveryEmbeddedFileNamesAPresetAndItsParameterSet) {
  ASSERT_FALSE(embedded_space_files().empty());
  for (const EmbeddedFile& f : embedded_space_files()) {
    const std::string path(f.path);
    const ParameterSpace space = embedded_space(path);
    const auto slash = path.find('/');
    const std::string params = slash == std::string::npos ? "" : path.substr(0, slash);
    const std::string preset =
        path.substr(slash == std::string::npos ? 0 : slash + 1,
                    path.size() - (slash == std::string::npos ? 0 : slash + 1) - 5);
    EXPECT_EQ(space.preset(), preset) << path;
    ASSERT_TRUE(preset_json(preset).has_value()) << path;
    if (!params.empty()) {
      ASSERT_TRUE(params_json(params, preset).has_value()) << path;
    }
    expect_valid(space, load_tracker_config(preset, params), path);
  }
}

TEST(DefaultSpace, EveryEmbeddedSpaceHoldsTheInputAndReportThresholdsOfEveryClassInItsUnits) {
  for (const EmbeddedFile& f : embedded_space_files()) {
    const std::string path(f.path);
    const ParameterSpace space = embedded_space(path);
    const auto slash = path.find('/');
    const std::string params = slash == std::string::npos ? "" : path.substr(0, slash);
    expect_thresholds(space, load_tracker_config(space.preset(), params),
                      units_of(params, space.preset()), path);
  }
}

TEST(DefaultSpace, TheSpaceChosenForEveryParameterSetIsInItsDetectorsScoreUnits) {
  // Also where a parameter set falls back to the preset's generic space: its bounds must be in
  // the parameter set's units.
  for (const std::string& params : params_names())
    for (const std::string& preset : preset_names()) {
      if (!has_params(params, preset)) continue;
      const auto space = default_space(preset, params);
      ASSERT_TRUE(space.has_value()) << params << "/" << preset;
      expect_thresholds(*space, load_tracker_config(preset, params), units_of(params, preset),
                        params + "/" + preset + " -> " + space->source());
    }
}

TEST(DefaultSpace, APresetThatExtendsAnotherAndShipsNoSpaceTunesTheOthers) {
  for (const std::string params : {"", "kitti-pointrcnn", "vod-smurf"}) {
    const auto space = default_space("ab3dmot-mh-doppler", params);
    ASSERT_TRUE(space.has_value()) << params;
    EXPECT_EQ(space->source(), default_space("ab3dmot-mh", params)->source()) << params;
  }
}

TEST(DefaultSpace, AParameterSetWithoutItsOwnSpaceUsesThePresets) {
  const auto own = default_space("ab3dmot", "kitti-pointrcnn");
  ASSERT_TRUE(own.has_value());
  EXPECT_EQ(own->source(), "optim/spaces/kitti-pointrcnn/ab3dmot.json");
  // CasTrack's own defaults are PointRCNN logits, so kitti-pointrcnn uses the preset's space;
  // SimpleTrack's are probabilities, as vod-smurf's.
  const auto fallback = default_space("castrack", "kitti-pointrcnn");
  ASSERT_TRUE(fallback.has_value());
  EXPECT_EQ(fallback->source(), "optim/spaces/castrack.json");
  const auto simpletrack = default_space("simpletrack", "vod-smurf");
  ASSERT_TRUE(simpletrack.has_value());
  EXPECT_EQ(simpletrack->source(), "optim/spaces/simpletrack.json");
  // The presets without a score threshold have generic spaces in probabilities: PointRCNN's
  // logits need their own.
  for (const char* preset : {"ab3dmot-mh", "ab3dmot-all", "centerpoint"}) {
    const auto logits = default_space(preset, "kitti-pointrcnn");
    ASSERT_TRUE(logits.has_value()) << preset;
    EXPECT_EQ(logits->source(), std::string("optim/spaces/kitti-pointrcnn/") + preset + ".json");
  }
  EXPECT_FALSE(default_space("no-such-preset").has_value());
}

TEST(DefaultSpace, ApplyingAnAbsentValueCreatesItsPath) {
  const TrackerConfig config = load_tracker_config("ab3dmot", "kitti-pointrcnn");
  const auto space = default_space("ab3dmot", "kitti-pointrcnn");
  ASSERT_TRUE(space.has_value());
  const nlohmann::json::json_pointer report("/classes/car/report/min_score");
  const nlohmann::json::json_pointer input("/classes/car/preprocessing/0/min_score");
  ASSERT_FALSE(config.resolved().contains(report));
  ASSERT_FALSE(config.resolved().contains(input));
  const nlohmann::json applied = applied_at_current_values(*space, config);
  ASSERT_TRUE(applied.contains(report));
  ASSERT_TRUE(applied.contains(input));
  EXPECT_EQ(applied[report].get<double>(), -2.0);
  EXPECT_EQ(applied[input].get<double>(), -2.0);
  EXPECT_EQ(applied[nlohmann::json::json_pointer("/classes/car/preprocessing/0/type")],
            "score_threshold");
}

// Tracks `sequences` with the configuration and with every parameter of its default space
// written at its current value; the outputs must be the same bytes (an "absent" value means
// what the missing path means: no threshold for these detections).
void expect_absent_changes_nothing(const std::string& params, const Dataset& dataset,
                                   const std::vector<Sequence>& sequences,
                                   const std::string& source) {
  std::size_t rows = 0;
  for (const std::string& preset : preset_names()) {
    if (!params.empty() && !has_params(params, preset)) continue;
    const TrackerConfig config = load_tracker_config(preset, params);
    const auto space = default_space(preset, params);
    ASSERT_TRUE(space.has_value()) << preset;
    const TrackerConfig applied(
        {ConfigLayer{"applied", applied_at_current_values(*space, config)}});
    const nlohmann::json::json_pointer report("/classes/car/report/min_score");
    ASSERT_FALSE(config.resolved().contains(report)) << preset;
    ASSERT_TRUE(applied.resolved().contains(report)) << preset << ": the path was not created";
    MultiClassTracker original = build_tracker(config), with_values = build_tracker(applied);
    for (const Sequence& s : sequences) {
      const auto a = original.run(s, source);
      const auto b = with_values.run(s, source);
      const std::string text = format_tracking_results(a, dataset.convention());
      EXPECT_EQ(text, format_tracking_results(b, dataset.convention()))
          << params << "/" << preset << " on " << s.name << " (" << source << ")";
      rows += std::count(text.begin(), text.end(), '\n');
    }
  }
  EXPECT_GT(rows, 1000u) << params << " on " << source;
}

TEST(DefaultSpace, AbsentValuesTrackAsTheMissingPathsOnSyntheticRadar) {
  SyntheticOptions options;
  options.train_sequences = 1;
  options.val_sequences = 1;
  options.scenario.num_frames = 80;
  const auto dataset = make_synthetic_dataset(options);
  std::vector<Sequence> sequences;
  for (const std::string& s : dataset->sequences("all"))
    sequences.push_back(dataset->load(s, {"radar"}));
  for (const std::string params : {"", "vod-smurf"})
    expect_absent_changes_nothing(params, *dataset, sequences, "radar");
}

TEST(DefaultSpace, AbsentValuesTrackAsTheMissingPathsOnKittiPointRcnn) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  const auto dataset = open_dataset("kitti", test::data_dir());
  std::vector<Sequence> sequences;
  for (const std::string s : {"0001", "0006", "0019"})
    sequences.push_back(dataset->load(s, {"pointrcnn"}));
  expect_absent_changes_nothing("kitti-pointrcnn", *dataset, sequences, "pointrcnn");
}

TEST(DefaultSpace, AbsentValuesTrackAsTheMissingPathsOnVodSmurf) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod");
  const auto dataset = open_dataset("vod", test::data_dir());
  std::vector<Sequence> sequences;
  for (const std::string& s : dataset->sequences("all"))
    if (dataset->has_detections(s, "smurf")) sequences.push_back(dataset->load(s, {"smurf"}));
  ASSERT_FALSE(sequences.empty());
  expect_absent_changes_nothing("vod-smurf", *dataset, sequences, "smurf");
}

}  // namespace
}  // namespace motbench

namespace motbench {
namespace {

// The offline filter's threshold joins the space for one class, in the parameter set's units,
// absent at its lower bound (below every score: no track dropped).
TEST(OfflineFilter, AddsOneThresholdPerClassInTheScoreUnits) {
  const ParameterSpace base = *default_space("ab3dmot", "kitti-pointrcnn");
  const ParameterSpace logits = with_offline_filter(base, "car", "kitti-pointrcnn");
  ASSERT_EQ(logits.size(), base.size() + 1);
  const Parameter& added = logits.parameters().back();
  EXPECT_EQ(added.name, "offline_min_mean_score");
  EXPECT_EQ(added.path, "/classes/car/offline_filter/min_mean_score");
  EXPECT_EQ(added.lower, -2);
  EXPECT_EQ(added.upper, 10);
  EXPECT_EQ(added.absent, -2);
  EXPECT_EQ(added.classes, std::vector<std::string>{"car"});
  EXPECT_EQ(logits.source(), base.source());
  const ParameterSpace probabilities = with_offline_filter(base, "cyclist", "vod-smurf");
  const Parameter& probability = probabilities.parameters().back();
  EXPECT_EQ(probability.lower, 0);
  EXPECT_EQ(probability.upper, 1);
  EXPECT_EQ(probability.absent, 0);
}

}  // namespace
}  // namespace motbench
