// The runner's unit of work and its fan-out: independent of the thread count, and tracking one
// class alone gives the same metrics as tracking it inside the full multi-class tracker.
#include "optim/track_and_evaluate.hpp"

#include <gtest/gtest.h>

#include "core/eval/protocol.hpp"
#include "core/eval/results_json.hpp"
#include "core/sim/synthetic_dataset.hpp"
#include "trackers/multi_class_tracker.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {
namespace {

struct SmallRun {
  std::unique_ptr<Dataset> dataset;
  std::vector<Sequence> sequences;
  std::vector<TrackerConfig> configs;
  EvalSettings settings;  // centre distance
  EvalSettings iou;       // 3D IoU

  RunRequest request() const {
    return {configs, sequences, "radar", settings.classes, {settings, iou}};
  }
};

SmallRun small_run() {
  SyntheticOptions options;
  options.train_sequences = 2;
  options.val_sequences = 1;
  options.scenario.num_frames = 60;
  auto dataset = make_synthetic_dataset(options);
  auto loaded = load_dataset_sequences(*dataset, dataset->sequences("all"), {"radar"}, {});
  std::vector<TrackerConfig> configs{load_tracker_config("ab3dmot"),
                                     load_tracker_config("ab3dmot-mh")};
  const EvalSettings settings = default_settings(*find_protocol(dataset->protocol()));
  EvalSettings iou = settings;
  iou.similarity.kind = SimilarityKind::Iou3d;
  return SmallRun{std::move(dataset), std::move(*loaded), std::move(configs), settings, iou};
}

std::string run_json(const SmallRun& run, int threads) {
  const RunRequest request = run.request();
  const auto result = run_configurations(request, RunControl{threads, nullptr, {}});
  EXPECT_TRUE(result.has_value());
  std::string text;
  for (const auto& per_config : *result)
    for (const Evaluation& e : per_config) text += evaluation_to_json(e).dump() + "\n";
  return text;
}

TEST(TrackAndEvaluate, UnitsAreOrderedConfigurationSequenceClass) {
  const SmallRun run = small_run();
  const auto units = work_units(run.request());
  ASSERT_EQ(units.size(), 2u * 3u * 3u);
  EXPECT_EQ(units[0].configuration, 0u);
  EXPECT_EQ(units[0].sequence, 0u);
  EXPECT_EQ(units[0].cls, Category::Car);
  EXPECT_EQ(units[1].cls, Category::Pedestrian);
  EXPECT_EQ(units[3].sequence, 1u);
  EXPECT_EQ(units[9].configuration, 1u);
  EXPECT_EQ(to_json(units[1]).dump(), R"({"class":"pedestrian","configuration":0,"sequence":0})");
}

TEST(TrackAndEvaluate, ResultsAreByteIdenticalForAnyThreadCount) {
  const SmallRun run = small_run();
  const std::string one = run_json(run, 1);
  EXPECT_EQ(run_json(run, 2), one);
  EXPECT_EQ(run_json(run, 8), one);
}

TEST(TrackAndEvaluate, OneClassAloneEqualsTheMultiClassTracker) {
  const SmallRun run = small_run();
  const Sequence& seq = run.sequences[0];
  MultiClassTracker all = build_tracker(run.configs[0]);
  const PerFrame<TrackedObject> tracks = all.run(seq, "radar");
  const SequenceView view{seq.name, seq.ground_truth, tracks};
  for (Category cls : run.settings.classes) {
    const std::vector<EvalSettings> both{run.settings, run.iou};
    const auto alone =
        track_and_evaluate(run.configs[0], seq, "radar", cls, both, FileConvention::KittiCamera);
    ASSERT_EQ(alone.size(), 2u);
    for (std::size_t e = 0; e < 2; ++e) {
      const ClassMetrics together = evaluate_sequence_class(view, cls, both[e]);
      EXPECT_EQ(class_metrics_to_json(alone[e]).dump(), class_metrics_to_json(together).dump())
          << category_name(cls);
    }
    EXPECT_GT(alone[0].count.gt_dets, 0) << category_name(cls);
    // Centre distance and 3D IoU match differently, so the two evaluations differ.
    EXPECT_NE(alone[0].hota.loc_a[0], alone[1].hota.loc_a[0]) << category_name(cls);
  }
}

TEST(TrackAndEvaluate, AStopRequestedBeforeTheRunReturnsNothing) {
  const SmallRun run = small_run();
  const std::atomic<bool> stop{true};
  EXPECT_FALSE(run_configurations(run.request(), RunControl{2, &stop, {}}).has_value());
}

}  // namespace
}  // namespace motbench
