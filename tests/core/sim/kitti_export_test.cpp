// KITTI export: what is written reads back with the project's own KITTI readers to the same
// boxes (1e-6, the files' precision), and the same seed writes the same bytes.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/data/ego_pose_file.hpp"
#include "core/data/ground_truth_file.hpp"
#include "core/data/seqmap_file.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/io/text_table.hpp"
#include "core/sim/kitti_export.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/sensor_simulation.hpp"
#include "support/temp_folder.hpp"

namespace motbench::sim {
namespace {

namespace fs = std::filesystem;

std::vector<Sequence> make(std::uint64_t seed) {
  std::vector<Sequence> out;
  ScenarioOptions o;
  o.num_frames = 60;
  for (int i = 0; i < 2; ++i) {
    Scenario s =
        generate_scenario(o, seed + static_cast<std::uint64_t>(i), i == 0 ? "0000" : "0001");
    s.sequence.detections["radar"] =
        simulate_detections(s.sequence, sensor_model_preset("radar"), seed, s.true_ego_poses);
    out.push_back(std::move(s.sequence));
  }
  return out;
}

void expect_same_box(const Box& a, const Box& b) {
  EXPECT_NEAR(a.x, b.x, 2e-6);
  EXPECT_NEAR(a.y, b.y, 2e-6);
  EXPECT_NEAR(a.z, b.z, 2e-6);
  EXPECT_NEAR(a.l, b.l, 2e-6);
  EXPECT_NEAR(std::abs(wrap_angle(a.yaw - b.yaw)), 0.0, 2e-6);
}

TEST(KittiExport, ReadsBackWithTheKittiReaders) {
  const test::TempFolder dir("sim_export");
  const std::vector<Sequence> seqs = make(3);
  write_kitti_simulation(dir.string(), seqs, "radar", sensor_model_preset("radar"));
  const auto seqmap = read_seqmap_file((dir / "evaluate_tracking.seqmap").string());
  ASSERT_EQ(seqmap.size(), 2u);
  EXPECT_EQ(seqmap[1].sequence, "0001");
  EXPECT_EQ(seqmap[1].num_frames, 60u);
  for (const Sequence& s : seqs) {
    const auto gt = read_ground_truth_file((dir / "label_02" / (s.name + ".txt")).string(), 60,
                                           FileConvention::KittiCamera);
    const auto det = read_tracking_results_as_detections(
        (dir / "detections/radar" / (s.name + ".txt")).string(), 60, FileConvention::KittiCamera);
    const auto poses = read_ego_pose_file((dir / "poses" / (s.name + ".txt")).string(), 60);
    for (std::size_t f = 0; f < 60; ++f) {
      ASSERT_EQ(gt[f].size(), s.ground_truth[f].size());
      for (std::size_t i = 0; i < gt[f].size(); ++i) {
        EXPECT_EQ(gt[f][i].track_id, s.ground_truth[f][i].track_id);
        EXPECT_EQ(gt[f][i].category, s.ground_truth[f][i].category);
        expect_same_box(gt[f][i].box, s.ground_truth[f][i].box);
      }
      ASSERT_EQ(det[f].size(), s.detections.at("radar")[f].size());
      for (std::size_t i = 0; i < det[f].size(); ++i) {
        expect_same_box(det[f][i].box, s.detections.at("radar")[f][i].box);
        EXPECT_NEAR(det[f][i].score, s.detections.at("radar")[f][i].score, 1e-6);
      }
      EXPECT_LT((poses[f] - s.ego_poses[f]).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
  EXPECT_TRUE(fs::exists(dir / "sensor.json"));
}

TEST(KittiExport, SameSeedSameBytes) {
  const auto a = make(8), b = make(8), c = make(9);
  EXPECT_EQ(format_kitti_detections(a[0].detections.at("radar")),
            format_kitti_detections(b[0].detections.at("radar")));
  EXPECT_EQ(format_ego_poses(a[1].ego_poses), format_ego_poses(b[1].ego_poses));
  EXPECT_NE(format_kitti_detections(a[0].detections.at("radar")),
            format_kitti_detections(c[0].detections.at("radar")));
}

}  // namespace
}  // namespace motbench::sim
