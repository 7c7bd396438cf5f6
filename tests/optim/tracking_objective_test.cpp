// The real objective: its scores are those of an independent track + evaluate of the same
// configuration (the full multi-class tracker, core/eval's evaluate and results JSON), they do
// not depend on the thread count, and a stop request or an unknown sequence is reported.
#include "optim/tracking_objective.hpp"

#include <gtest/gtest.h>

#include "core/eval/results_json.hpp"
#include "core/io/input_error.hpp"
#include "core/sim/synthetic_dataset.hpp"
#include "optim/default_space.hpp"
#include "optim/paired_bootstrap.hpp"
#include "optim/tuning.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/multi_class_tracker.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {
namespace {

struct Fixture {
  std::unique_ptr<Dataset> dataset;
  std::shared_ptr<const TrackingData> data;
  EvalSettings settings;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    SyntheticOptions options;
    options.train_sequences = 2;
    options.val_sequences = 1;
    options.scenario.num_frames = 60;
    Fixture out{make_synthetic_dataset(options), nullptr, {}};
    out.settings = default_settings(*find_protocol(out.dataset->protocol()));
    out.data =
        *load_tracking_data(*out.dataset, out.dataset->sequences("all"), "radar", out.settings, {});
    return out;
  }();
  return f;
}

// Tracks every class of the sequences with the full tracker, then evaluates `cls` over them.
nlohmann::ordered_json independent_scores(const TrackerConfig& config,
                                          const std::vector<std::string>& names, Category cls) {
  const Fixture& f = fixture();
  std::vector<Sequence> sequences;
  for (const auto& n : names) sequences.push_back(f.dataset->load(n, {"radar"}));
  std::vector<PerFrame<TrackedObject>> tracks;
  for (const Sequence& s : sequences) tracks.push_back(build_tracker(config).run(s, "radar"));
  std::vector<SequenceView> views;
  for (std::size_t i = 0; i < sequences.size(); ++i)
    views.push_back({sequences[i].name, sequences[i].ground_truth, tracks[i]});
  EvalSettings settings = f.settings;
  settings.classes = {cls};
  return class_metrics_to_json(evaluate(views, settings).combined.at(0));
}

TEST(TrackingObjective, ScoresEqualAnIndependentTrackAndEvaluate) {
  const TrackerConfig config = load_tracker_config("ab3dmot", "vod-smurf");
  const std::vector<std::string> names{"0000", "0002"};
  for (Category cls : {Category::Car, Category::Pedestrian, Category::Cyclist}) {
    const TrackingObjective objective(fixture().data, cls, RunControl{2, nullptr, {}});
    const Scores s = objective(config.resolved(), names);
    const auto expected = independent_scores(config, names, cls);
    EXPECT_EQ(s.get(Metric::HOTA), expected["HOTA"].get<double>()) << category_name(cls);
    EXPECT_EQ(s.get(Metric::DetA), expected["DetA"].get<double>()) << category_name(cls);
    EXPECT_EQ(s.get(Metric::AssA), expected["AssA"].get<double>()) << category_name(cls);
    EXPECT_EQ(s.get(Metric::MOTA), expected["MOTA"].get<double>()) << category_name(cls);
    EXPECT_EQ(s.get(Metric::IDF1), expected["IDF1"].get<double>()) << category_name(cls);
    EXPECT_GT(s.get(Metric::HOTA), 0.05) << category_name(cls);  // it really tracked something
  }
}

TEST(TrackingObjective, TheConfigurationJsonIsWhatIsTracked) {
  const nlohmann::json base = load_tracker_config("ab3dmot").resolved();
  nlohmann::json changed = base;
  changed["classes"]["car"]["life"]["min_hits"] = 5;
  const TrackingObjective objective(fixture().data, Category::Car, {});
  const Scores a = objective(base, {"0000"});
  const Scores b = objective(changed, {"0000"});
  EXPECT_NE(a, b);
  const auto expected =
      independent_scores(TrackerConfig({ConfigLayer{"test", changed}}), {"0000"}, Category::Car);
  EXPECT_EQ(b.get(Metric::HOTA), expected["HOTA"].get<double>());
}

