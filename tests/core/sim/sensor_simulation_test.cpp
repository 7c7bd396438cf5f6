// Sensor models applied to ground truth: the generated detections have the recall, miss-burst
// chain, noise, scores, false-positive rate and persistence the model says (fixed seeds, many
// frames, tolerances of several standard errors), computed here by direct counting.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "core/io/input_error.hpp"
#include "core/sim/sensor_simulation.hpp"

namespace motbench::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A still ego and `per_class` still objects of each class, 12 m apart, for `frames` frames.
Sequence still_scene(std::size_t frames, int per_class) {
  Sequence s;
  s.name = "still";
  s.ground_truth.assign(frames, {});
  for (std::size_t f = 0; f < frames; ++f) {
    s.timestamps.push_back(0.1 * static_cast<double>(f));
    int id = 0;
    for (Category c : kTrackedCategories) {
      for (int i = 0; i < per_class; ++i, ++id) {
        GroundTruthObject g;
        g.track_id = id;
        g.category = c;
        const double range = 10.0 + 6.0 * i, angle = (static_cast<int>(c) - 1) * 0.5;
        g.box = Box{range * std::cos(angle), range * std::sin(angle), 0.8, 4.0, 1.8, 1.6, 0.3};
        s.ground_truth[f].push_back(g);
      }
    }
  }
  return s;
}

ClassSensorModel true_only(double p, double burst) {
  ClassSensorModel c;
  c.detection_probability = {{0.0, p}};
  c.mean_miss_burst = burst;
  c.position_sigma = {0.3, 0.2, 0.1};
  c.size_sigma = {0.2, 0.1, 0.05};
  c.yaw_sigma = 0.1;
  c.yaw_flip_probability = 0.2;
  c.true_score = {0.6, 0.1, 0.0, 1.0};
  return c;
}

struct Counts {
  std::size_t objects = 0, hits = 0, misses_followed = 0, misses_ended = 0, flips = 0;
  std::vector<double> dx, dy, dl, dyaw, scores;
};

double stddev(const std::vector<double>& v) {
  double m = 0, ss = 0;
  for (double x : v) m += x;
  m /= double(v.size());
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / double(v.size() - 1));
}

double mean(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x;
  return m / double(v.size());
}

// Without false positives every detection belongs to the one object of its class within 2 m.
Counts count(const Sequence& s, const PerFrame<Detection>& dets, Category c) {
  Counts n;
  std::map<int, bool> previous;
  for (std::size_t f = 0; f < s.num_frames(); ++f) {
    for (const GroundTruthObject& g : s.ground_truth[f]) {
      if (g.category != c) continue;
      const Detection* hit = nullptr;
      for (const Detection& d : dets[f])
        if (d.category == c && std::hypot(d.box.x - g.box.x, d.box.y - g.box.y) < 2.0) hit = &d;
      ++n.objects;
      if (auto it = previous.find(g.track_id); it != previous.end() && !it->second) {
        ++n.misses_followed;
        n.misses_ended += hit != nullptr;
      }
      previous[g.track_id] = hit != nullptr;
      if (!hit) continue;
      ++n.hits;
      n.dx.push_back(hit->box.x - g.box.x);
      n.dy.push_back(hit->box.y - g.box.y);
      n.dl.push_back(hit->box.l - g.box.l);
      const double dyaw = wrap_angle(hit->box.yaw - g.box.yaw);
      const bool flip = std::abs(dyaw) > kPi / 2;
      n.flips += flip;
      n.dyaw.push_back(flip ? wrap_angle(dyaw + kPi) : dyaw);
      n.scores.push_back(hit->score);
    }
  }
  return n;
}

TEST(MissChain, TransitionsByHand) {
  // p = 0.6, L = 3: leave a miss with 1/3; enter one with (1/3)(0.4/0.6) = 2/9.
  MissChain c = miss_chain(0.6, 3);
  EXPECT_NEAR(c.p_detection_after_miss, 1.0 / 3, 1e-12);
  EXPECT_NEAR(c.p_miss_after_detection, 2.0 / 9, 1e-12);
  // p = 0.2 cannot have bursts of 1: every detection is followed by a miss, misses end with 1/4.
  c = miss_chain(0.2, 1);
  EXPECT_EQ(c.p_miss_after_detection, 1.0);
  EXPECT_NEAR(c.p_detection_after_miss, 0.25, 1e-12);
  EXPECT_EQ(miss_chain(1.0, 5).p_miss_after_detection, 0.0);
  EXPECT_EQ(miss_chain(0.0, 5).p_detection_after_miss, 0.0);
}

