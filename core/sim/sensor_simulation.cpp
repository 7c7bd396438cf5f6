#include "core/sim/sensor_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include "core/io/input_error.hpp"
#include "core/sim/ground_truth_motion.hpp"
#include "core/sim/random.hpp"
#include "core/sim/scenario.hpp"

namespace motbench::sim {

namespace {

constexpr double kPi = std::numbers::pi;
const std::vector<Eigen::Matrix4d> kNoPoses;

// A score from the measured quantiles when the model has them; else from the normal cut to
// [min, max]. While most draws land inside (the presets), by
// rejection — the draws the built-in benchmark was made with; when fewer than half would (a fit
// whose normal lies mostly outside: SMURF's false-positive scores have their mean near -2.7 for
// [0.1, 0.65]), by inverting the CDF: rejection would fall back to one clamped value.
double draw_score(const ScoreDistribution& s, Rng& rng) {
  if (!s.quantiles.empty()) return quantile_at(s.quantiles, rng.uniform());
  if (s.sigma <= 0) return std::clamp(s.mean, s.min, s.max);
  const auto cdf = [&](double x) {
    return 0.5 * std::erfc(-(x - s.mean) / s.sigma / std::numbers::sqrt2);
  };
  if (cdf(s.max) - cdf(s.min) < 0.5) return rng.truncated_normal(s.mean, s.sigma, s.min, s.max);
  for (int attempt = 0; attempt < 16; ++attempt) {
    const double x = rng.normal(s.mean, s.sigma);
    if (x >= s.min && x <= s.max) return x;
  }
  return std::clamp(s.mean, s.min, s.max);
}

// The detectability z of a track, standardised over the detections it gets: a detected object
// is detected (P = Phi(a + s z), a = sqrt(1 + s^2) Phi^-1(p)) more often the higher its z, so
// over detections z has mean k l and variance 1 - k^2 (c l + l^2), with c = Phi^-1(p),
// l = phi(c) / p and k = s / sqrt(1 + s^2) (a normal truncated by the probit's latent).
// Without it the coupled scores of the detections would shift up, off the measured ones.
double over_detections(double z, double p, double s) {
  if (s <= 0 || p <= 0 || p >= 1) return z;
  const double c = inverse_normal_cdf(p), l = std::exp(-0.5 * c * c) / std::sqrt(2 * kPi) / p;
  const double k = s / std::sqrt(1 + s * s);
  return (z - k * l) / std::sqrt(std::max(1e-6, 1 - k * k * (c * l + l * l)));
}

// A true score of an object at `range` whose detectability, standardised over its detections,
// is z: from its range's quantiles, and with a correlation r > 0 the quantile at
// Phi(r z + sqrt(1 - r^2) e), e taken from the same uniform draw as without, so the other
// draws do not move.
double draw_true_score(const ClassSensorModel& m, double range, double z, Rng& rng) {
  const std::vector<double>& q = m.true_score.quantiles_at(range);
  if (q.empty()) return draw_score(m.true_score, rng);
  const double u = rng.uniform(), r = m.score_detectability_correlation;
  if (r <= 0) return quantile_at(q, u);
  const double e = inverse_normal_cdf(std::clamp(u, 1e-12, 1 - 1e-12));
  return quantile_at(q, normal_cdf(r * z + std::sqrt(1 - r * r) * e));
}

Eigen::Vector2d to_ego(const Eigen::Matrix4d& pose, const Eigen::Vector2d& world) {
  return pose.block<2, 2>(0, 0).transpose() * (world - pose.block<2, 1>(0, 3));
}

// A box's radar fields: `points` reflections whose mean compensated radial velocity is `radial`
// (noise included), and RCS as fitted. The radar's relative radial velocity differs from the
// compensated one by the ego's own motion only (`ego_part`): it carries the same noise, and
// takes no draw of its own (so the draws stay those of the models without it).
RadarSummary reflections(int points, double radial, double ego_part, const DopplerModel& m,
                         Rng& rng) {
  RadarSummary r;
  r.num_points = points;
  r.mean_radial_velocity = radial;
  r.mean_rcs = rng.normal(m.mean_rcs, m.rcs_sigma);
  r.mean_relative_radial_velocity = radial + ego_part;
  return r;
}

// Whether a box holds no reflection at all; draws only when the model says some do, so that the
// draws stay those of the models without it. An empty box carries no Doppler, as a real one.
bool empty_box(double empty_fraction, Rng& rng) {
  return empty_fraction > 0 && rng.bernoulli(empty_fraction);
}

// A velocity estimate, for the sources that give one (CenterPoint's head).
void add_velocity(Detection& d, const ClassSensorModel& m, const Eigen::Vector2d& velocity,
                  Rng& rng) {
  if (m.velocity_sigma)
    d.velocity = std::array<double, 2>{rng.normal(velocity.x(), *m.velocity_sigma),
                                       rng.normal(velocity.y(), *m.velocity_sigma)};
}

// The reflections of an object moving at `velocity` (over ground) and `relative` (in the moving
// ego frame), both in ego axes, seen in a box at `b`: its radial velocity with the model's noise.
RadarSummary object_reflections(int points, const Eigen::Vector2d& velocity,
                                const Eigen::Vector2d& relative, const Box& b,
                                const DopplerModel& m, Rng& rng) {
  const double radial = radial_velocity(velocity, b.x, b.y);
  const double measured = rng.normal(radial, m.sigma);
  return reflections(points, measured, radial_velocity(relative, b.x, b.y) - radial, m, rng);
}

// Velocity / Doppler fields of a detection of an object moving at `velocity` and `relative`.
void add_motion(Detection& d, const ClassSensorModel& m, const Eigen::Vector2d& velocity,
                const Eigen::Vector2d& relative, Rng& rng) {
  add_velocity(d, m, velocity, rng);
  if (!m.doppler) return;
  if (empty_box(m.doppler->empty_fraction, rng)) {
    d.radar = RadarSummary{};
    return;
  }
  const int points = 1 + rng.poisson(m.doppler->mean_points - 1);
  d.radar = object_reflections(points, velocity, relative, d.box, *m.doppler, rng);
}

// Velocity / Doppler fields of a false box by the false boxes' own reflection model: clutter
// standing still over ground (`clutter_relative`: its velocity in the moving ego frame) or, as
// often as fitted, a moving reflector — the object it follows, if any, else one of unknown motion.
void add_false_motion(Detection& d, const ClassSensorModel& m, const GroundTruthObject* host,
                      const Eigen::Vector2d& velocity, const Eigen::Vector2d& relative,
                      const Eigen::Vector2d& clutter_relative, Rng& rng) {
  add_velocity(d, m, velocity, rng);
  const FalseDopplerModel& f = *m.doppler->false_boxes;
  if (empty_box(f.empty_fraction, rng)) {
    d.radar = RadarSummary{};
    return;
  }
  const int points = 1 + rng.poisson(f.mean_points - 1);
  const bool moving = f.moving_fraction > 0 && rng.bernoulli(f.moving_fraction);
  if (moving && host) {
    d.radar = object_reflections(points, velocity, relative, d.box, *m.doppler, rng);
  } else {
    d.radar = reflections(points, rng.normal(0.0, moving ? f.moving_sigma : f.static_sigma),
                          radial_velocity(clutter_relative, d.box.x, d.box.y), *m.doppler, rng);
  }
}

Box add_box_noise(Box b, const ClassSensorModel& m, Rng& rng) {
  b.x = rng.normal(b.x, m.position_sigma[0]);
  b.y = rng.normal(b.y, m.position_sigma[1]);
  b.z = rng.normal(b.z, m.position_sigma[2]);
  b.l = std::max(0.05, rng.normal(b.l, m.size_sigma[0]));
  b.w = std::max(0.05, rng.normal(b.w, m.size_sigma[1]));
  b.h = std::max(0.05, rng.normal(b.h, m.size_sigma[2]));
  const double flip =
      m.yaw_flip_probability > 0 && rng.bernoulli(m.yaw_flip_probability) ? kPi : 0.0;
  b.yaw = wrap_angle(rng.normal(b.yaw, m.yaw_sigma) + flip);
  return b;
}

// The miss chain and the random stream of one ground-truth track; the states of the terms that
// tie its detections together (detectability, correlated centre errors) draw from a stream
// of their own, so that the draws of `rng` are the same whether those terms are on or off.
struct TrackState {
  Rng rng;
  Rng structure;
  bool detected = false;
  std::size_t last_frame = static_cast<std::size_t>(-1);
  double detectability = 0;              // standard normal, per track
  std::array<double, 3> error{0, 0, 0};  // standard normal AR(1) states of the centre error
};

// A standard normal AR(1) state one frame on (`continues`), or drawn afresh.
void advance(double& state, double correlation, bool continues, Rng& rng) {
  state = continues ? correlation * state + std::sqrt(1 - correlation * correlation) * rng.normal()
                    : rng.normal();
}

// The detection probability of a track with standard normal detectability z: its mean over z is p.
double with_detectability(double p, double sigma, double z) {
  if (p <= 0 || p >= 1) return p;
  return normal_cdf(std::sqrt(1 + sigma * sigma) * inverse_normal_cdf(p) + sigma * z);
}

// A false detection that may persist: fixed in the world (or in the ego frame without poses).
struct Ghost {
  Eigen::Vector2d world;
  Box box;  // size, height and yaw; x, y are set per frame
  int frames_left = 1;
  // The object it moves with (category, track id) and its offset from it, when it follows one.
  std::optional<std::pair<Category, int>> host;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};

// Where a new false box goes: ego-frame position, and the object it was placed beside, if any.
struct Placement {
  Eigen::Vector2d ego;
  const GroundTruthObject* beside = nullptr;
};

class Simulation {
 public:
  Simulation(const Sequence& seq, const SensorModel& model, std::uint64_t seed,
             const std::vector<Eigen::Matrix4d>& poses)
      : seq_(seq),
        model_(model),
        seed_(seed),
        poses_(poses),
        motion_(seq, poses),
        relative_motion_(seq, {}) {}