TEST(TrackingObjective, ScoresDoNotDependOnTheThreadCount) {
  const nlohmann::json config = load_tracker_config("castrack", "vod-smurf").resolved();
  const std::vector<std::string> names{"0002", "0000", "0001"};
  const Scores one =
      TrackingObjective(fixture().data, Category::Pedestrian, {1, nullptr, {}})(config, names);
  EXPECT_GT(one.get(Metric::HOTA), 0.05);
  for (int threads : {2, 5})
    EXPECT_EQ(TrackingObjective(fixture().data, Category::Pedestrian, {threads, nullptr, {}})(
                  config, names),
              one)
        << threads;
}

TEST(TrackingObjective, AStopRequestThrowsTrackingStopped) {
  const std::atomic<bool> stop{true};
  const TrackingObjective objective(fixture().data, Category::Car, {2, &stop, {}});
  EXPECT_THROW(objective(load_tracker_config("ab3dmot").resolved(), {"0000"}), TrackingStopped);
}

TEST(TrackingObjective, AnUnloadedSequenceIsAnInputError) {
  const TrackingObjective objective(fixture().data, Category::Car, {});
  EXPECT_THROW(objective(load_tracker_config("ab3dmot").resolved(), {"0000", "0099"}), InputError);
}

TEST(TrackingObjective, PerSequenceMetricsCombineToTheScores) {
  const nlohmann::json config = load_tracker_config("ab3dmot", "vod-smurf").resolved();
  const std::vector<std::string> names{"0002", "0000"};
  const TrackingObjective objective(fixture().data, Category::Pedestrian, {2, nullptr, {}});
  const auto parts = objective.per_sequence(config, names);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(scores_of(combine_class_metrics(parts)), objective(config, names));
  // Each part is that sequence alone, in the order asked for.
  EXPECT_EQ(scores_of(parts[0]), objective(config, {"0002"}));
  EXPECT_EQ(scores_of(parts[1]), objective(config, {"0000"}));
}

// A preset's tuning job reports the paired bootstrap of tuned - default over the held-out
// sequences: the same interval as paired_bootstrap of the two configurations' own per-sequence
// metrics, recomputed here.
TEST(TrackingObjective, ATuningJobGivesTheHeldOutIntervalOfTunedMinusDefault) {
  const nlohmann::json config = load_tracker_config("ab3dmot", "vod-smurf").resolved();
  const TrackingObjective objective(fixture().data, Category::Car, {2, nullptr, {}});
  TuningTask task;
  task.preset = "ab3dmot";
  task.cls = "car";
  task.config = config;
  task.space = *default_space("ab3dmot", "vod-smurf");
  task.train = {"0000"};
  task.holdout = {"0001", "0002"};
  task.settings.algorithm = "SOBOL";
  task.settings.max_evaluations = 6;
  task.baseline = false;
  task.bootstrap.resamples = 500;
  const auto per_sequence = [&](const nlohmann::json& c, const std::vector<std::string>& seqs) {
    return objective.per_sequence(c, seqs);
  };
  const TuningOutcome out = run_tuning(
      task,
      [&](const nlohmann::json& c, const std::vector<std::string>& seqs) {
        return objective(c, seqs);
      },
      per_sequence);
  ASSERT_TRUE(out.holdout_gain);
  const BootstrapInterval expected =
      paired_bootstrap(objective.per_sequence(out.tuned_config, task.holdout),
                       objective.per_sequence(config, task.holdout), Metric::HOTA, task.bootstrap);
  EXPECT_EQ(to_json(*out.holdout_gain).dump(), to_json(expected).dump());
  EXPECT_DOUBLE_EQ(out.holdout_gain->estimate,
                   out.holdout_tuned->get(Metric::HOTA) - out.holdout_default->get(Metric::HOTA));
  EXPECT_EQ(out.holdout_gain->sequences, 2u);
  EXPECT_LE(out.holdout_gain->lower, out.holdout_gain->upper);
  // Without per-sequence metrics there is no interval.
  const TuningOutcome plain =
      run_tuning(task, [&](const nlohmann::json& c, const std::vector<std::string>& seqs) {
        return objective(c, seqs);
      });
  EXPECT_FALSE(plain.holdout_gain);
}

}  // namespace
}  // namespace motbench