TEST(SensorSimulation, RecallChainNoiseAndScoresMatchTheModel) {
  const Sequence s = still_scene(4000, 6);
  SensorModel m;
  m.car = true_only(0.6, 3);
  m.pedestrian = true_only(0.3, 4);
  m.cyclist = true_only(0.2, 1);  // burst raised to (1 - p) / p = 4
  const PerFrame<Detection> dets = simulate_detections(s, m, 11);
  const struct {
    Category c;
    double p, leave_miss;
  } expected[] = {{Category::Car, 0.6, 1.0 / 3},
                  {Category::Pedestrian, 0.3, 0.25},
                  {Category::Cyclist, 0.2, 0.25}};
  for (const auto& e : expected) {
    SCOPED_TRACE(std::string(category_name(e.c)));
    const Counts n = count(s, dets, e.c);
    ASSERT_EQ(n.objects, 24000u);
    EXPECT_NEAR(double(n.hits) / double(n.objects), e.p, 0.02);
    EXPECT_NEAR(double(n.misses_ended) / double(n.misses_followed), e.leave_miss, 0.015);
    EXPECT_NEAR(stddev(n.dx), 0.3, 0.01);
    EXPECT_NEAR(stddev(n.dy), 0.2, 0.007);
    EXPECT_NEAR(stddev(n.dl), 0.2, 0.007);
    EXPECT_NEAR(mean(n.dx), 0.0, 0.01);
    EXPECT_NEAR(stddev(n.dyaw), 0.1, 0.004);
    EXPECT_NEAR(double(n.flips) / double(n.hits), 0.2, 0.015);
    EXPECT_NEAR(mean(n.scores), 0.6, 0.005);
    EXPECT_NEAR(stddev(n.scores), 0.1, 0.004);
  }
}

TEST(SensorSimulation, PerfectSensorReturnsTheGroundTruth) {
  const Sequence s = still_scene(20, 3);
  const PerFrame<Detection> dets = simulate_detections(s, SensorModel{}, 1);
  for (std::size_t f = 0; f < s.num_frames(); ++f) {
    ASSERT_EQ(dets[f].size(), s.ground_truth[f].size());
    for (const GroundTruthObject& g : s.ground_truth[f]) {
      const bool found = std::any_of(dets[f].begin(), dets[f].end(), [&](const Detection& d) {
        return d.category == g.category && d.box.x == g.box.x && d.box.y == g.box.y &&
               d.box.l == g.box.l && d.box.yaw == g.box.yaw && d.score == 1.0 && !d.radar &&
               !d.velocity;
      });
      EXPECT_TRUE(found);
    }
  }
}

ClassSensorModel clutter_only(double rate, double lifetime) {
  ClassSensorModel c;
  c.detection_probability = {{0.0, 0.0}};
  c.false_positives.rate = rate;
  c.false_positives.mean_lifetime = lifetime;
  c.false_score = {0.2, 0.05, 0.1, 1.0};
  return c;
}

TEST(SensorSimulation, FalsePositiveRateLifetimeAndPlacement) {
  Sequence s = still_scene(5000, 1);
  SensorModel m;
  m.max_range = 40;
  m.half_field_of_view = 45;
  m.car = clutter_only(1.5, 1);
  m.pedestrian = clutter_only(0.8, 5);
  m.cyclist = clutter_only(2.0, 1);
  m.cyclist.false_positives.near_object_fraction = 1.0;
  m.cyclist.false_positives.near_object_distance = {1.0, 3.0};
  const PerFrame<Detection> dets = simulate_detections(s, m, 3);
  std::map<Category, std::vector<int>> per_frame;
  std::set<std::pair<double, double>> ghosts;  // still ghosts repeat their exact position
  std::size_t pedestrian_detections = 0;
  for (std::size_t f = 0; f < s.num_frames(); ++f) {
    std::map<Category, int> n;
    for (const Detection& d : dets[f]) {
      ++n[d.category];
      EXPECT_GE(d.score, 0.1);
      if (d.category == Category::Cyclist) {
        double nearest = 1e9;
        for (const auto& g : s.ground_truth[f])
          nearest = std::min(nearest, std::hypot(d.box.x - g.box.x, d.box.y - g.box.y));
        EXPECT_GE(nearest, 1.0 - 1e-9);
        EXPECT_LE(nearest, 3.0 + 1e-9);
      } else {
        EXPECT_LE(std::hypot(d.box.x, d.box.y), 40 + 1e-9);
        EXPECT_LE(std::abs(std::atan2(d.box.y, d.box.x)), kPi / 4 + 1e-9);
      }
      if (d.category == Category::Pedestrian) {
        ++pedestrian_detections;
        ghosts.insert({d.box.x, d.box.y});
      }
    }
    for (Category c : kTrackedCategories) per_frame[c].push_back(n[c]);
  }
  auto moments = [](const std::vector<int>& v) {
    double m = 0, ss = 0;
    for (int x : v) m += x;
    m /= double(v.size());
    for (int x : v) ss += (x - m) * (x - m);
    return std::pair{m, ss / double(v.size())};
  };
  const auto [car_mean, car_var] = moments(per_frame[Category::Car]);
  EXPECT_NEAR(car_mean, 1.5, 0.06);
  EXPECT_NEAR(car_var, 1.5, 0.12);  // single-frame clutter is Poisson per frame
  EXPECT_NEAR(moments(per_frame[Category::Pedestrian]).first, 0.8, 0.1);
  EXPECT_NEAR(moments(per_frame[Category::Cyclist]).first, 2.0, 0.08);
  EXPECT_NEAR(double(pedestrian_detections) / double(ghosts.size()), 5.0, 0.3);
}

