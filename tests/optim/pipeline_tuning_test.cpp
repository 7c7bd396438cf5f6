// Pipeline tuning on hand-made sequences whose right tracker is known: cars 1 m long moving
// 3 m per frame (30 m/s at 10 Hz), detected exactly. A box's overlap with its own box of the
// frame before is 0, so only a centre-distance similarity with a threshold of at least 3 m
// links the frames; the search must find that combination and its threshold (the catalogue's
// default, 2 m, fails). Then the held-out bootstrap interval and the default preset, checked
// against an independent track + evaluate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/eval/evaluation.hpp"
#include "core/eval/protocol.hpp"
#include "core/io/input_error.hpp"
#include "optim/paired_bootstrap.hpp"
#include "optim/pipeline_report.hpp"
#include "optim/pipeline_tuning.hpp"
#include "optim/tracking_objective.hpp"
#include "support/similarity_catalogue.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {
namespace {

using nlohmann::json;

constexpr double kStep = 3.0;  // metres per frame along x

// Three cars 15 m apart in y, boxes 1 x 1 x 1.5 m, each detected exactly (score 1, "labels"),
// moving `step` m per frame from frame `first` on.
Sequence moving_cars(const std::string& name, std::size_t frames, int first_id, double step = kStep,
                     std::size_t first = 0) {
  Sequence s;
  s.name = name;
  s.ground_truth.resize(frames);
  auto& detections = s.detections["labels"];
  detections.resize(frames);
  for (std::size_t k = 0; k < frames; ++k) {
    s.timestamps.push_back(0.1 * static_cast<double>(k));
    if (k < first) continue;
    for (int j = 0; j < 3; ++j) {
      Box b;
      b.x = -40 + 2 * j + step * static_cast<double>(k);
      b.y = 15.0 * j;
      b.z = 0.75;
      b.l = 1;
      b.w = 1;
      b.h = 1.5;
      GroundTruthObject g;
      g.track_id = first_id + j;
      g.category = Category::Car;
      g.type = "Car";
      g.box = b;
      s.ground_truth[k].push_back(g);
      Detection d;
      d.category = Category::Car;
      d.box = b;
      d.score = 1;
      detections[k].push_back(d);
    }
  }
  return s;
}

EvalSettings car_settings() {
  EvalSettings s = default_settings(vod_protocol());
  s.similarity = {SimilarityKind::CenterDistance, 4.0};
  s.classes = {Category::Car};
  return s;
}

// Train: two sequences of 20 frames; held out: 10 and 40 frames.
const std::vector<std::string> kTrain{"t0", "t1"}, kHoldout{"h0", "h1"};

std::shared_ptr<const TrackingData> cars_data() {
  static const auto data = std::make_shared<const TrackingData>(
      TrackingData{{moving_cars("t0", 20, 0), moving_cars("t1", 20, 10), moving_cars("h0", 10, 20),
                    moving_cars("h1", 40, 30)},
                   "labels",
                   car_settings()});
  return data;
}

json catalogue() {
  return json::parse(test::similarity_catalogue_json());
}

std::vector<PipelineCandidate> combinations(std::vector<RejectedCombination>* rejected) {
  return PipelineSpace::parse(catalogue(), "cars.json").combinations("car", rejected);
}

SequenceObjective cars_objective() {
  const TrackingObjective objective(cars_data(), Category::Car, RunControl{2, nullptr, {}});
  return [objective](const json& config, const std::vector<std::string>& sequences) {
    return objective.per_sequence(config, sequences);
  };
}

// Tracks and evaluates `config` on the named sequences without the objective: the full tracker,
// then core/eval's evaluate.
std::vector<ClassMetrics> independent_per_sequence(const json& config,
                                                   const std::vector<std::string>& names) {
  std::vector<const Sequence*> sequences;
  for (const auto& n : names)
    for (const Sequence& s : cars_data()->sequences)
      if (s.name == n) sequences.push_back(&s);
  std::vector<PerFrame<TrackedObject>> tracks;
  const TrackerConfig tracker({ConfigLayer{"independent", config}});
  for (const Sequence* s : sequences) tracks.push_back(build_tracker(tracker).run(*s, "labels"));
  std::vector<SequenceView> views;
  for (std::size_t i = 0; i < sequences.size(); ++i)
    views.push_back({sequences[i]->name, sequences[i]->ground_truth, tracks[i]});
  std::vector<ClassMetrics> out;
  for (auto& s : evaluate(views, car_settings()).sequences) out.push_back(s.classes.at(0));
  return out;
}

Scores independent_scores(const json& config, const std::vector<std::string>& names) {
  return scores_of(combine_class_metrics(independent_per_sequence(config, names)));
}

PipelineTuningTask cars_task(std::vector<PipelineCandidate> candidates) {
  PipelineTuningTask t;
  t.cls = "car";
  t.candidates = std::move(candidates);
  t.train = kTrain;
  t.holdout = kHoldout;
  t.settings.max_evaluations = 30;  // 3 -> 1 candidates: 5 evaluations each, then 20
  t.settings.eta = 3;
  t.settings.finalists = 1;
  t.data = {{"test", "moving cars"}};
  return t;
}

// A new track in every frame: each TP pairs a ground-truth id with a tracker id seen in that
// frame only, so A = 1 / (1 + (N - 1)) = 1 / N on a sequence of N frames; every ground-truth
// box is matched (similarity 1), so DetA = 1 and HOTA = sqrt(AssA).
TEST(PipelineTuning, TheSearchFindsTheOnlyCombinationThatTracks) {
  std::vector<RejectedCombination> rejected;
  const auto candidates = combinations(&rejected);
  ASSERT_EQ(candidates.size(), 3u);
  EXPECT_TRUE(rejected.empty());
  const PipelineTuningTask task = cars_task(candidates);
  const PipelineTuningOutcome out = run_pipeline_tuning(task, cars_objective());

  const PipelineChoice& c = out.choice;
  ASSERT_EQ(c.chosen, 2u);
  EXPECT_EQ(c.best, 2u);
  EXPECT_EQ(out.candidates[c.chosen].components.at("similarity"), "center_distance_3d");
  const double threshold = c.tuned_config["classes"]["car"]["similarity"]["threshold"];
  EXPECT_GE(threshold, kStep);
  EXPECT_LE(threshold, 5.0);
  // The default threshold (2 m) does not link the frames: the numbers had to be searched.
  EXPECT_FALSE(c.search.records[2].best_is_default);
  EXPECT_EQ(c.train_tuned.get(Metric::HOTA), 1.0);
  ASSERT_TRUE(out.holdout_tuned);
  EXPECT_NEAR(out.holdout_tuned->get(Metric::HOTA), 1.0, 1e-12);
  EXPECT_NEAR(out.holdout_tuned->get(Metric::AssA), 1.0, 1e-12);
  EXPECT_NEAR(out.holdout_tuned->get(Metric::DetA), 1.0, 1e-12);
  EXPECT_EQ(*out.holdout_tuned, independent_scores(c.tuned_config, kHoldout));

  // Halving: rung 0 gives each of the 3 candidates 30 / 2 / 3 = 5 evaluations, rung 1 gives
  // the survivor 15 more.
  ASSERT_EQ(c.search.rungs.size(), 2u);
  EXPECT_EQ(c.search.rungs[0].budget, 5u);
  EXPECT_EQ(c.search.rungs[1].budget, 20u);
  EXPECT_EQ(c.search.finalists, (std::vector<std::size_t>{2}));
  EXPECT_EQ(c.search.records[2].rung, 1u);
  EXPECT_EQ(c.search.records[2].evaluations, 20u);

  // The overlaps, at their best threshold: AssA = 1 / 20 on train; held out (10 and 40 frames,
  // 3 cars): AssA = (30 x 1/10 + 120 x 1/40) / 150 = 0.04.
  for (std::size_t i : {0u, 1u}) {
    const CandidateRecord& r = c.search.records[i];
    EXPECT_EQ(r.rung, 0u) << i;
    EXPECT_EQ(r.evaluations, 5u) << i;
    EXPECT_NEAR(r.scores.get(Metric::AssA), 1.0 / 20, 1e-12) << i;
    EXPECT_NEAR(r.scores.get(Metric::DetA), 1.0, 1e-12) << i;
    EXPECT_NEAR(r.scores.get(Metric::HOTA), std::sqrt(1.0 / 20), 1e-12) << i;
    const Scores held_out = independent_scores(r.config, kHoldout);
    EXPECT_NEAR(held_out.get(Metric::AssA), 0.04, 1e-12) << i;
    EXPECT_NEAR(held_out.get(Metric::HOTA), 0.2, 1e-12) << i;
  }

  // No preset: the default is candidate 0's own configuration (iou_3d), scored on the
  // held-out split as on train.
  EXPECT_EQ(c.default_candidate, 0u);
  EXPECT_NEAR(c.train_default.get(Metric::HOTA), std::sqrt(1.0 / 20), 1e-12);
  ASSERT_TRUE(out.holdout_default);
  EXPECT_NEAR(out.holdout_default->get(Metric::HOTA), 0.2, 1e-12);
  ASSERT_TRUE(out.holdout_gain);
  EXPECT_NEAR(out.holdout_gain->estimate, 0.8, 1e-12);
  EXPECT_TRUE(out.presets_holdout.empty());
  EXPECT_FALSE(out.holdout_gain_over_best_preset);
}

// The class pipeline of the combinations with an overlap similarity, as a preset writes it.
json preset_pipeline() {
  return json::parse(R"({"gate": true, "ego_motion": false,
      "prediction": {"type": "detection_velocity", "velocity": "zero"},
      "similarity": {"type": "iou_3d", "threshold": 0.01},
      "association": {"type": "hungarian"},
      "life": {"type": "count", "min_hits": 1, "max_age": 1}})");
}

