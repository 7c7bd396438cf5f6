#include "trackers/castrack/kitti_lidar_frame.hpp"

#include "core/geometry/image_projection.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace motbench {

namespace {

constexpr double kPi = std::numbers::pi;

template <int R, int C>
Eigen::Matrix<double, R, C> rounded_to_float32(const Eigen::Matrix<double, R, C>& m) {
  return m.unaryExpr([](double v) { return float32(v); });
}

Eigen::Matrix<double, 3, 4> top_rows(const Eigen::Matrix4d& m) {
  return m.topRows<3>();
}

Eigen::Matrix4d homogeneous(const Eigen::Matrix<double, 3, 4>& m) {
  Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  h.topRows<3>() = m;
  return h;
}

Eigen::Vector3d transformed_float32(const Eigen::Matrix<double, 3, 4>& m, double x, double y,
                                    double z) {
  const Eigen::Vector4d p(float32(x), float32(y), float32(z), 1.0);
  return (m * p).unaryExpr([](double v) { return float32(v); });
}

}  // namespace

KittiLidarFrame::KittiLidarFrame(const Eigen::Matrix3d& r0_rect,
                                 const Eigen::Matrix<double, 3, 4>& tr_velo_to_cam,
                                 const Eigen::Matrix<double, 3, 4>& p2)
    : p2_(rounded_to_float32(p2)) {
  Eigen::Matrix4d r0 = Eigen::Matrix4d::Identity();
  r0.topLeftCorner<3, 3>() = rounded_to_float32(r0_rect);
  const Eigen::Matrix4d v2c = r0 * homogeneous(rounded_to_float32(tr_velo_to_cam));
  velo_to_cam_ = top_rows(v2c);
  cam_to_velo_ = top_rows(Eigen::PartialPivLU<Eigen::Matrix4d>(v2c).inverse());
}

KittiLidarFrame::KittiLidarFrame(const CameraCalibration& calibration)
    : p2_(rounded_to_float32(calibration.p2)) {
  Eigen::Matrix4d v2c = Eigen::Matrix4d::Identity();
  v2c.topRows<3>() =
      rounded_to_float32(Eigen::Matrix<double, 3, 4>(calibration.velo_to_cam.topRows<3>()));
  velo_to_cam_ = top_rows(v2c);
  cam_to_velo_ = top_rows(Eigen::PartialPivLU<Eigen::Matrix4d>(v2c).inverse());
}

Box KittiLidarFrame::to_lidar(const KittiCameraBox& c) const {
  const Eigen::Vector3d v = transformed_float32(cam_to_velo_, c.x, c.y, c.z);
  const float ry = static_cast<float>(c.rotation_y);
  const float yaw = (static_cast<float>(kPi) - ry) + static_cast<float>(kPi / 2);
  const double h = float32(c.h);
  return Box{v.x(), v.y(), v.z() + h / 2, float32(c.l), float32(c.w), h, yaw};
}

KittiCameraBox KittiLidarFrame::to_camera(const Box& b) const {
  const Eigen::Vector3d c = transformed_float32(velo_to_cam_, b.x, b.y, b.z - b.h / 2);
  return KittiCameraBox{b.h, b.w, b.l, c.x(), c.y(), c.z(), -b.yaw - kPi / 2};
}

ImageBox KittiLidarFrame::project(const KittiCameraBox& b, double image_width,
                                  double image_height) const {
  return project_to_image(p2_, b, image_width, image_height);
}

double detector_rotation_y(const KittiCameraBox& camera, double alpha) {
  const double target = alpha + std::atan2(camera.x, camera.z);
  const double turns = std::round((target - camera.rotation_y) / (2 * kPi));
  return camera.rotation_y + turns * 2 * kPi;
}

}  // namespace motbench