// One car driving 1 m a frame along x (jumping back every 60 frames), no poses.
Sequence car_driving_along_x(std::size_t frames) {
  Sequence s;
  s.name = "moving";
  for (std::size_t f = 0; f < frames; ++f) {
    s.timestamps.push_back(0.1 * double(f));
    GroundTruthObject g;
    g.track_id = 1;
    g.category = Category::Car;
    g.box = Box{10.0 + std::fmod(double(f), 60.0), 2.0, 0.8, 4.0, 1.8, 1.6, 0.0};
    s.ground_truth.push_back({g});
  }
  return s;
}

// Clutter of the car and pedestrian classes only beside objects, exact positions, lasting 10
// frames on average, with radar summaries of no noise; the car class's boxes follow the object.
SensorModel clutter_beside_objects() {
  SensorModel m;
  for (Category c : {Category::Car, Category::Pedestrian}) {
    ClassSensorModel& k = *m.for_category(c);
    k = clutter_only(1.0, 10);
    k.false_positives.near_object_fraction = 1.0;
    k.false_positives.near_object_distance = {1.0, 3.0};
    k.doppler = DopplerModel{0, 1, 0, 0};
  }
  m.car.false_positives.near_follow_fraction = 1.0;
  return m;
}

TEST(SensorSimulation, FalseBoxesBesideAnObjectMoveWithItWhenTheyFollow) {
  // The car class's boxes follow the car, the pedestrian class's stand still.
  const Sequence s = car_driving_along_x(2000);
  const SensorModel m = clutter_beside_objects();
  const PerFrame<Detection> dets = simulate_detections(s, m, 12);
  // Per class: boxes that keep their offset from the car, or their position, from the previous
  // frame (a box born in this frame does neither; the car jumps back every 60 frames).
  std::map<Category, std::array<std::size_t, 3>> kept;  // offset, position, all
  for (std::size_t f = 1; f < dets.size(); ++f) {
    if (f % 60 == 0) continue;
    const Box &now = s.ground_truth[f][0].box, &before = s.ground_truth[f - 1][0].box;
    for (const Detection& d : dets[f]) {
      auto& k = kept[d.category];
      ++k[2];
      // A following box holds its car's reflections: the car's radial velocity (10 m/s along x,
      // central differences, away from the jumps); a still one's is 0 (no poses).
      ASSERT_TRUE(d.radar && d.radar->mean_relative_radial_velocity);
      const double radial = 10.0 * d.box.x / std::hypot(d.box.x, d.box.y);
      if (f % 60 != 59) {
        EXPECT_NEAR(*d.radar->mean_relative_radial_velocity,
                    d.category == Category::Car ? radial : 0.0, 1e-9);
      }
      for (const Detection& e : dets[f - 1]) {
        if (e.category != d.category) continue;
        k[0] += std::abs((d.box.x - now.x) - (e.box.x - before.x)) < 1e-9 &&
                std::abs((d.box.y - now.y) - (e.box.y - before.y)) < 1e-9;
        k[1] += d.box.x == e.box.x && d.box.y == e.box.y;
      }
    }
  }
  for (Category c : {Category::Car, Category::Pedestrian}) ASSERT_GT(kept[c][2], 1500u);
  // Nine in ten continue (a lifetime of mean 10 frames ends with probability 0.1 a frame).
  const auto share = [&](Category c, int i) { return double(kept[c][i]) / double(kept[c][2]); };
  EXPECT_NEAR(share(Category::Car, 0), 0.9, 0.03);
  EXPECT_EQ(kept[Category::Car][1], 0u);
  EXPECT_NEAR(share(Category::Pedestrian, 1), 0.9, 0.03);
  EXPECT_EQ(kept[Category::Pedestrian][0], 0u);
}

