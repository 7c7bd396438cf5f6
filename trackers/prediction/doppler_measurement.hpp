#pragma once
// DopplerMeasurement: a radar detection's mean radial velocity as one more measurement of a
// Kalman track. h(x) = (px·vx + py·vy) / √(px² + py²), the track's BEV position and velocity in
// the sensor frame (the tracking frame, sensor at the origin); an extended Kalman update with
// its Jacobian after the box update, the terms Mahalanobis / A-LL need to add it to their
// residual, and a birth velocity along the line of sight.
//
// Configuration (a motion model's "doppler" object; absent: no Doppler):
//   variance     R of the radial velocity, (m/s)² (default 0.25, i.e. σ = 0.5 m/s; not fitted)
//   min_points   radar points a detection needs for its Doppler to count (default 1)
//   velocity     "compensated" (default: ego-motion compensated, for tracks whose velocity is
//                over ground, i.e. with "ego_motion" and poses) or "relative" (as measured, for
//                tracks in the moving sensor frame, e.g. View-of-Delft without poses)
//   birth        true (default): a new track's velocity is the radial velocity along the line of
//                sight, that direction's variance `variance`; the perpendicular keeps P0

#include <array>
#include <optional>

#include <Eigen/Core>

#include "core/data/sequence.hpp"
#include "trackers/config/config_node.hpp"
#include "trackers/prediction/motion_model.hpp"
#include "trackers/track.hpp"

namespace motbench {

struct DopplerSettings {
  enum class Velocity { Compensated, Relative };
  double variance = 0.25;
  int min_points = 1;
  Velocity velocity = Velocity::Compensated;
  bool birth = true;
};

// Where a motion model keeps what Doppler reads: BEV position and velocity, and the state entry
// of each of the 7 interface measurements [x y z yaw l w h].
struct DopplerStateLayout {
  int px = 0, py = 1, vx = 0, vy = 0;
  std::array<int, 7> measured{};
};

// `velocity_unit` (m/s per unit of the state's velocity) converts a model's velocity to the
// radar's m/s: the constant-velocity model's state moves per time unit (1 / time_unit).
class DopplerMeasurement {
 public:
  DopplerMeasurement(const DopplerSettings& settings, const DopplerStateLayout& layout,
                     double velocity_unit = 1.0)
      : s_(settings), layout_(layout), velocity_unit_(velocity_unit) {}

  // The detection's radial velocity, or none (no radar summary, too few points, no such field).
  std::optional<double> of(const Detection& detection) const;
  // Extended Kalman update with the detection's radial velocity (nothing when it has none or
  // the track sits at the sensor).
  void update(Track& track, const Detection& detection) const;
  // A new track's velocity along the line of sight (settings.birth; nothing without Doppler).
  void init_velocity(Track& track, const Detection& detection) const;
  // None at the sensor's position (no line of sight).
  std::optional<DopplerInnovation> innovation(const Track& track) const;

 private:
  struct Linearisation {
    double h = 0;         // h(x)
    StateVector pht;      // P h'ᵀ
    double variance = 0;  // h' P h'ᵀ + R
  };
  // None at the sensor's position (no line of sight).
  std::optional<Linearisation> linearise(const Track& track) const;

  DopplerSettings s_;
  DopplerStateLayout layout_;
  double velocity_unit_;  // m/s per unit of the state's velocity
};

// The "doppler" object of a motion model's configuration, or none.
std::optional<DopplerMeasurement> doppler_of(const ConfigNode& node,
                                             const DopplerStateLayout& layout,
                                             double velocity_unit = 1.0);

}  // namespace motbench