  PerFrame<Detection> run() {
    PerFrame<Detection> out(seq_.num_frames());
    // False boxes beside detected objects need every class's detections of the frame first.
    bool beside_detected = false;
    for (Category c : kTrackedCategories)
      beside_detected |= model_.for_category(c)->false_positives.near_detected_fraction > 0;
    for (std::size_t f = 0; f < seq_.num_frames(); ++f) {
      update_ground(f);
      detected_.clear();
      if (beside_detected) {
        for (Category c : kTrackedCategories) true_detections(f, c, out[f]);
        for (Category c : kTrackedCategories) false_detections(f, c, out[f]);
      } else {
        for (Category c : kTrackedCategories) {
          true_detections(f, c, out[f]);
          false_detections(f, c, out[f]);
        }
      }
      std::stable_sort(out[f].begin(), out[f].end(), [](const Detection& a, const Detection& b) {
        if (a.category != b.category) return a.category < b.category;
        return a.score > b.score;
      });
    }
    return out;
  }

 private:
  TrackState& track(Category c, int track_id) {
    const auto key = std::make_pair(static_cast<int>(c), track_id);
    auto it = tracks_.find(key);
    if (it == tracks_.end()) {
      const std::uint64_t stream = (static_cast<std::uint64_t>(c) << 40) ^
                                   static_cast<std::uint64_t>(static_cast<std::uint32_t>(track_id));
      it = tracks_
               .emplace(key, TrackState{Rng(mix_seed(seed_, stream)),
                                        Rng(mix_seed(mix_seed(seed_, stream), 0x57u))})
               .first;
      it->second.detectability = it->second.structure.normal();
    }
    return it->second;
  }