TEST(SensorSimulation, FalseBoxesReflectByTheirOwnModelWhenItIsFitted) {
  // The scene above, longer: the car class's false boxes follow the car, the pedestrian class's
  // stand still. By the false boxes' own model 0.4 of them hold no point; of the others 0.5 move:
  // the car's with its radial velocity (sigma 0 here), the pedestrians' (no object to follow)
  // with N(0, 3); the rest are clutter at exactly 0.
  const Sequence s = car_driving_along_x(12000);
  SensorModel m = clutter_beside_objects();
  for (ClassSensorModel* k : {&m.car, &m.pedestrian})
    k->doppler->false_boxes = FalseDopplerModel{0.4, 3, 0, 0.5, 3};
  const PerFrame<Detection> dets = simulate_detections(s, m, 12);
  std::map<Category, std::array<std::size_t, 4>> n;  // all, empty, at the host's radial, at 0
  std::map<Category, std::vector<double>> points, moving;
  for (std::size_t f = 1; f + 1 < dets.size(); ++f) {
    if (f % 60 == 0 || f % 60 == 59) continue;  // the car jumps back: no central difference
    for (const Detection& d : dets[f]) {
      ASSERT_TRUE(d.radar.has_value());
      auto& k = n[d.category];
      ++k[0];
      if (d.radar->num_points == 0) {
        ++k[1];
        EXPECT_EQ(d.radar->mean_radial_velocity, 0.0);  // as a real empty box: no Doppler
        EXPECT_FALSE(d.radar->mean_relative_radial_velocity.has_value());
        continue;
      }
      points[d.category].push_back(d.radar->num_points);
      const double v = d.radar->mean_radial_velocity;
      const double host = 10.0 * d.box.x / std::hypot(d.box.x, d.box.y);
      if (std::abs(v - host) < 1e-9)
        ++k[2];
      else if (v == 0.0)
        ++k[3];
      else
        moving[d.category].push_back(v);
      EXPECT_EQ(*d.radar->mean_relative_radial_velocity, v);  // no poses: no ego motion
    }
  }
  for (Category c : {Category::Car, Category::Pedestrian}) {
    const auto& k = n[c];
    ASSERT_GT(k[0], 10000u);
    EXPECT_NEAR(double(k[1]) / double(k[0]), 0.4, 0.015);
    EXPECT_NEAR(mean(points[c]), 3.0, 0.05);
  }
  const auto& car = n[Category::Car];
  EXPECT_NEAR(double(car[2]) / double(car[0] - car[1]), 0.5, 0.015);
  EXPECT_NEAR(double(car[3]) / double(car[0] - car[1]), 0.5, 0.015);
  EXPECT_TRUE(moving[Category::Car].empty());
  const auto& ped = n[Category::Pedestrian];
  EXPECT_EQ(ped[2], 0u);
  EXPECT_NEAR(double(ped[3]) / double(ped[0] - ped[1]), 0.5, 0.015);
  EXPECT_NEAR(stddev(moving[Category::Pedestrian]), 3.0, 0.1);
}

// A car driving away along +x from (10, 3), `step` metres a frame at 10 Hz, from a still sensor.
Sequence car_driving_away(std::size_t frames, double step) {
  Sequence s;
  s.ground_truth.assign(frames, {});
  for (std::size_t f = 0; f < frames; ++f) {
    s.timestamps.push_back(0.1 * double(f));
    GroundTruthObject g;
    g.track_id = 1;
    g.category = Category::Car;
    g.box = Box{10 + step * double(f), 3.0, 0.8, 4, 1.8, 1.6, 0};
    s.ground_truth[f].push_back(g);
  }
  return s;
}

TEST(SensorSimulation, TrueBoxesWithoutReflectionsCarryNoDoppler) {
  // A car driving away at 0.5 m/s; a quarter of its boxes hold no radar point.
  const Sequence s = car_driving_away(2000, 0.05);
  SensorModel m;
  m.car.doppler = DopplerModel{0.2, 5, 10, 2};
  m.car.doppler->empty_fraction = 0.25;
  const PerFrame<Detection> dets = simulate_detections(s, m, 5);
  std::size_t empty = 0;
  std::vector<double> points;
  for (std::size_t f = 0; f < 2000; ++f) {
    ASSERT_EQ(dets[f].size(), 1u);
    const RadarSummary& r = *dets[f][0].radar;
    if (r.num_points == 0) {
      ++empty;
      EXPECT_EQ(r.mean_radial_velocity, 0.0);
      EXPECT_FALSE(r.mean_relative_radial_velocity.has_value());
    } else {
      points.push_back(r.num_points);
    }
  }
  EXPECT_NEAR(double(empty) / 2000.0, 0.25, 0.03);  // 3 standard errors
  EXPECT_NEAR(mean(points), 5.0, 0.2);
}

TEST(SensorSimulation, ClutterDoesNotChangeTrueDetectionsAndSeedsReproduce) {
  const Sequence s = still_scene(300, 4);
  SensorModel a;
  a.car = true_only(0.5, 2);
  a.car.true_score = {0.9, 0, 0.9, 0.9};
  a.car.false_score = {0.1, 0, 0.1, 0.1};
  a.car.false_positives.rate = 1.0;
  SensorModel b = a;
  b.car.false_positives.rate = 3.0;
  const PerFrame<Detection> da = simulate_detections(s, a, 77), db = simulate_detections(s, b, 77);
  const PerFrame<Detection> da2 = simulate_detections(s, a, 77), dc = simulate_detections(s, a, 78);
  std::size_t fa = 0, fb = 0, differ = 0;
  for (std::size_t f = 0; f < s.num_frames(); ++f) {
    std::vector<double> ta, tb;
    for (const Detection& d : da[f]) (d.score > 0.5 ? ta.push_back(d.box.x) : void(++fa));
    for (const Detection& d : db[f]) (d.score > 0.5 ? tb.push_back(d.box.x) : void(++fb));
    EXPECT_EQ(ta, tb) << "frame " << f;
    ASSERT_EQ(da[f].size(), da2[f].size());
    for (std::size_t i = 0; i < da[f].size(); ++i) EXPECT_EQ(da[f][i].box.x, da2[f][i].box.x);
    differ += da[f].size() != dc[f].size() || (!da[f].empty() && da[f][0].box.x != dc[f][0].box.x);
  }
  EXPECT_NEAR(double(fb) / double(fa), 3.0, 0.5);
  EXPECT_GT(differ, 100u);
}

