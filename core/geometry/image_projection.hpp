#pragma once
// The 2D image box of a 3D box: its 8 corners projected by a KITTI camera matrix P2, min / max
// of u and v, clipped to the image ([0, width − 1] × [0, height − 1]). Corners behind the camera
// are not treated specially (as CasTrack, whose projected boxes motbench reproduces).

#include <Eigen/Core>

#include "core/geometry/box.hpp"
#include "core/geometry/frames.hpp"

namespace motbench {

// KITTI's usual image size (sequences differ by a few pixels; CasTrack uses this one for all).
inline constexpr double kKittiImageWidth = 1242, kKittiImageHeight = 375;

ImageBox project_to_image(const Eigen::Matrix<double, 3, 4>& p2, const KittiCameraBox& box,
                          double image_width = kKittiImageWidth,
                          double image_height = kKittiImageHeight);

}  // namespace motbench
