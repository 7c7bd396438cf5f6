// project_to_image on hand-computed cases: a pinhole P2 (f = 700, principal point (600, 180)),
// a 2 m cube whose bottom is 1 m below the camera and whose centre is 10 m ahead; the nearest
// face (z = 9) spans u = 600 ± 700/9 and v = 180 + 700·[−1, 1]/9; then the same cube moved
// left until the image edge clips it.

#include <gtest/gtest.h>

#include "core/geometry/image_projection.hpp"

namespace motbench {
namespace {

Eigen::Matrix<double, 3, 4> pinhole() {
  Eigen::Matrix<double, 3, 4> p2;
  p2 << 700, 0, 600, 0, 0, 700, 180, 0, 0, 0, 1, 0;
  return p2;
}

TEST(ProjectToImage, CornersOfTheNearFaceBoundTheBox) {
  const KittiCameraBox cube{2, 2, 2, 0, 1, 10, 0};
  const ImageBox b = project_to_image(pinhole(), cube);
  EXPECT_NEAR(b.x1, 600 - 700.0 / 9, 1e-9);
  EXPECT_NEAR(b.x2, 600 + 700.0 / 9, 1e-9);
  EXPECT_NEAR(b.y1, 180 - 700.0 / 9, 1e-9);
  EXPECT_NEAR(b.y2, 180 + 700.0 / 9, 1e-9);
}

TEST(ProjectToImage, ARotationByAQuarterTurnMapsTheCubeOntoItself) {
  const KittiCameraBox cube{2, 2, 2, 0, 1, 10, 0}, turned{2, 2, 2, 0, 1, 10, 1.5707963267948966};
  const ImageBox a = project_to_image(pinhole(), cube), b = project_to_image(pinhole(), turned);
  EXPECT_NEAR(a.x1, b.x1, 1e-9);
  EXPECT_NEAR(a.x2, b.x2, 1e-9);
  EXPECT_NEAR(a.y1, b.y1, 1e-9);
  EXPECT_NEAR(a.y2, b.y2, 1e-9);
}

TEST(ProjectToImage, TheImageClipsTheBox) {
  // Centre 10 m to the left: u of the near face 600 + 700·(−11)/9 < 0, clipped to 0; the far
  // right corner 600 + 700·(−9)/11 = 27.27 stays.
  const KittiCameraBox cube{2, 2, 2, -10, 1, 10, 0};
  const ImageBox b = project_to_image(pinhole(), cube, 1242, 375);
  EXPECT_EQ(b.x1, 0);
  EXPECT_NEAR(b.x2, 600 - 700.0 * 9 / 11, 1e-9);
  // Bottom row of a tall box beyond the image's last row (374) is clipped too.
  const ImageBox tall = project_to_image(pinhole(), KittiCameraBox{2, 2, 2, 0, 3, 5, 0}, 1242, 375);
  EXPECT_EQ(tall.y2, 374);
}

}  // namespace
}  // namespace motbench