// A preset candidate for class car: the pipeline, its space (the threshold, or none).
PipelineCandidate preset(const std::string& name, const json& pipeline, bool with_space) {
  const ParameterSpace space =
      with_space ? ParameterSpace::parse(json::parse(R"({"parameters": [{"name": "max_distance",
                     "path": "/classes/{class}/similarity/threshold", "type": "real",
                     "bounds": [0.3, 5]}]})"),
                                         name + "-space.json")
                 : ParameterSpace();
  return preset_candidate(name, "", {{"name", name}, {"classes", {{"car", pipeline}}}}, space,
                          "car");
}

TEST(PipelineTuning, TheHeldOutIntervalIsThePairedBootstrapOfTheDefaultPreset) {
  // "silent" reports nothing (HOTA 0); "near" is the centre distance at 2 m (HOTA sqrt(1/20) on
  // train), its space the threshold. Both before the 3 combinations.
  json silent = preset_pipeline(), near = preset_pipeline();
  silent["report"] = {{"min_score", 2}};  // above every score
  near["similarity"] = {{"type", "center_distance_3d"}, {"threshold", 2}};
  std::vector<PipelineCandidate> candidates{preset("silent", silent, false),
                                            preset("near", near, true)};
  for (auto& c : combinations(nullptr)) candidates.push_back(std::move(c));
  PipelineTuningTask task = cars_task(candidates);
  // Plain Sobol points (x = 0.3 + 4.7 u for u = 0, 0.5, 0.75, ...: 3.825 m is the third);
  // budget 60: 5 -> 2 -> 1 candidates, 20 / 5 = 4 evaluations each at rung 0, so "near" and the
  // centre-distance combination both reach HOTA 1 there and "near" (earlier) wins every tie.
  task.settings.study.algorithm = "SOBOL";
  task.settings.study.seed = 0;
  task.settings.max_evaluations = 60;
  task.bootstrap.seed = 11;
  task.bootstrap.resamples = 500;
  const PipelineTuningOutcome out = run_pipeline_tuning(task, cars_objective());
  const PipelineChoice& c = out.choice;

  // The default is the preset whose own configuration scores best on train: "near", not the
  // first preset.
  EXPECT_EQ(c.default_candidate, 1u);
  EXPECT_EQ(out.candidates[c.default_candidate].name, "preset:near");
  EXPECT_EQ(c.train_default, independent_scores(candidates[1].config, kTrain));
  EXPECT_NEAR(c.train_default.get(Metric::HOTA), std::sqrt(1.0 / 20), 1e-12);

  EXPECT_EQ(c.search.finalists, (std::vector<std::size_t>{1}));
  EXPECT_EQ(c.search.records[4].rung, 1u);
  // one-se: the finalist and the other preset; "silent" is 1 below with a standard error of 0.
  EXPECT_EQ(c.pool, (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(c.chosen, 1u);
  EXPECT_NEAR(c.tuned_config["classes"]["car"]["similarity"]["threshold"].get<double>(), 3.825,
              1e-12);
  EXPECT_EQ(c.train_tuned.get(Metric::HOTA), 1.0);

  // Held out: every preset's own configuration, and the gain over the default.
  ASSERT_EQ(out.presets_holdout.size(), 2u);
  EXPECT_EQ(out.presets_holdout[0].name, "preset:silent");
  EXPECT_EQ(out.presets_holdout[0].scores.get(Metric::HOTA), 0.0);
  EXPECT_EQ(out.presets_holdout[1].name, "preset:near");
  EXPECT_NEAR(out.presets_holdout[1].scores.get(Metric::HOTA), 0.2, 1e-12);
  ASSERT_TRUE(out.holdout_default);
  EXPECT_EQ(*out.holdout_default, out.presets_holdout[1].scores);

  const auto tuned = independent_per_sequence(c.tuned_config, kHoldout);
  const auto untuned = independent_per_sequence(candidates[1].config, kHoldout);
  const BootstrapInterval expected = paired_bootstrap(tuned, untuned, Metric::HOTA, task.bootstrap);
  ASSERT_TRUE(out.holdout_gain);
  const BootstrapInterval& gain = *out.holdout_gain;
  EXPECT_EQ(gain.estimate, expected.estimate);
  EXPECT_EQ(gain.lower, expected.lower);
  EXPECT_EQ(gain.upper, expected.upper);
  EXPECT_EQ(gain.standard_error, expected.standard_error);
  EXPECT_EQ(gain.level, expected.level);
  EXPECT_EQ(gain.resamples, 500u);
  EXPECT_EQ(gain.seed, 11u);
  EXPECT_EQ(gain.sequences, 2u);
  // By hand: per sequence 1 - sqrt(1/10) and 1 - sqrt(1/40), both sequences 1 - 0.2; with 500
  // resamples each extreme (both draws the same sequence, probability 1/4) is well beyond the
  // 2.5 % tails, so the interval spans exactly the two.
  EXPECT_NEAR(gain.estimate, 0.8, 1e-12);
  EXPECT_NEAR(gain.lower, 1 - std::sqrt(0.1), 1e-12);
  EXPECT_NEAR(gain.upper, 1 - std::sqrt(1.0 / 40), 1e-12);
  EXPECT_GT(gain.standard_error, 0.0);
  // "near" is also the best preset on the held-out split.
  ASSERT_TRUE(out.holdout_gain_over_best_preset);
  EXPECT_EQ(out.holdout_gain_over_best_preset->lower, expected.lower);
  EXPECT_EQ(out.holdout_gain_over_best_preset->upper, expected.upper);
}

// A given configuration (tune --candidates): the centre distance at 4 m, evaluated as it is.
PipelineCandidate given_centre_distance(int min_hits) {
  json pipeline = preset_pipeline();
  pipeline["similarity"] = {{"type", "center_distance_3d"}, {"threshold", 4}};
  pipeline["life"]["min_hits"] = min_hits;
  return given_candidate("far", "far/tracker.json",
                         {{"name", "far"}, {"classes", {{"car", pipeline}}}}, "car");
}

TEST(PipelineTuning, OneSeRanksAGivenConfigurationAsSimpleAsAPresetAsShipped) {
  // The combinations, then the given configuration: it tracks exactly (HOTA 1 on train, as the
  // tuned centre-distance combination does), so one-se prefers it to the new combination.
  std::vector<PipelineCandidate> candidates = combinations(nullptr);
  candidates.push_back(given_centre_distance(1));
  const PipelineTuningTask task = cars_task(candidates);
  const PipelineTuningOutcome out = run_pipeline_tuning(task, cars_objective());
  const PipelineChoice& c = out.choice;
  EXPECT_EQ(out.candidates[3].name, "given:far");
  EXPECT_EQ(out.candidates[3].components.at("given"), "far/tracker.json");
  EXPECT_EQ(c.search.records[3].evaluations, 1u);  // nothing to search
  EXPECT_TRUE(c.search.records[3].best_is_default);
  EXPECT_EQ(c.search.records[3].scores.get(Metric::HOTA), 1.0);
  EXPECT_NE(std::find(c.pool.begin(), c.pool.end(), 3u), c.pool.end());
  EXPECT_EQ(c.chosen, 3u);
  EXPECT_EQ(c.tuned_config, candidates[3].config);
  // Not a preset: the default stays the first combination, and no preset is scored held out.
  EXPECT_EQ(c.default_candidate, 0u);
  EXPECT_TRUE(out.presets_holdout.empty());
  ASSERT_TRUE(out.holdout_tuned);
  EXPECT_EQ(*out.holdout_tuned, independent_scores(candidates[3].config, kHoldout));
  EXPECT_FALSE(out.cv_choice);
}

TEST(PipelineTuning, AChosenOfflineFilterIsLabelledInStudyJsonAndSummary) {
  // The given configuration of the test above with AB3DMOT's offline track filter: every
  // score is 1, so no track is dropped and it is chosen as before; what uses later frames is
  // labelled offline in study.json (the class and the study) and in summary.md's table.
  PipelineCandidate given = given_centre_distance(1);
  given.config["classes"]["car"]["offline_filter"] = {{"min_mean_score", 0.5}};
  std::vector<PipelineCandidate> candidates = combinations(nullptr);
  candidates.push_back(given);
  const PipelineTuningOutcome out = run_pipeline_tuning(cars_task(candidates), cars_objective());
  ASSERT_EQ(out.choice.chosen, 3u);
  const json study = pipeline_study_json({out}, json(), 0);
  EXPECT_EQ(study["offline"], true);
  EXPECT_EQ(study["classes"]["car"]["offline"], true);
  const std::string md = pipeline_summary_markdown({out});
  EXPECT_NE(md.find("| car | given:far (offline) |"), std::string::npos) << md;
  EXPECT_NE(md.find("(offline): the pipeline drops whole tracks by their mean score"),
            std::string::npos)
      << md;
  // The same search without the filter: nothing labelled.
  std::vector<PipelineCandidate> online = combinations(nullptr);
  online.push_back(given_centre_distance(1));
  const PipelineTuningOutcome plain = run_pipeline_tuning(cars_task(online), cars_objective());
  EXPECT_EQ(pipeline_study_json({plain}, json(), 0)["classes"]["car"]["offline"], false);
  EXPECT_EQ(pipeline_summary_markdown({plain}).find("offline"), std::string::npos);
}

TEST(PipelineTuning, TheCvRuleComparesGivenConfigurationsWithTheCrossValidatedSearch) {
  // Training sequences f0, s0, f1, s1 of 25 frames, the cars from frame 5 on: f* move 3 m per
  // frame, s* 1 m. Two folds (round robin): fold 1 trains on s0, s1, where the catalogue's
  // default 2 m already links the frames (HOTA 1, kept: ties keep the default), and fails on
  // f0, f1 (a new track in every frame: AssA 1/20, DetA 1); fold 2 trains on f0, f1 (threshold
  // >= 3 m) and tracks s0, s1 exactly. Pooled over the four: AssA = (120 / 20 + 120) / 240 =
  // 0.525, HOTA = sqrt(0.525). The given configuration (4 m, min_hits 2) misses each car's
  // first frame — frame 5 is past the first min_hits frames — on every sequence: 57 of 60 boxes,
  // DetA = 0.95, AssA = 19 / 20 = 0.95, HOTA 0.95 on each, so the paired bootstrap's standard
  // error against the tuned combination (HOTA 1 on each) is 0 and one-se takes the combination;
  // the cv rule takes the given configuration, since 0.95 >= sqrt(0.525).
  const auto data = std::make_shared<const TrackingData>(
      TrackingData{{moving_cars("f0", 25, 0, 3, 5), moving_cars("s0", 25, 10, 1, 5),
                    moving_cars("f1", 25, 20, 3, 5), moving_cars("s1", 25, 30, 1, 5),
                    moving_cars("h0", 25, 40, 3, 5)},
                   "labels",
                   car_settings()});
  const TrackingObjective objective(data, Category::Car, RunControl{2, nullptr, {}});
  const SequenceObjective evaluate = [objective](const json& config,
                                                 const std::vector<std::string>& sequences) {
    return objective.per_sequence(config, sequences);
  };
  std::vector<PipelineCandidate> candidates = combinations(nullptr);
  candidates.push_back(given_centre_distance(2));
  PipelineTuningTask task = cars_task(candidates);
  task.train = {"f0", "s0", "f1", "s1"};
  task.holdout = {"h0"};
  task.folds = 2;
  task.selection = SelectionRule::CrossValidated;
  task.settings.max_evaluations = 90;  // enough for fold 2 to reach 3 m and more
  const PipelineTuningOutcome out = run_pipeline_tuning(task, evaluate);

  ASSERT_EQ(out.folds.size(), 2u);
  EXPECT_EQ(out.folds[0].fold.train, (std::vector<std::string>{"s0", "s1"}));
  EXPECT_NEAR(out.folds[0].holdout_tuned.get(Metric::AssA), 1.0 / 20, 1e-12);
  EXPECT_EQ(out.folds[0].choice.chosen, 2u);
  EXPECT_EQ(out.folds[1].choice.chosen, 2u);
  EXPECT_NEAR(out.folds[1].holdout_tuned.get(Metric::HOTA), 1.0, 1e-12);
  ASSERT_TRUE(out.cv_pooled_tuned);
  EXPECT_NEAR(out.cv_pooled_tuned->get(Metric::HOTA), std::sqrt(0.525), 1e-12);

  const PipelineChoice& c = out.choice;
  // What one-se alone picked on the whole training split: the tuned centre distance.
  EXPECT_EQ(c.pool[c.selection.chosen], 2u);
  EXPECT_EQ(c.search.records[2].scores.get(Metric::HOTA), 1.0);
  ASSERT_TRUE(out.cv_choice);
  const CrossValidatedChoice& cv = *out.cv_choice;
  EXPECT_EQ(cv.search_pooled, out.cv_pooled_tuned->get(Metric::HOTA));
  EXPECT_EQ(cv.fixed, 3u);
  EXPECT_NEAR(cv.fixed_train, 0.95, 1e-12);
  EXPECT_TRUE(cv.fixed_chosen);
  EXPECT_EQ(c.chosen, 3u);
  EXPECT_EQ(c.tuned_config, candidates[3].config);
  EXPECT_NEAR(c.train_tuned.get(Metric::HOTA), 0.95, 1e-12);
  ASSERT_TRUE(out.holdout_tuned);
  EXPECT_NEAR(out.holdout_tuned->get(Metric::HOTA), 0.95, 1e-12);

  // Without folds the rule is refused before any evaluation.
  task.folds = 0;
  EXPECT_THROW(run_pipeline_tuning(task, evaluate), InputError);
}

}  // namespace
}  // namespace motbench
