// Sensor fidelity: every preset's HOTA on real detections against its HOTA on a model's
// simulations of the same ground truth — equal for a perfect sensor standing in for the labels,
// independent of the thread count, seed k's simulation the same whatever the number of seeds.
#include "results/sensor_fidelity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/io/input_error.hpp"
#include "core/sim/synthetic_dataset.hpp"
#include "optim/track_and_evaluate.hpp"
#include "results/leaderboard_run.hpp"
#include "trackers/config/preset_catalog.hpp"

namespace motbench {
namespace {

// Two synthetic sequences of 80 frames with their labels as the "real" detections (score 1).
std::vector<Sequence> labelled_sequences() {
  SyntheticOptions options;
  options.train_sequences = 1;
  options.val_sequences = 1;
  options.scenario.num_frames = 80;
  const auto dataset = make_synthetic_dataset(options);
  return *load_dataset_sequences(*dataset, dataset->sequences("all"), {"labels"}, {});
}

FidelityRequest request_of(const std::vector<Sequence>& sequences, const std::string& model,
                           std::size_t seeds) {
  return FidelityRequest{sequences,
                         synthetic_profile().source("labels"),
                         sim::sensor_model_preset(model),
                         default_settings(*find_protocol("vod")),
                         FileConvention::KittiCamera,
                         leaderboard_presets(preset_names()),
                         7,
                         seeds};
}

FidelityTable measure(const FidelityRequest& request, int threads) {
  const auto table = measure_fidelity(request, RunControl{threads, nullptr, {}});
  EXPECT_TRUE(table.has_value());
  return *table;
}

TEST(SensorFidelity, APerfectSensorForTheLabelsScoresAsTheLabels) {
  const std::vector<Sequence> sequences = labelled_sequences();
  const FidelityTable t = measure(request_of(sequences, "perfect", 2), 2);
  ASSERT_EQ(t.rows.size(), 7u * 3u);
  EXPECT_EQ(t.seeds, 2u);
  const std::vector<std::string> order{"ab3dmot",           "ab3dmot-mh",  "ab3dmot-all",
                                       "castrack",          "simpletrack", "centerpoint",
                                       "ab3dmot-mh-doppler"};
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const FidelityRow& r = t.rows[i];
    EXPECT_EQ(r.preset, order[i / 3]);
    EXPECT_EQ(r.cls, kTrackedCategories[i % 3]);
    // Tracking the ground truth itself: every preset far above chance on every class.
    EXPECT_GT(r.real, 0.5) << r.preset << " " << category_name(r.cls);
    ASSERT_EQ(r.simulated.size(), 2u);
    for (double s : r.simulated) EXPECT_NEAR(s, r.real, 1e-12) << r.preset;
    EXPECT_NEAR(r.difference(), 0.0, 1e-12) << r.preset;
    EXPECT_NEAR(r.simulated_sd, 0.0, 1e-12) << r.preset;
  }
  // Every simulation equals the real run: a faithful model, every preset within 0.1 point.
  const std::vector<FaithfulReference> refs = faithful_references(t, 0.001);
  ASSERT_EQ(refs.size(), 3u);
  for (const FaithfulReference& f : refs) {
    EXPECT_EQ(f.presets, 7u);
    EXPECT_EQ(f.real_within, 7u);
    EXPECT_EQ(f.within, std::vector<std::size_t>(2, 7u));
    EXPECT_EQ(f.share_all_within(), 1.0);
  }
}

TEST(SensorFidelity, SameTableWithOneAndTwoThreads) {
  const std::vector<Sequence> sequences = labelled_sequences();
  const FidelityRequest request = request_of(sequences, "radar", 2);
  const FidelityTable one = measure(request, 1), two = measure(request, 2);
  ASSERT_EQ(one.rows.size(), two.rows.size());
  std::size_t differing_seeds = 0, below_real = 0;
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].real, two.rows[i].real);
    EXPECT_EQ(one.rows[i].simulated, two.rows[i].simulated);
    EXPECT_EQ(one.rows[i].simulated_sd, two.rows[i].simulated_sd);
    differing_seeds += one.rows[i].simulated[0] != one.rows[i].simulated[1];
    below_real += one.rows[i].simulated_mean < one.rows[i].real;
  }
  EXPECT_EQ(fidelity_to_json(one).dump(), fidelity_to_json(two).dump());
  // The radar sensor misses and clutters: the seeds differ, and tracking gets worse than on the
  // labels everywhere.
  EXPECT_GT(differing_seeds, one.rows.size() / 2);
  EXPECT_EQ(below_real, one.rows.size());
}