TEST(SensorSimulation, DopplerAndVelocityOfAMovingObject) {
  // A car driving away along +x at 5 m/s, seen by a still sensor.
  const Sequence s = car_driving_away(400, 0.5);
  SensorModel m;
  m.car.velocity_sigma = 0.3;
  m.car.doppler = DopplerModel{0.2, 5, 10, 2};
  const PerFrame<Detection> dets = simulate_detections(s, m, 5);
  std::vector<double> radial_error, vx, vy, points;
  for (std::size_t f = 0; f < 400; ++f) {
    ASSERT_EQ(dets[f].size(), 1u);
    const Detection& d = dets[f][0];
    ASSERT_TRUE(d.radar && d.velocity);
    const Box& g = s.ground_truth[f][0].box;
    radial_error.push_back(d.radar->mean_radial_velocity - 5.0 * g.x / std::hypot(g.x, g.y));
    vx.push_back((*d.velocity)[0]);
    vy.push_back((*d.velocity)[1]);
    points.push_back(d.radar->num_points);
    EXPECT_GE(d.radar->num_points, 1);
  }
  EXPECT_NEAR(mean(radial_error), 0.0, 0.05);
  EXPECT_NEAR(stddev(radial_error), 0.2, 0.025);
  EXPECT_NEAR(mean(vx), 5.0, 0.06);
  EXPECT_NEAR(mean(vy), 0.0, 0.06);
  EXPECT_NEAR(stddev(vx), 0.3, 0.04);
  EXPECT_NEAR(mean(points), 5.0, 0.35);
}

TEST(SensorSimulation, TheRelativeDopplerAddsTheEgosOwnMotion) {
  // A car standing still at world (30, 4) while the ego drives along +x at 10 m/s: over ground
  // its radial velocity is 0, relative to the ego -10 x cos(bearing); both carry the same noise.
  Sequence s;
  s.ground_truth.assign(200, {});
  std::vector<Eigen::Matrix4d> poses;
  for (std::size_t f = 0; f < 200; ++f) {
    s.timestamps.push_back(0.1 * double(f));
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose(0, 3) = 1.0 * double(f) - 100;  // from (-100, 0) to (99, 0)
    poses.push_back(pose);
    GroundTruthObject g;
    g.track_id = 1;
    g.category = Category::Car;
    g.box = Box{30 - pose(0, 3), 4.0, 0.8, 4, 1.8, 1.6, 0};
    s.ground_truth[f].push_back(g);
  }
  SensorModel m;
  m.car.doppler = DopplerModel{0.2, 5, 10, 2};
  const PerFrame<Detection> dets = simulate_detections(s, m, 5, poses);
  std::vector<double> compensated, offset_error;
  for (std::size_t f = 1; f + 1 < 200; ++f) {
    ASSERT_EQ(dets[f].size(), 1u);
    const RadarSummary& r = *dets[f][0].radar;
    ASSERT_TRUE(r.mean_relative_radial_velocity.has_value());
    const Box& d = dets[f][0].box;
    compensated.push_back(r.mean_radial_velocity);
    const double ego_radial = -10.0 * d.x / std::hypot(d.x, d.y);
    offset_error.push_back(*r.mean_relative_radial_velocity - r.mean_radial_velocity - ego_radial);
  }
  EXPECT_NEAR(mean(compensated), 0.0, 0.05);
  EXPECT_NEAR(stddev(compensated), 0.2, 0.025);
  for (double e : offset_error) EXPECT_NEAR(e, 0.0, 1e-9);
}

TEST(SensorSimulation, ClutterStaysPutInTheWorldWhileTheEgoMoves) {
  // No objects; the ego drives along +x at 1 m per frame; a persistent ghost must appear to
  // move backwards by 1 m per frame in the ego frame.
  Sequence s;
  s.ground_truth.assign(200, {});
  for (std::size_t f = 0; f < 200; ++f) {
    s.timestamps.push_back(0.1 * double(f));
    Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
    p(0, 3) = double(f);
    s.ego_poses.push_back(p);
  }
  SensorModel m;
  m.car = clutter_only(0.5, 1000);
  const PerFrame<Detection> dets = simulate_detections(s, m, 2);
  int checked = 0;
  for (std::size_t f = 1; f < 200; ++f)
    for (const Detection& d : dets[f])
      for (const Detection& e : dets[f - 1])
        if (std::abs(e.box.y - d.box.y) < 1e-9 && std::abs(e.box.x - 1.0 - d.box.x) < 1e-9)
          ++checked;
  EXPECT_GT(checked, 50);
}

