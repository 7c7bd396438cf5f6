#include "core/geometry/image_projection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace motbench {

ImageBox project_to_image(const Eigen::Matrix<double, 3, 4>& p2, const KittiCameraBox& b,
                          double image_width, double image_height) {
  const double c = std::cos(std::numbers::pi - b.rotation_y);
  const double s = std::sin(std::numbers::pi - b.rotation_y);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double u_min = kInf, v_min = kInf, u_max = -kInf, v_max = -kInf;
  for (const double px : {b.l / 2, -b.l / 2}) {
    for (const double py : {0.0, -b.h}) {
      for (const double pz : {b.w / 2, -b.w / 2}) {
        const Eigen::Vector4d corner(px * c - pz * s + b.x, py + b.y, px * s + pz * c + b.z, 1.0);
        const Eigen::Vector3d image = p2 * corner;
        const double u = image.x() / image.z(), v = image.y() / image.z();
        u_min = std::min(u_min, u);
        u_max = std::max(u_max, u);
        v_min = std::min(v_min, v);
        v_max = std::max(v_max, v);
      }
    }
  }
  const auto clip_u = [&](double u) { return std::clamp(u, 0.0, image_width - 1); };
  const auto clip_v = [&](double v) { return std::clamp(v, 0.0, image_height - 1); };
  return ImageBox{clip_u(u_min), clip_v(v_min), clip_u(u_max), clip_v(v_max)};
}

}  // namespace motbench