TEST(SensorFidelity, ASeedsSimulationDoesNotDependOnHowManyRun) {
  const std::vector<Sequence> sequences = labelled_sequences();
  const FidelityTable single = measure(request_of(sequences, "radar", 1), 2);
  const FidelityTable pair = measure(request_of(sequences, "radar", 2), 2);
  ASSERT_EQ(single.rows.size(), pair.rows.size());
  for (std::size_t i = 0; i < pair.rows.size(); ++i) {
    const FidelityRow& p = pair.rows[i];
    EXPECT_EQ(single.rows[i].simulated.at(0), p.simulated.at(0));
    EXPECT_EQ(single.rows[i].simulated_sd, 0.0);
    EXPECT_EQ(single.rows[i].real, p.real);
    EXPECT_NEAR(p.simulated_mean, (p.simulated[0] + p.simulated[1]) / 2, 1e-15);
    EXPECT_NEAR(p.simulated_sd, std::abs(p.simulated[0] - p.simulated[1]) / std::sqrt(2.0), 1e-15);
  }
  const nlohmann::ordered_json j = fidelity_to_json(pair);
  EXPECT_EQ(j["seeds"], 2);
  EXPECT_EQ(j["seed"], 7);
  ASSERT_EQ(j["rows"].size(), 21u);
  EXPECT_EQ(j["rows"][4]["preset"], "ab3dmot-mh");
  EXPECT_EQ(j["rows"][4]["class"], "pedestrian");
  EXPECT_EQ(j["rows"][4]["real"].get<double>(), pair.rows[4].real);
  EXPECT_EQ(j["rows"][4]["difference"].get<double>(), pair.rows[4].difference());
}

// Simulated detections have no image boxes: the table uses a dataset's first 3D evaluation.
TEST(SensorFidelity, EvaluatesUnderTheDatasetsFirstEvaluationInThreeDimensions) {
  const auto vod = fidelity_evaluation(vod_profile());
  ASSERT_TRUE(vod.has_value());
  EXPECT_EQ(vod->protocol.name, "vod");
  EXPECT_EQ(vod->similarity.kind, SimilarityKind::CenterDistance);
  EXPECT_EQ(vod->similarity.zero_distance, 4.0);
  EXPECT_EQ(vod->min_height, -1.0);
  const auto kitti = fidelity_evaluation(kitti_profile());
  ASSERT_TRUE(kitti.has_value());
  EXPECT_EQ(kitti->protocol.name, "kitti");
  EXPECT_EQ(kitti->similarity.kind, SimilarityKind::Iou3d);
  EXPECT_EQ(kitti->min_height, -1.0);
  EXPECT_FALSE(kitti->reports("samota"));
  DatasetProfile two_d = kitti_profile();
  two_d.evaluations.pop_back();
  EXPECT_FALSE(fidelity_evaluation(two_d).has_value());
}

TEST(SensorFidelity, ASequenceWithoutTheSourceIsAnError) {
  std::vector<Sequence> sequences = labelled_sequences();
  sequences[1].detections.clear();
  EXPECT_THROW(measure_fidelity(request_of(sequences, "radar", 1), {}), InputError);
}

TEST(SensorFidelity, TheRealValuesPercentileCountsTheSimulationsBelowItAndTiesHalf) {
  FidelityRow row{"ab3dmot", Category::Cyclist, 0.3, {0.7, 0.1, 0.3, 0.5}, 0.4, 0};
  EXPECT_DOUBLE_EQ(row.real_percentile(), 1.5 / 4);  // 0.1 below, 0.3 a tie
  row.real = 0.05;
  EXPECT_DOUBLE_EQ(row.real_percentile(), 0.0);
  row.real = 0.9;
  EXPECT_DOUBLE_EQ(row.real_percentile(), 1.0);
  row.simulated = {0.9, 0.9};
  EXPECT_DOUBLE_EQ(row.real_percentile(), 0.5);
  FidelityTable table;
  table.rows = {row};
  EXPECT_EQ(fidelity_to_json(table)["rows"][0]["real_percentile"], 0.5);
}