  void true_detections(std::size_t f, Category c, std::vector<Detection>& out) {
    const ClassSensorModel& m = *model_.for_category(c);
    for (const GroundTruthObject& g : seq_.ground_truth[f]) {
      if (g.category != c) continue;
      TrackState& t = track(c, g.track_id);
      const bool continues = f > 0 && t.last_frame == f - 1;
      if (m.position_error_correlation > 0)
        for (double& e : t.error) advance(e, m.position_error_correlation, continues, t.structure);
      const double range = std::hypot(g.box.x, g.box.y);
      const double p_range = m.detection_probability_at(range);
      double p = p_range;
      if (m.detectability_sigma > 0)
        p = with_detectability(p, m.detectability_sigma, t.detectability);
      if (continues) {
        const MissChain chain = miss_chain(p, m.mean_miss_burst);
        t.detected = t.detected ? !t.rng.bernoulli(chain.p_miss_after_detection)
                                : t.rng.bernoulli(chain.p_detection_after_miss);
      } else {
        t.detected = t.rng.bernoulli(p);
      }
      t.last_frame = f;
      if (!t.detected) continue;
      detected_.push_back(&g);
      Detection d;
      d.category = c;
      d.box = add_box_noise(g.box, m, t.rng);
      d.score = draw_true_score(
          m, range, over_detections(t.detectability, p_range, m.detectability_sigma), t.rng);
      if (m.position_error_correlation > 0) {
        d.box.x = g.box.x + m.position_sigma[0] * t.error[0];
        d.box.y = g.box.y + m.position_sigma[1] * t.error[1];
        d.box.z = g.box.z + m.position_sigma[2] * t.error[2];
      }
      d.alpha = observation_angle(d.box);
      add_motion(d, m, motion_.velocity(f, g), relative_motion_.velocity(f, g), t.rng);
      out.push_back(std::move(d));
    }
  }