// The recall of each track of class c (no false positives: every detection within 2 m is its).
std::vector<double> track_recalls(const Sequence& s, const PerFrame<Detection>& dets, Category c) {
  std::map<int, std::pair<int, int>> hits_frames;
  for (std::size_t f = 0; f < s.num_frames(); ++f)
    for (const GroundTruthObject& g : s.ground_truth[f]) {
      if (g.category != c) continue;
      bool hit = false;
      for (const Detection& d : dets[f])
        hit |= d.category == c && std::hypot(d.box.x - g.box.x, d.box.y - g.box.y) < 2.0;
      hits_frames[g.track_id].first += hit;
      ++hits_frames[g.track_id].second;
    }
  std::vector<double> r;
  for (const auto& [id, hf] : hits_frames) r.push_back(double(hf.first) / double(hf.second));
  return r;
}

TEST(SensorSimulation, DetectabilitySpreadsTheTracksRecallsAroundTheSameMean) {
  const Sequence s = still_scene(100, 200);
  SensorModel m;
  m.car = true_only(0.5, 2);  // p 0.5, bursts of 2: each frame independent
  m.car.detectability_sigma = 1.0;
  m.pedestrian = true_only(0.5, 2);
  const PerFrame<Detection> dets = simulate_detections(s, m, 5);
  // sigma 1 at p 0.5: a track's probability is Phi(z), uniform on (0, 1): variance 1/12 of the
  // probabilities, plus E[p (1 - p)] / 100 = 1/600 of the frames' draws.
  const std::vector<double> car = track_recalls(s, dets, Category::Car);
  ASSERT_EQ(car.size(), 200u);
  EXPECT_NEAR(mean(car), 0.5, 0.03);
  EXPECT_NEAR(stddev(car) * stddev(car), 1.0 / 12 + 1.0 / 600, 0.012);
  // Off: only the frames' draws, p (1 - p) / 100 = 0.0025.
  const std::vector<double> pedestrian = track_recalls(s, dets, Category::Pedestrian);
  EXPECT_NEAR(mean(pedestrian), 0.5, 0.01);
  EXPECT_NEAR(stddev(pedestrian) * stddev(pedestrian), 0.0025, 0.0008);
}

TEST(SensorSimulation, CorrelatedCentreErrorsKeepTheirSpread) {
  const Sequence s = still_scene(2000, 6);
  SensorModel m;
  m.car = true_only(1.0, 1);
  m.car.position_error_correlation = 0.8;
  m.pedestrian = true_only(1.0, 1);
  const PerFrame<Detection> dets = simulate_detections(s, m, 9);
  for (const auto& [c, rho] :
       {std::pair{Category::Car, 0.8}, std::pair{Category::Pedestrian, 0.0}}) {
    SCOPED_TRACE(std::string(category_name(c)));
    // Every object is detected in every frame: the lag-1 correlation of its x errors.
    std::map<int, std::vector<double>> dx;
    for (std::size_t f = 0; f < s.num_frames(); ++f)
      for (const GroundTruthObject& g : s.ground_truth[f])
        for (const Detection& d : dets[f])
          if (d.category == c && g.category == c &&
              std::hypot(d.box.x - g.box.x, d.box.y - g.box.y) < 2.0)
            dx[g.track_id].push_back(d.box.x - g.box.x);
    double sab = 0, saa = 0;
    std::vector<double> all;
    for (const auto& [id, v] : dx) {
      ASSERT_EQ(v.size(), 2000u);
      for (std::size_t i = 1; i < v.size(); ++i) sab += v[i] * v[i - 1], saa += v[i - 1] * v[i - 1];
      all.insert(all.end(), v.begin(), v.end());
    }
    EXPECT_NEAR(sab / saa, rho, 0.03);
    EXPECT_NEAR(stddev(all), 0.3, 0.02);
  }
}

TEST(SensorSimulation, FalseBoxesBesideDetectedObjectsAndScoreQuantiles) {
  const Sequence s = still_scene(2000, 4);
  SensorModel m;
  for (Category c : kTrackedCategories) {
    ClassSensorModel& k = *m.for_category(c);
    k = true_only(0.5, 2);
    k.position_sigma = {0, 0, 0};
    k.true_score.quantiles = {0.5, 0.6, 0.9};  // half in [0.5, 0.6], half in [0.6, 0.9]
    k.false_score = {0.1, 0, 0.1, 0.1};
    k.false_positives.rate = 1.0;
    k.false_positives.near_object_fraction = 1.0;
    k.false_positives.near_object_distance = {0.5, 0.5};
  }
  m.car.false_positives.near_detected_fraction = 1.0;  // car: beside detected objects only
  const PerFrame<Detection> dets = simulate_detections(s, m, 21);
  std::map<Category, std::pair<std::size_t, std::size_t>> beside_seen;  // (seen, all)
  std::vector<double> scores;
  for (std::size_t f = 0; f < s.num_frames(); ++f)
    for (const Detection& d : dets[f]) {
      if (d.score > 0.2) {
        scores.push_back(d.score);
        continue;
      }
      // The object 0.5 m away (exactly, without noise) and whether it is detected.
      for (const GroundTruthObject& g : s.ground_truth[f]) {
        if (std::abs(std::hypot(d.box.x - g.box.x, d.box.y - g.box.y) - 0.5) > 1e-9) continue;
        bool seen = false;
        for (const Detection& t : dets[f])
          seen |=
              t.score > 0.2 && t.category == g.category && t.box.x == g.box.x && t.box.y == g.box.y;
        beside_seen[d.category].first += seen;
        ++beside_seen[d.category].second;
      }
    }
  for (Category c : kTrackedCategories) ASSERT_GT(beside_seen[c].second, 1500u);
  EXPECT_EQ(beside_seen[Category::Car].first, beside_seen[Category::Car].second);
  // Off: beside any object, detected or not (p 0.5).
  const auto& [seen, all] = beside_seen[Category::Pedestrian];
  EXPECT_NEAR(double(seen) / double(all), 0.5, 0.04);
  std::size_t low = 0;
  for (double x : scores) {
    EXPECT_GE(x, 0.5);
    EXPECT_LE(x, 0.9);
    low += x <= 0.6;
  }
  EXPECT_NEAR(double(low) / double(scores.size()), 0.5, 0.01);
  EXPECT_NEAR(mean(scores), 0.5 * 0.55 + 0.5 * 0.75, 0.005);
}

