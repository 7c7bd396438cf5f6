#pragma once
// DenseScene: the tests' one generator of a crowded synthetic scene — many cars and pedestrians
// at constant velocity on a square, detected with noise and misses, plus clutter — for checks
// that an optimisation (a gate, a candidate window) changes no result where it matters most.

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/data/sequence.hpp"

namespace motbench::test {

struct DenseScene {
  int objects = 300;  // two cars for every pedestrian
  int frames = 30;
  std::uint64_t seed = 20261212;
  double side = 100;                  // m: the square, centred on the origin
  double max_car_speed = 15;          // m/s, each object's drawn uniformly up to this
  double max_pedestrian_speed = 2;    // m/s
  double dt = 0.1;                    // s per frame
  double miss_probability = 0.1;      // per object and frame
  std::array<double, 2> score{0, 1};  // of true detections, uniform in [lo, hi)
  int clutter = 30;                   // false detections per frame
  std::array<double, 2> clutter_score{0, 0.5};
  bool velocities = false;  // detections carry their velocity with noise (CenterPoint's input)
  // Detections carry a radar summary: 1-8 points with a spread, the radial velocity seen from the
  // origin with noise (clutter: standing still), both as compensated and as relative (equal: the
  // sensor stands still).
  bool radar = false;
};

// A radar summary for `d` of an object moving at `velocity`; `uniform` draws from [0, 1).
template <class Uniform>
void add_radar(Detection& d, const std::array<double, 2>& velocity, Uniform& uniform) {
  RadarSummary r;
  r.num_points = 1 + static_cast<int>(uniform() * 8);
  const double range = std::hypot(d.box.x, d.box.y);
  const double radial = range > 0 ? (velocity[0] * d.box.x + velocity[1] * d.box.y) / range : 0;
  r.mean_radial_velocity = radial + (uniform() - 0.5) * 0.6;
  r.mean_relative_radial_velocity = r.mean_radial_velocity;
  r.mean_rcs = uniform() * 20 - 10;
  if (r.num_points >= 2)
    r.point_covariance_xy =
        std::array<double, 3>{0.05 + uniform() * 0.3, 0, 0.05 + uniform() * 0.3};
  d.radar = r;
}

// The scene's detections. A fixed 64-bit generator and our own conversion to [0, 1) keep it the
// same on every platform.
inline PerFrame<Detection> dense_scene(const DenseScene& s) {
  std::mt19937_64 rng(s.seed);
  const auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const auto between = [&](const std::array<double, 2>& r) {
    return r[0] + (r[1] - r[0]) * uniform();
  };
  const double half = s.side / 2;
  std::vector<Detection> objects;
  for (int i = 0; i < s.objects; ++i) {
    Detection o;
    const bool car = i % 3 != 0;
    o.category = car ? Category::Car : Category::Pedestrian;
    const double yaw = (uniform() * 2 - 1) * 3.14159;
    const double speed = uniform() * (car ? s.max_car_speed : s.max_pedestrian_speed);
    o.box = car ? Box{0, 0, 0.8, 4.2, 1.8, 1.6, yaw} : Box{0, 0, 0.9, 0.8, 0.7, 1.8, yaw};
    o.box.x = uniform() * s.side - half;
    o.box.y = uniform() * s.side - half;
    o.velocity = std::array<double, 2>{speed * std::cos(yaw), speed * std::sin(yaw)};
    objects.push_back(o);
  }
  PerFrame<Detection> out(static_cast<std::size_t>(s.frames));
  for (auto& frame : out) {
    for (Detection& o : objects) {
      o.box.x += s.dt * (*o.velocity)[0];
      o.box.y += s.dt * (*o.velocity)[1];
      if (uniform() < s.miss_probability) continue;
      Detection d = o;
      d.box.x += (uniform() - 0.5) * 0.4;
      d.box.y += (uniform() - 0.5) * 0.4;
      d.box.yaw += (uniform() - 0.5) * 0.2;
      if (s.velocities)
        d.velocity = std::array<double, 2>{(*o.velocity)[0] + uniform() - 0.5,
                                           (*o.velocity)[1] + uniform() - 0.5};
      else
        d.velocity.reset();
      d.score = between(s.score);
      if (s.radar) add_radar(d, *o.velocity, uniform);
      frame.push_back(d);
    }
    for (int i = 0; i < s.clutter; ++i) {
      Detection d;
      d.category = i % 2 ? Category::Car : Category::Pedestrian;
      d.box = Box{uniform() * s.side - half, uniform() * s.side - half, 0.8,
                  1 + uniform() * 4,         0.6 + uniform() * 1.5,     1.6,
                  uniform() * 6 - 3};
      if (s.velocities)
        d.velocity = std::array<double, 2>{uniform() * 20 - 10, uniform() * 20 - 10};
      d.score = between(s.clutter_score);
      if (s.radar) add_radar(d, {0, 0}, uniform);
      frame.push_back(d);
    }
  }
  return out;
}

// A sequence of the scene's frame timestamps (0, dt, 2 dt, ...), named "dense".
inline Sequence dense_sequence(const DenseScene& s) {
  Sequence seq;
  seq.name = "dense";
  for (int k = 0; k < s.frames; ++k) seq.timestamps.push_back(s.dt * k);
  return seq;
}

}  // namespace motbench::test