  Placement place_false(std::size_t f, const FalsePositiveModel& fp, Rng& rng, double& ground) {
    const auto& objects = seq_.ground_truth[f];
    std::size_t tracked = 0;
    for (const auto& g : objects) tracked += g.category <= Category::Cyclist;
    const auto beside = [&](const GroundTruthObject& g) -> Placement {
      const double d = rng.uniform(fp.near_object_distance[0], fp.near_object_distance[1]);
      const double a = rng.uniform(-kPi, kPi);
      ground = g.box.z - g.box.h / 2;
      return {{g.box.x + d * std::cos(a), g.box.y + d * std::sin(a)}, &g};
    };
    if (tracked > 0 && rng.bernoulli(fp.near_object_fraction)) {
      if (fp.near_detected_fraction > 0 && !detected_.empty() &&
          rng.bernoulli(fp.near_detected_fraction))
        return beside(*detected_[rng.index(detected_.size())]);
      std::size_t k = rng.index(tracked);
      for (const auto& g : objects) {
        if (g.category > Category::Cyclist) continue;
        if (k-- == 0) return beside(g);
      }
    }
    const double r_min = 1.0, r_max = std::max(r_min, model_.max_range);
    const double r = std::sqrt(rng.uniform(r_min * r_min, r_max * r_max));
    const double half = model_.half_field_of_view * kPi / 180.0;
    const double a = rng.uniform(-half, half);
    return {{r * std::cos(a), r * std::sin(a)}};
  }

  // A following ghost moves with its object while the object is labelled; returns the object.
  const GroundTruthObject* follow_host(std::size_t f, Ghost& g) const {
    if (!g.host) return nullptr;
    for (const GroundTruthObject& o : seq_.ground_truth[f])
      if (o.category == g.host->first && o.track_id == g.host->second) {
        g.world = motion_.world(f, o.box.x, o.box.y) + g.offset;
        return &o;
      }
    return nullptr;
  }

