#pragma once
// GroundTruthMotion: the velocity of every ground-truth object of a sequence, by central (at a
// track's ends, one-sided) differences of its positions — over ground when the sequence has ego
// poses (world <- ego per frame), else in the ego frame — in the axes of the frame's ego frame.
// The simulator draws velocities and Doppler from it; sensor-fit measures Doppler errors with it.

#include <span>

#include <Eigen/Core>

#include "core/data/sequence.hpp"

namespace motbench::sim {

class GroundTruthMotion {
 public:
  // `poses` empty, or one per frame of `seq`; both must outlive this object.
  GroundTruthMotion(const Sequence& seq, std::span<const Eigen::Matrix4d> poses)
      : seq_(seq), poses_(poses) {}

  Eigen::Vector2d velocity(std::size_t frame, const GroundTruthObject& o) const;
  // The point (x, y) of a frame's ego frame in the frame the velocities are differences in:
  // the world with poses, else (x, y) itself.
  Eigen::Vector2d world(std::size_t frame, double x, double y) const;

 private:
  const GroundTruthObject* find(std::size_t frame, int track_id) const;
  Eigen::Matrix2d rotation(std::size_t frame) const;

  const Sequence& seq_;
  std::span<const Eigen::Matrix4d> poses_;
};

// The world (x, y) of a point at (x, y) in the ego frame of `pose` (world <- ego).
Eigen::Vector2d to_world(const Eigen::Matrix4d& pose, double x, double y);

// The radial component of `velocity` at (x, y) seen from the origin; 0 at the origin.
double radial_velocity(const Eigen::Vector2d& velocity, double x, double y);

}  // namespace motbench::sim
