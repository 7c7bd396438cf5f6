#include "core/sim/ground_truth_motion.hpp"

#include <cmath>

namespace motbench::sim {

Eigen::Vector2d GroundTruthMotion::velocity(std::size_t frame, const GroundTruthObject& o) const {
  // The object in the frames before and after, else itself (each looked up once).
  const GroundTruthObject* before = frame > 0 ? find(frame - 1, o.track_id) : nullptr;
  const GroundTruthObject* after =
      frame + 1 < seq_.num_frames() ? find(frame + 1, o.track_id) : nullptr;
  const std::size_t prev = before ? frame - 1 : frame, next = after ? frame + 1 : frame;
  if (prev == next) return Eigen::Vector2d::Zero();
  const double dt = seq_.timestamps[next] - seq_.timestamps[prev];
  if (!(dt > 0)) return Eigen::Vector2d::Zero();
  const Box &a = (before ? before : find(prev, o.track_id))->box,
            &b = (after ? after : find(next, o.track_id))->box;
  const Eigen::Vector2d v = (world(next, b.x, b.y) - world(prev, a.x, a.y)) / dt;
  return rotation(frame).transpose() * v;
}

const GroundTruthObject* GroundTruthMotion::find(std::size_t frame, int track_id) const {
  for (const GroundTruthObject& g : seq_.ground_truth[frame])
    if (g.track_id == track_id) return &g;
  return nullptr;
}

Eigen::Matrix2d GroundTruthMotion::rotation(std::size_t frame) const {
  return poses_.empty() ? Eigen::Matrix2d::Identity()
                        : Eigen::Matrix2d(poses_[frame].block<2, 2>(0, 0));
}

Eigen::Vector2d GroundTruthMotion::world(std::size_t frame, double x, double y) const {
  return poses_.empty() ? Eigen::Vector2d(x, y) : to_world(poses_[frame], x, y);
}

Eigen::Vector2d to_world(const Eigen::Matrix4d& pose, double x, double y) {
  return pose.block<2, 2>(0, 0) * Eigen::Vector2d(x, y) + pose.block<2, 1>(0, 3);
}

double radial_velocity(const Eigen::Vector2d& velocity, double x, double y) {
  const double range = std::hypot(x, y);
  return range > 0 ? (velocity.x() * x + velocity.y() * y) / range : 0.0;
}

}  // namespace motbench::sim