  int lifetime(double mean, Rng& rng) {
    if (mean <= 1) return 1;
    // Geometric with mean `mean`: survives each further frame with probability 1 - 1/mean.
    const double u = 1.0 - rng.uniform();
    return 1 + static_cast<int>(std::floor(std::log(u) / std::log(1.0 - 1.0 / mean)));
  }

  void false_detections(std::size_t f, Category c, std::vector<Detection>& out) {
    const ClassSensorModel& m = *model_.for_category(c);
    const FalsePositiveModel& fp = m.false_positives;
    if (fp.rate <= 0) return;
    const int ci = static_cast<int>(c);
    auto [it, fresh] =
        clutter_.try_emplace(ci, Rng(mix_seed(seed_, 0xC1u + static_cast<std::uint64_t>(ci))));
    Rng& rng = it->second;
    std::vector<Ghost>& ghosts = ghosts_[ci];
    // The first frame starts with the steady-state population; later frames add births.
    const int births = rng.poisson(f == 0 ? fp.rate : fp.rate / std::max(1.0, fp.mean_lifetime));
    for (int i = 0; i < births; ++i) {
      double ground = ground_;
      const Placement at = place_false(f, fp, rng, ground);
      Ghost g;
      g.world = motion_.world(f, at.ego.x(), at.ego.y());
      if (at.beside && fp.near_follow_fraction > 0 && rng.bernoulli(fp.near_follow_fraction)) {
        g.host = std::pair{at.beside->category, at.beside->track_id};
        g.offset = g.world - motion_.world(f, at.beside->box.x, at.beside->box.y);
      }
      g.box.l = std::max(0.05, rng.normal(fp.box_size[0], m.size_sigma[0]));
      g.box.w = std::max(0.05, rng.normal(fp.box_size[1], m.size_sigma[1]));
      g.box.h = std::max(0.05, rng.normal(fp.box_size[2], m.size_sigma[2]));
      g.box.z = ground + g.box.h / 2;
      g.box.yaw = rng.uniform(-kPi, kPi);
      g.frames_left = lifetime(fp.mean_lifetime, rng);
      ghosts.push_back(g);
    }
    for (Ghost& g : ghosts) {
      const GroundTruthObject* host = follow_host(f, g);
      const Eigen::Vector2d ego = poses_.empty() ? g.world : to_ego(poses_[f], g.world);
      Detection d;
      d.category = c;
      d.box = g.box;
      d.box.x = rng.normal(ego.x(), m.position_sigma[0]);
      d.box.y = rng.normal(ego.y(), m.position_sigma[1]);
      d.box.z = rng.normal(g.box.z, m.position_sigma[2]);
      d.score = draw_score(m.false_score, rng);
      d.alpha = observation_angle(d.box);
      // Clutter stands still over ground, and so moves in the ego frame as the ego does; a box
      // that follows an object holds the object's reflections and moves as it does.
      const Eigen::Vector2d clutter = ego_frame_velocity(f, g.world);
      const Eigen::Vector2d velocity = host ? motion_.velocity(f, *host) : Eigen::Vector2d::Zero();
      const Eigen::Vector2d relative = host ? relative_motion_.velocity(f, *host) : clutter;
      if (m.doppler && m.doppler->false_boxes)
        add_false_motion(d, m, host, velocity, relative, clutter, rng);
      else
        add_motion(d, m, velocity, relative, rng);
      out.push_back(std::move(d));
      --g.frames_left;
    }
    std::erase_if(ghosts, [](const Ghost& g) { return g.frames_left <= 0; });
  }

