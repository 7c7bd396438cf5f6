#pragma once
// KittiLidarFrame: CasTrack's tracking frame — the lidar frame of a KITTI sequence, reached through
// its calibration with the float32 roundings of the original code — and its projection of a 3D box
// to the 2D image box that CasTrack writes instead of the detector's.
//
// Roundings reproduced (hailanyi/3D-Multi-Object-Tracker, commit 10b7696): calibration entries,
// detection values and both directions of the camera <-> lidar transform are float32, everything
// else float64. The heading in this frame is yaw = 3π/2 − rotation_y, never wrapped, so
// rotation_y must be given on the detector's own branch (see `detector_rotation_y`).

#include <Eigen/Core>

#include "core/data/sequence.hpp"
#include "core/geometry/frames.hpp"
#include "core/geometry/image_projection.hpp"

namespace motbench {

class KittiLidarFrame {
 public:
  // r0_rect (3 x 3), tr_velo_to_cam (3 x 4) and p2 (3 x 4) as the calibration file writes them;
  // each entry is rounded to float32 first, as the original reads them.
  KittiLidarFrame(const Eigen::Matrix3d& r0_rect, const Eigen::Matrix<double, 3, 4>& tr_velo_to_cam,
                  const Eigen::Matrix<double, 3, 4>& p2);
  // From a loaded calibration whose velo_to_cam is already R0_rect · Tr_velo_to_cam, used as it
  // is (the original rounds the two factors to float32 first; the products differ by ~1e-8).
  explicit KittiLidarFrame(const CameraCalibration& calibration);

  // Camera box (bottom centre) -> box centred in the lidar frame: xyz = float32(V2C⁻¹ [xyz 1]),
  // z += h/2 along the lidar z axis, yaw = float32((π − ry) + π/2) as numpy computes it.
  Box to_lidar(const KittiCameraBox& camera) const;
  // The inverse: rotation_y = −yaw − π/2 (unwrapped), bottom centre = float32(V2C [float32 xyz 1]).
  KittiCameraBox to_camera(const Box& lidar) const;
  // The camera box's image box by this frame's (float32) P2: see project_to_image.
  ImageBox project(const KittiCameraBox& camera, double image_width = kKittiImageWidth,
                   double image_height = kKittiImageHeight) const;

 private:
  Eigen::Matrix<double, 3, 4> velo_to_cam_;
  Eigen::Matrix<double, 3, 4> cam_to_velo_;
  Eigen::Matrix<double, 3, 4> p2_;
};

// The detector's own branch of rotation_y: the representative of `rotation_y` (mod 2π) closest to
// alpha + atan2(x, z), since a detector writes alpha = rotation_y − atan2(x, z) on the same branch.
// CasTrack never wraps angles, so readers that wrap rotation_y to [−π, π) lose the branch the
// original filters with; this recovers it from the (unwrapped) alpha. PointRCNN: |error| ≤ 1e-4.
double detector_rotation_y(const KittiCameraBox& camera, double alpha);

// A value as float32 would hold it.
inline double float32(double v) {
  return static_cast<double>(static_cast<float>(v));
}

}  // namespace motbench