TEST(SensorSimulation, TrueScoresComeFromTheirRangesBin) {
  const Sequence s = still_scene(200, 20);  // ranges 10, 16, ..., 124 m
  SensorModel m;
  m.car = true_only(0.7, 2);
  m.car.position_sigma = {0, 0, 0};
  m.car.true_score.quantiles = {0.5, 0.6};
  m.car.true_score.by_range = {{40.0, {0.8, 0.9}}, {1000.0, {0.2, 0.3}}};
  const PerFrame<Detection> dets = simulate_detections(s, m, 4);
  std::size_t near = 0, far = 0;
  for (const auto& frame : dets)
    for (const Detection& d : frame) {
      if (d.category != Category::Car) continue;
      const bool is_near = std::hypot(d.box.x, d.box.y) <= 40.0;
      near += is_near, far += !is_near;
      EXPECT_GE(d.score, is_near ? 0.8 : 0.2);
      EXPECT_LE(d.score, is_near ? 0.9 : 0.3);
    }
  EXPECT_GT(near, 400u);  // 6 objects within 40 m, 200 frames, p 0.7
  EXPECT_GT(far, 1500u);
}

TEST(SensorSimulation, TrueScoresFollowTheTracksDetectabilityAndKeepTheirDistribution) {
  const Sequence s = still_scene(100, 200);
  SensorModel coupled, plain;
  for (SensorModel* m : {&coupled, &plain}) {
    m->car = true_only(0.5, 2);
    m->car.detectability_sigma = 1.0;
    m->car.true_score.quantiles = {0.0, 1.0};  // uniform scores
  }
  coupled.car.score_detectability_correlation = 0.9;
  const PerFrame<Detection> a = simulate_detections(s, coupled, 8),
                            b = simulate_detections(s, plain, 8);
  // The same uniform draws make the scores: every other draw (hits, boxes) is unchanged.
  ASSERT_EQ(a.size(), b.size());
  std::vector<double> scores;
  for (std::size_t f = 0; f < a.size(); ++f) {
    ASSERT_EQ(a[f].size(), b[f].size());
    std::multiset<double> xa, xb;  // a frame's detections are in score order
    for (std::size_t i = 0; i < a[f].size(); ++i) {
      xa.insert(a[f][i].box.x), xb.insert(b[f][i].box.x);
      if (a[f][i].category == Category::Car) scores.push_back(a[f][i].score);
    }
    EXPECT_EQ(xa, xb);
  }
  // Phi(r z + sqrt(1 - r^2) e) is uniform for a standard normal z. Over the detections (more of
  // them from the often-detected tracks) z has mean 0.564 and variance 0.682 here; standardised
  // by those two moments it has the normal's mean and spread but not quite its shape: mean 1/2,
  // a quarter below 1/4 to within 0.04 (uncorrected: mean Phi(0.508 / sqrt(1.742)) = 0.65).
  EXPECT_NEAR(mean(scores), 0.5, 0.02);
  std::size_t low = 0;
  for (double x : scores) low += x < 0.25;
  EXPECT_NEAR(double(low) / double(scores.size()), 0.25, 0.04);
  // Per track, recall Phi(z) (p 0.5, sigma 1) and mean score Phi(0.9 z / sqrt(1.19)): nearly
  // the same function of z, so their correlation is near 1 (0.99 without the frames' noise);
  // without the coupling, none.
  const auto correlation = [&](const PerFrame<Detection>& dets) {
    std::map<int, std::array<double, 3>> per_track;  // frames, hits, score sum
    for (std::size_t f = 0; f < s.num_frames(); ++f)
      for (const GroundTruthObject& g : s.ground_truth[f]) {
        if (g.category != Category::Car) continue;
        auto& t = per_track[g.track_id];
        ++t[0];
        for (const Detection& d : dets[f])
          if (d.category == Category::Car && std::hypot(d.box.x - g.box.x, d.box.y - g.box.y) < 2)
            ++t[1], t[2] += d.score;
      }
    std::vector<double> recall, score;
    for (const auto& [id, t] : per_track)
      if (t[1] >= 2) recall.push_back(t[1] / t[0]), score.push_back(t[2] / t[1]);
    const double mr = mean(recall), ms = mean(score);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < recall.size(); ++i) {
      sxy += (recall[i] - mr) * (score[i] - ms);
      sxx += (recall[i] - mr) * (recall[i] - mr);
      syy += (score[i] - ms) * (score[i] - ms);
    }
    return sxy / std::sqrt(sxx * syy);
  };
  EXPECT_GT(correlation(a), 0.9);
  EXPECT_LT(std::abs(correlation(b)), 0.2);
}