// Three seeds, tolerance 3 points. Car: A's simulations 0.50 / 0.53 / 0.60 against the others'
// means 0.565 / 0.55 / 0.515 (only seed 1 within), its real 0.55 against the mean 0.5433
// (within); B's 0.30 / 0.31 / 0.36 against 0.335 / 0.33 / 0.305 (seed 1), real 0.40 against
// 0.3233 (not within). Pedestrian: C equal everywhere. Cyclist: D's 0.2 / 0.4 / 0.6 against
// 0.5 / 0.4 / 0.3 (seed 1), real 0.9 (not within).
TEST(SensorFidelity, AFaithfulModelsReferenceTakesEachSimulationAsTheRealRun) {
  const auto row = [](const char* preset, Category c, double real, std::vector<double> sims) {
    FidelityRow r{preset, c, real, sims, 0, 0};
    r.simulated_mean = (sims[0] + sims[1] + sims[2]) / 3;
    return r;
  };
  FidelityTable table;
  table.seeds = 3;
  table.rows = {row("A", Category::Car, 0.55, {0.50, 0.53, 0.60}),
                row("B", Category::Car, 0.40, {0.30, 0.31, 0.36}),
                row("C", Category::Pedestrian, 0.10, {0.10, 0.10, 0.10}),
                row("D", Category::Cyclist, 0.90, {0.2, 0.4, 0.6})};
  const std::vector<FaithfulReference> refs = faithful_references(table, 0.03);
  ASSERT_EQ(refs.size(), 3u);
  EXPECT_EQ(refs[0].cls, Category::Car);
  EXPECT_EQ(refs[0].presets, 2u);
  EXPECT_EQ(refs[0].real_within, 1u);
  EXPECT_EQ(refs[0].within, (std::vector<std::size_t>{0, 2, 0}));
  EXPECT_DOUBLE_EQ(refs[0].share_all_within(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(refs[0].share_at_most_real(), 2.0 / 3);
  EXPECT_NEAR(refs[0].real_largest, 0.40 - 0.97 / 3, 1e-12);  // B's
  ASSERT_EQ(refs[0].largest.size(), 3u);
  EXPECT_NEAR(refs[0].largest[0], 0.065, 1e-12);  // A's; B's 0.035
  EXPECT_NEAR(refs[0].largest[1], 0.02, 1e-12);   // A's and B's
  EXPECT_NEAR(refs[0].largest[2], 0.085, 1e-12);  // A's; B's 0.055
  EXPECT_EQ(refs[1].within, (std::vector<std::size_t>{1, 1, 1}));
  EXPECT_EQ(refs[1].real_within, 1u);
  EXPECT_DOUBLE_EQ(refs[1].share_all_within(), 1.0);
  EXPECT_DOUBLE_EQ(refs[1].share_at_most_real(), 1.0);
  EXPECT_EQ(refs[2].within, (std::vector<std::size_t>{0, 1, 0}));
  EXPECT_EQ(refs[2].real_within, 0u);
  EXPECT_DOUBLE_EQ(refs[2].share_all_within(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(refs[2].share_at_most_real(), 2.0 / 3);
  const nlohmann::ordered_json j = fidelity_to_json(table, 0.03);
  ASSERT_EQ(j["faithful"].size(), 3u);
  EXPECT_EQ(j["faithful"][0]["class"], "car");
  EXPECT_EQ(j["faithful"][0]["within"], nlohmann::ordered_json::array({0, 2, 0}));
  EXPECT_EQ(j["faithful"][0]["real_within"], 1);
  EXPECT_EQ(j["faithful"][2]["share_at_most_real"].get<double>(), 2.0 / 3);
  // One seed has no others to compare with; a negative tolerance is a caller's error.
  table.seeds = 1;
  for (FidelityRow& r : table.rows) r.simulated.resize(1);
  EXPECT_TRUE(faithful_references(table, 0.03).empty());
  EXPECT_FALSE(fidelity_to_json(table).contains("faithful"));
  EXPECT_THROW(faithful_references(table, -0.01), std::invalid_argument);
}

}  // namespace
}  // namespace motbench