  // Velocity in the moving ego frame of a point fixed in the world (zero without poses): the
  // same differences of ego-frame positions as the relative GroundTruthMotion takes.
  Eigen::Vector2d ego_frame_velocity(std::size_t f, const Eigen::Vector2d& world) const {
    if (poses_.empty()) return Eigen::Vector2d::Zero();
    const std::size_t prev = f > 0 ? f - 1 : f, next = f + 1 < seq_.num_frames() ? f + 1 : f;
    const double dt = seq_.timestamps[next] - seq_.timestamps[prev];
    if (prev == next || !(dt > 0)) return Eigen::Vector2d::Zero();
    return (to_ego(poses_[next], world) - to_ego(poses_[prev], world)) / dt;
  }

  // Height of the ground under the objects of the frame, for boxes placed in empty space.
  void update_ground(std::size_t f) {
    for (const auto& g : seq_.ground_truth[f]) {
      if (g.category <= Category::Cyclist) {
        ground_ = g.box.z - g.box.h / 2;
        return;
      }
    }
  }

  const Sequence& seq_;
  const SensorModel& model_;
  std::uint64_t seed_;
  const std::vector<Eigen::Matrix4d>& poses_;
  GroundTruthMotion motion_;           // over ground (with poses)
  GroundTruthMotion relative_motion_;  // in the moving ego frame
  std::map<std::pair<int, int>, TrackState> tracks_;
  std::map<int, Rng> clutter_;
  std::map<int, std::vector<Ghost>> ghosts_;
  std::vector<const GroundTruthObject*> detected_;  // objects detected in the current frame
  double ground_ = 0;
};

}  // namespace

MissChain miss_chain(double p, double mean_miss_burst) {
  if (p >= 1) return {0.0, 1.0};
  if (p <= 0) return {1.0, 0.0};
  MissChain c;
  c.p_detection_after_miss = 1.0 / std::max(1.0, mean_miss_burst);
  c.p_miss_after_detection = c.p_detection_after_miss * (1 - p) / p;
  if (c.p_miss_after_detection > 1) {
    c.p_miss_after_detection = 1;
    c.p_detection_after_miss = p / (1 - p);
  }
  return c;
}

PerFrame<Detection> simulate_detections(const Sequence& sequence, const SensorModel& model,
                                        std::uint64_t seed,
                                        const std::vector<Eigen::Matrix4d>& ego_poses) {
  // Poses that do not cover every frame cannot place the world; the ego frame is used instead.
  const bool usable = ego_poses.size() == sequence.num_frames();
  return Simulation(sequence, model, seed, usable ? ego_poses : kNoPoses).run();
}

PerFrame<Detection> simulate_detections(const Sequence& sequence, const SensorModel& model,
                                        std::uint64_t seed) {
  return simulate_detections(sequence, model, seed, sequence.ego_poses);
}

SensorModel with_false_positives_per_object(SensorModel model, std::span<const Sequence> scene,
                                            const std::string& source) {
  // The scene's frames and boxes of each class, in one pass.
  std::size_t frames = 0;
  std::map<Category, std::size_t> boxes_of;
  for (const Sequence& s : scene) {
    frames += s.num_frames();
    for (const auto& frame : s.ground_truth)
      for (const GroundTruthObject& g : frame) ++boxes_of[g.category];
  }
  for (Category c : kTrackedCategories) {
    const std::size_t boxes = boxes_of[c];
    if (boxes == 0 || frames == 0) continue;
    FalsePositiveModel& fp = model.for_category(c)->false_positives;
    if (fp.rate == 0) continue;  // no false box to scale
    if (!(fp.objects_per_frame > 0))
      throw InputError(source, "/classes/" + std::string(category_name(c)) + "/false_positives",
                       "objects_per_frame",
                       "false positives per object need the density the model was fitted on "
                       "(fit it with motbench sensor-fit)");
    const double density = double(boxes) / double(frames);
    fp.rate = std::min(1000.0, fp.rate / (fp.objects_per_frame / density));
    fp.objects_per_frame = density;
  }
  return model;
}

}  // namespace motbench::sim