TEST(SensorSimulation, OneClassesPerObjectTermsLeaveTheOtherClassesDetections) {
  const Sequence s = still_scene(300, 4);
  SensorModel a;
  for (Category c : kTrackedCategories) *a.for_category(c) = true_only(0.5, 2);
  SensorModel b = a;
  b.car.detectability_sigma = 1.5;
  b.car.position_error_correlation = 0.9;
  b.car.false_positives.rate = 1;
  b.car.false_positives.near_object_fraction = 1;
  b.car.false_positives.near_detected_fraction = 1;
  const PerFrame<Detection> da = simulate_detections(s, a, 4), db = simulate_detections(s, b, 4);
  std::size_t cars_a = 0, cars_b = 0;
  for (std::size_t f = 0; f < s.num_frames(); ++f) {
    std::vector<std::pair<double, double>> ka, kb;
    for (const Detection& d : da[f])
      d.category == Category::Car ? void(++cars_a) : void(ka.emplace_back(d.box.x, d.score));
    for (const Detection& d : db[f])
      d.category == Category::Car ? void(++cars_b) : void(kb.emplace_back(d.box.x, d.score));
    EXPECT_EQ(ka, kb) << "frame " << f;
  }
  EXPECT_GT(cars_b, cars_a);  // the false boxes
}

TEST(SensorSimulation, FalsePositivesPerObjectFollowTheScenesDensity) {
  // Two scenes of 10 frames with 2 objects of each class a frame, and one without cyclists:
  // 20 frames, 40 car and 40 pedestrian boxes, 20 cyclist boxes -> 2, 2 and 1 a frame.
  Sequence none_cyclist = still_scene(10, 2);
  for (auto& frame : none_cyclist.ground_truth)
    std::erase_if(frame,
                  [](const GroundTruthObject& g) { return g.category == Category::Cyclist; });
  const std::vector<Sequence> scene{still_scene(10, 2), none_cyclist};
  SensorModel model;
  model.car.false_positives.rate = 3;
  model.car.false_positives.objects_per_frame = 0.5;  // fitted where 0.5 cars a frame
  model.pedestrian.false_positives.rate = 1;
  model.pedestrian.false_positives.objects_per_frame = 4;
  model.cyclist.false_positives.rate = 0.2;
  model.cyclist.false_positives.objects_per_frame = 0.1;
  const SensorModel scaled = with_false_positives_per_object(model, scene, "m.json");
  // Rate x scene density / fitted density: false boxes per object stay 3 / 0.5 = 6, 1 / 4 and 2.
  EXPECT_DOUBLE_EQ(scaled.car.false_positives.rate, 12.0);
  EXPECT_DOUBLE_EQ(scaled.pedestrian.false_positives.rate, 0.5);
  EXPECT_DOUBLE_EQ(scaled.cyclist.false_positives.rate, 2.0);
  EXPECT_EQ(scaled.car.false_positives.objects_per_frame, 2.0);
  EXPECT_EQ(scaled.cyclist.false_positives.objects_per_frame, 1.0);
  // Again on the same scene: nothing changes.
  EXPECT_EQ(with_false_positives_per_object(scaled, scene, "m.json").car.false_positives.rate,
            scaled.car.false_positives.rate);
  // A class the scene lacks keeps its rate, even without a density; one it holds needs one.
  SensorModel unknown = model;
  unknown.cyclist.false_positives.objects_per_frame = 0;
  const std::vector<Sequence> without{none_cyclist};
  EXPECT_EQ(
      with_false_positives_per_object(unknown, without, "m.json").cyclist.false_positives.rate,
      0.2);
  SensorModel clean = unknown;
  clean.cyclist.false_positives.rate = 0;  // no false box: nothing to scale, no density needed
  EXPECT_EQ(with_false_positives_per_object(clean, scene, "m.json").cyclist.false_positives.rate,
            0.0);
  try {
    with_false_positives_per_object(unknown, scene, "m.json");
    FAIL() << "a class without its fitted density was rescaled";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "m.json");
    EXPECT_EQ(e.where(), "/classes/cyclist/false_positives");
    EXPECT_EQ(e.field(), "objects_per_frame");
  }
}

}  // namespace
}  // namespace motbench::sim
