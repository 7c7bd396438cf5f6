// Sensor models on real data: they degrade real KITTI labels into detections with the recall
// the model asks for, and a model fitted to the real SMURF detections of View-of-Delft
// reproduces the measured recall and false-positive rate on the same clips' ground truth.
#include <gtest/gtest.h>

#include <cmath>

#include "core/data/kitti_layout_dataset.hpp"
#include "core/sim/kitti_export.hpp"
#include "core/sim/sensor_fit.hpp"
#include "core/sim/sensor_simulation.hpp"
#include "support/paths.hpp"

namespace motbench::sim {
namespace {

std::vector<Sequence> load_all(const std::string& dir, const std::string& source) {
  const KittiLayoutDataset ds(detect_kitti_layout(dir, "real"));
  std::vector<Sequence> out;
  for (const std::string& seq : ds.sequences("all"))
    if (source.empty() || ds.has_detections(seq, source))
      out.push_back(ds.load(
          seq, source.empty() ? std::vector<std::string>{} : std::vector<std::string>{source}));
  return out;
}

TEST(RealLabels, LidarDegradesKittiLabelsWithTheModelsRecall) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  std::vector<Sequence> seqs = load_all(test::data_dir() + "/kitti", "");
  ASSERT_EQ(seqs.size(), 21u);
  // The lidar preset without false positives: every matched detection is a true one, so the
  // recall must be the mean of p(range) over the labelled objects of each class.
  SensorModel lidar = sensor_model_preset("lidar");
  for (Category c : kTrackedCategories) lidar.for_category(c)->false_positives.rate = 0;
  const DetectionStatistics got = measure_simulated(seqs, lidar, 11, {}, 3);
  for (Category c : kTrackedCategories) {
    SCOPED_TRACE(std::string(category_name(c)));
    double expected = 0;
    std::size_t n = 0;
    for (const Sequence& s : seqs)
      for (const auto& frame : s.ground_truth)
        for (const auto& g : frame)
          if (g.category == c) {
            expected +=
                lidar.for_category(c)->detection_probability_at(std::hypot(g.box.x, g.box.y));
            ++n;
          }
    expected /= double(n);
    const ClassDetectionStatistics& st = got.for_category(c);
    EXPECT_EQ(st.ground_truth, 3 * n);
    EXPECT_EQ(st.false_positives, 0u);
    // Cyclists: 1,938 boxes of 37 tracks, misses in bursts of 1.5 frames.
    EXPECT_NEAR(st.recall(), expected, c == Category::Cyclist ? 0.03 : 0.015);
  }
  // KITTI has no ego poses: clutter stays put in the sensor frame, and still arrives at the rate.
  const SensorModel radar = sensor_model_preset("radar");
  const PerFrame<Detection> d = simulate_detections(seqs[0], radar, 3);
  ASSERT_EQ(d.size(), seqs[0].num_frames());
  EXPECT_EQ(format_kitti_detections(d),
            format_kitti_detections(simulate_detections(seqs[0], radar, 3)));
  std::size_t clutter_frames = 0;
  for (const auto& frame : d) clutter_frames += !frame.empty();
  EXPECT_GT(clutter_frames, seqs[0].num_frames() * 9 / 10);
}

TEST(RealLabels, FittedSmurfModelReproducesRecallAndFalsePositiveRate) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod/detections/smurf");
  const std::vector<Sequence> seqs = load_all(test::data_dir() + "/vod", "smurf");
  ASSERT_EQ(seqs.size(), 2u);  // clips 0008 and 0018
  const SensorFit fit = fit_sensor_model(seqs, "smurf", "smurf-fit");
  // shared/data/README.md: car recall 0 % / 10 %, pedestrian 34 % / 48 % (0008 / 0018), many
  // single-frame false positives, 2-4 detections per class and frame.
  EXPECT_LT(fit.measured.car.recall(), 0.1);
  EXPECT_GT(fit.measured.pedestrian.recall(), 0.34);
  EXPECT_LT(fit.measured.pedestrian.recall(), 0.48);
  EXPECT_GT(fit.measured.car.false_positives_per_frame(), 1.5);
  // The fitted model, applied to the same ground truth (mean of 1,000 simulations: the
  // cyclists, 68 boxes of a few tracks with long miss bursts, vary by about 0.2 in recall from
  // one simulation to the next, so 1,000 leave a standard error near 0.006).
  const DetectionStatistics again = measure_simulated(seqs, fit.model, 2024, {}, 1000);
  for (Category c : kTrackedCategories) {
    SCOPED_TRACE(std::string(category_name(c)));
    const ClassDetectionStatistics &m = fit.measured.for_category(c), &r = again.for_category(c);
    EXPECT_NEAR(r.recall(), m.recall(), 0.02);
    EXPECT_NEAR(r.false_positives_per_frame(), m.false_positives_per_frame(),
                0.05 * m.false_positives_per_frame());
  }
}

}  // namespace
}  // namespace motbench::sim
