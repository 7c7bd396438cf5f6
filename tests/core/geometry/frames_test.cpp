// Conversions between the tracking frame and the KITTI camera / View-of-Delft label
// conventions round-trip exactly (1e-9, angles modulo 2 pi) on every box of real label files.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "core/geometry/frames.hpp"
#include "core/io/text_file.hpp"
#include "core/io/text_table.hpp"
#include "support/paths.hpp"

namespace motbench {
namespace {

double angle_diff(double a, double b) {
  return std::abs(wrap_angle(a - b));
}

TEST(Frames, KittiCameraConventionByHand) {
  // A car 10 m ahead of the camera, 2 m to its right, bottom at y = 1.5 (camera 1.5 m up),
  // heading along the camera's +x (to the right): rotation_y = 0 -> yaw = -pi/2.
  const Box b = from_kitti_camera(KittiCameraBox{1.5, 1.6, 4.0, 2.0, 1.5, 10.0, 0.0});
  EXPECT_NEAR(b.x, 10.0, 1e-12);
  EXPECT_NEAR(b.y, -2.0, 1e-12);
  EXPECT_NEAR(b.z, -0.75, 1e-12);
  EXPECT_NEAR(b.yaw, -std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(b.l, 4.0);
}

TEST(Frames, KittiRoundTripOnEveryRealLabel) {
  const std::string dir = test::data_dir() + "/kitti/label_02";
  MOTBENCH_REQUIRE_DIR(dir);
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string content = read_text_file(entry.path().string());
    TextTable t(entry.path().string(), content, ' ');
    while (t.next()) {
      const KittiCameraBox k{t.number(10, "h"),         t.number(11, "w"), t.number(12, "l"),
                             t.number(13, "x"),         t.number(14, "y"), t.number(15, "z"),
                             t.number(16, "rotation_y")};
      const KittiCameraBox r = to_kitti_camera(from_kitti_camera(k));
      EXPECT_NEAR(r.h, k.h, 1e-9);
      EXPECT_NEAR(r.w, k.w, 1e-9);
      EXPECT_NEAR(r.l, k.l, 1e-9);
      EXPECT_NEAR(r.x, k.x, 1e-9);
      EXPECT_NEAR(r.y, k.y, 1e-9);
      EXPECT_NEAR(r.z, k.z, 1e-9);
      EXPECT_LT(angle_diff(r.rotation_y, k.rotation_y), 1e-9);
      ++n;
    }
  }
  EXPECT_GT(n, 10000u);
}

TEST(Frames, VodRoundTripOnEveryRealLabel) {
  const std::string dir = test::data_dir() + "/vod/label_02";
  MOTBENCH_REQUIRE_DIR(dir);
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string content = read_text_file(entry.path().string());
    TextTable t(entry.path().string(), content, ' ');
    while (t.next()) {
      const VodLabelBox v{t.number(10, "h"),  t.number(11, "w"), t.number(12, "l"),
                          t.number(13, "x"),  t.number(14, "y"), t.number(15, "z"),
                          t.number(16, "rot")};
      const Box b = from_vod_label(v);
      EXPECT_NEAR(b.z, v.z, 1e-12);  // the radar frame is the tracking frame
      const VodLabelBox r = to_vod_label(b);
      EXPECT_NEAR(r.x, v.x, 1e-9);
      EXPECT_NEAR(r.y, v.y, 1e-9);
      EXPECT_NEAR(r.z, v.z, 1e-9);
      EXPECT_NEAR(r.l, v.l, 1e-9);
      EXPECT_LT(angle_diff(r.rot, v.rot), 1e-9);
      ++n;
    }
  }
  EXPECT_GT(n, 1000u);
}

TEST(Frames, BoxProblemRejectsDegenerateBoxes) {
  EXPECT_FALSE(box_problem(Box{}).has_value());
  EXPECT_EQ(box_problem(Box{0, 0, 0, 0, 1, 1, 0}).value(), "l is not positive");
  EXPECT_EQ(box_problem(Box{0, 0, 0, 1, -1, 1, 0}).value(), "w is not positive");
  EXPECT_EQ(box_problem(Box{0, std::nan(""), 0, 1, 1, 1, 0}).value(), "y is not finite");
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), -std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), -std::numbers::pi, 0);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace motbench
