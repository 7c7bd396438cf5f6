#include "core/sim/sensor_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <utility>

#include "core/io/input_error.hpp"
#include "core/sim/ground_truth_motion.hpp"
#include "core/sim/random.hpp"
#include "core/sim/sample_statistics.hpp"
#include "core/sim/sensor_simulation.hpp"

namespace motbench::sim {

namespace {

constexpr double kPi = std::numbers::pi;
// Tracks with fewer labelled frames say little about their own recall.
constexpr std::size_t kMinTrackFrames = 10;
// The detectability spread is fitted from at least this many such tracks, when their recalls
// vary by more than this factor times what the miss chain alone gives.
constexpr std::size_t kMinTracks = 5;
constexpr double kDetectabilityOn = 1.2;

bool tracked(Category c) {
  return c == Category::Car || c == Category::Pedestrian || c == Category::Cyclist;
}

double bev_distance(const Box& a, const Box& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// Greedy one-to-one matching of a frame's detections and objects of each tracked class, nearest
// pairs first, within `gate`. gt_to_det / det_to_gt hold the partner's index or -1. Pairs of
// different classes share no object or detection, so sorting them together matches each class
// as alone.
void match_frame(const std::vector<GroundTruthObject>& gts, const std::vector<Detection>& dets,
                 double gate, std::vector<int>& gt_to_det, std::vector<int>& det_to_gt) {
  gt_to_det.assign(gts.size(), -1);
  det_to_gt.assign(dets.size(), -1);
  std::vector<std::tuple<double, int, int>> pairs;
  for (std::size_t i = 0; i < gts.size(); ++i) {
    if (!tracked(gts[i].category)) continue;
    for (std::size_t j = 0; j < dets.size(); ++j) {
      if (dets[j].category != gts[i].category) continue;
      // hypot >= max(|dx|, |dy|) (both representable, hypot faithfully rounded): the cheap test
      // drops only pairs the gate drops, so the matches are the same, to the bit.
      if (std::abs(gts[i].box.x - dets[j].box.x) > gate ||
          std::abs(gts[i].box.y - dets[j].box.y) > gate)
        continue;
      const double d = bev_distance(gts[i].box, dets[j].box);
      if (d <= gate) pairs.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d, i, j] : pairs) {
    if (gt_to_det[i] >= 0 || det_to_gt[j] >= 0) continue;
    gt_to_det[i] = j;
    det_to_gt[j] = i;
  }
}

struct TrackHistory {
  std::size_t last_frame = 0;
  bool detected = false;
  bool ever_detected = false;
  std::size_t run = 0;  // current run of misses
  std::size_t frames = 0, hits = 0;
  double score_sum = 0;               // of the hits' scores
  std::array<double, 2> error{0, 0};  // centre error (x, y) of the last hit
};

// A false detection near an object: its position and the object's (world when poses exist).
struct NearFalse {
  Eigen::Vector2d position, object;
  std::pair<Category, int> host;  // the nearest object's class and track id
};

// Everything measured on one class, from which both the statistics and the fit follow.
struct Samples {
  ClassDetectionStatistics stats;
  std::vector<std::pair<double, bool>> range_detected;
  std::vector<double> track_recalls;  // of tracks with at least kMinTrackFrames labelled frames
  // (recall, mean score) of those of them with two hits or more
  std::vector<std::pair<double, double>> track_recall_scores;
  std::vector<double> errors, error_steps;  // centre errors (x, y), and from one hit to the next
  std::size_t misses_followed = 0,
              misses_ended = 0;  // miss frames with a next frame; detected then
  std::size_t burst_frames = 0, bursts = 0;
  std::array<std::vector<double>, 3> position_error, size_error;
  std::vector<double> yaw_error;  // folded into [-pi/2, pi/2)
  std::size_t yaw_flips = 0;
  std::vector<double> true_scores, false_scores;
  std::vector<std::pair<double, double>> true_range_scores;  // (range, score) of the hits
  // Positions of the false detections per frame (world when poses exist), sequences apart.
  std::vector<std::vector<Eigen::Vector2d>> false_positions;
  // The near false detections of each frame (sequences apart) with their nearest object.
  std::vector<std::vector<NearFalse>> false_near_frames;
  std::vector<double> false_near;   // distance of near false detections to the nearest object
  std::size_t false_near_seen = 0;  // of them, beside a detected object
  std::array<double, 3> false_size_sum{0, 0, 0};
  double max_range = 0, max_azimuth = 0;  // degrees
  // Matched detections with radar points: the error of their mean radial velocity against the
  // ground truth's, their point counts and mean RCS; and those whose box holds no point.
  std::vector<double> doppler_error, radar_points, radar_rcs;
  std::size_t radar_empty = 0;
  // False detections from a radar: their compensated radial velocities and point counts, and
  // those whose box holds no point.
  std::vector<double> false_radial, false_points;
  std::size_t false_radar_empty = 0;
};

class Collector {
 public:
  explicit Collector(const SensorFitOptions& o) : o_(o) {}

  void add(const Sequence& seq, const PerFrame<Detection>& dets) {
    const bool posed = seq.ego_poses.size() == seq.num_frames();
    const GroundTruthMotion over_ground(seq, posed ? std::span<const Eigen::Matrix4d>(seq.ego_poses)
                                                   : std::span<const Eigen::Matrix4d>());
    const GroundTruthMotion relative(seq, {});
    // Each frame's matches, every class at once; the classes' passes below read them (a false
    // box's object is detected when it has a partner).
    std::vector<std::vector<int>> gt_to_det(seq.num_frames()), det_to_gt(seq.num_frames());
    for (std::size_t f = 0; f < seq.num_frames(); ++f)
      match_frame(seq.ground_truth[f], dets[f], o_.match_distance, gt_to_det[f], det_to_gt[f]);
    for (Category c : kTrackedCategories) {
      Samples& s = samples(c);
      std::map<int, TrackHistory> history;
      s.false_positions.emplace_back();  // no continuation across sequences
      s.false_near_frames.emplace_back();
      for (std::size_t f = 0; f < seq.num_frames(); ++f) {
        const auto& gts = seq.ground_truth[f];
        const auto& ds = dets[f];
        const std::vector<int>& matched = gt_to_det[f];
        ++s.stats.frames;
        for (std::size_t i = 0; i < gts.size(); ++i) {
          if (gts[i].category != c) continue;
          const bool hit = matched[i] >= 0;
          add_object(s, history, f, gts[i], hit ? &ds[matched[i]] : nullptr);
          if (hit) {
            add_match(s, gts[i], ds[matched[i]]);
            add_radar(s, ds[matched[i]], over_ground.velocity(f, gts[i]),
                      relative.velocity(f, gts[i]));
          }
        }
        auto& current_false = s.false_positions.emplace_back();
        auto& current_near = s.false_near_frames.emplace_back();
        for (std::size_t j = 0; j < ds.size(); ++j) {
          if (ds[j].category != c) continue;
          note_extent(s, ds[j].box);
          if (det_to_gt[f][j] >= 0) continue;
          const Eigen::Vector2d p = over_ground.world(f, ds[j].box.x, ds[j].box.y);
          if (const GroundTruthObject* host = add_false(s, gts, gt_to_det[f], ds[j]))
            current_near.push_back({p,
                                    over_ground.world(f, host->box.x, host->box.y),
                                    {host->category, host->track_id}});
          current_false.push_back(p);
        }
      }
      for (const auto& [id, h] : history) {
        if (h.frames < kMinTrackFrames) continue;
        const double recall = double(h.hits) / double(h.frames);
        s.track_recalls.push_back(recall);
        if (h.hits >= 2) s.track_recall_scores.emplace_back(recall, h.score_sum / double(h.hits));
      }
    }
  }

  Samples& samples(Category c) {
    return c == Category::Car ? car_ : c == Category::Pedestrian ? pedestrian_ : cyclist_;
  }

 private:
  static void note_extent(Samples& s, const Box& b) {
    s.max_range = std::max(s.max_range, std::hypot(b.x, b.y));
    s.max_azimuth = std::max(s.max_azimuth, std::abs(std::atan2(b.y, b.x)) * 180.0 / kPi);
  }

  void add_object(Samples& s, std::map<int, TrackHistory>& history, std::size_t f,
                  const GroundTruthObject& g, const Detection* d) {
    const bool hit = d != nullptr;
    ++s.stats.ground_truth;
    s.stats.matched += hit;
    s.range_detected.emplace_back(std::hypot(g.box.x, g.box.y), hit);
    note_extent(s, g.box);
    auto [it, fresh] = history.try_emplace(g.track_id);
    TrackHistory& h = it->second;
    const bool continues = !fresh && f > 0 && h.last_frame == f - 1;
    if (continues && !h.detected) {
      ++s.misses_followed;
      s.misses_ended += hit;
    }
    ++h.frames;
    h.hits += hit;
    if (hit) {
      h.score_sum += d->score;
      const std::array<double, 2> e{d->box.x - g.box.x, d->box.y - g.box.y};
      s.errors.insert(s.errors.end(), e.begin(), e.end());
      if (continues && h.detected) {
        s.error_steps.push_back(e[0] - h.error[0]);
        s.error_steps.push_back(e[1] - h.error[1]);
      }
      h.error = e;
    }
    if (!continues) h.run = 0;  // a gap in the labels ends any burst unobserved
    if (hit) {
      if (h.ever_detected && h.run > 0) {
        ++s.bursts;
        s.burst_frames += h.run;
      }
      h.run = 0;
      h.ever_detected = true;
    } else if (h.ever_detected) {
      ++h.run;
    }
    h.detected = hit;
    h.last_frame = f;
  }

  static void add_match(Samples& s, const GroundTruthObject& g, const Detection& d) {
    const double dp[3] = {d.box.x - g.box.x, d.box.y - g.box.y, d.box.z - g.box.z};
    const double ds[3] = {d.box.l - g.box.l, d.box.w - g.box.w, d.box.h - g.box.h};
    for (int a = 0; a < 3; ++a) {
      s.position_error[a].push_back(dp[a]);
      s.size_error[a].push_back(ds[a]);
    }
    const double dyaw = wrap_angle(d.box.yaw - g.box.yaw);
    const bool flipped = std::abs(dyaw) > kPi / 2;
    s.yaw_flips += flipped;
    s.yaw_error.push_back(flipped ? wrap_angle(dyaw + kPi) : dyaw);
    s.true_scores.push_back(d.score);
    s.true_range_scores.emplace_back(std::hypot(g.box.x, g.box.y), d.score);
  }

  // The relative radial velocity against the ground truth's in the moving frame when the radar
  // gives it (it needs no poses); else the compensated one against the velocity over ground.
  static void add_radar(Samples& s, const Detection& d, const Eigen::Vector2d& over_ground,
                        const Eigen::Vector2d& relative) {
    if (!d.radar) return;
    if (d.radar->num_points < 1) {
      ++s.radar_empty;
      return;
    }
    const RadarSummary& r = *d.radar;
    s.doppler_error.push_back(
        r.mean_relative_radial_velocity
            ? *r.mean_relative_radial_velocity - radial_velocity(relative, d.box.x, d.box.y)
            : r.mean_radial_velocity - radial_velocity(over_ground, d.box.x, d.box.y));
    s.radar_points.push_back(r.num_points);
    s.radar_rcs.push_back(r.mean_rcs);
  }

  // Counts a false detection; returns the object it lies near, if any.
  const GroundTruthObject* add_false(Samples& s, const std::vector<GroundTruthObject>& gts,
                                     const std::vector<int>& gt_to_det, const Detection& d) {
    ++s.stats.false_positives;
    s.false_scores.push_back(d.score);
    if (d.radar && d.radar->num_points < 1) {
      ++s.false_radar_empty;
    } else if (d.radar) {
      s.false_radial.push_back(d.radar->mean_radial_velocity);
      s.false_points.push_back(d.radar->num_points);
    }
    s.false_size_sum[0] += d.box.l, s.false_size_sum[1] += d.box.w, s.false_size_sum[2] += d.box.h;
    double nearest = INFINITY;
    std::size_t at = 0;
    for (std::size_t i = 0; i < gts.size(); ++i) {
      const double x = tracked(gts[i].category) ? bev_distance(gts[i].box, d.box) : INFINITY;
      if (x < nearest) nearest = x, at = i;
    }
    if (!(nearest <= o_.near_object_distance)) return nullptr;
    s.false_near.push_back(nearest);
    s.false_near_seen += gt_to_det[at] >= 0;
    return &gts[at];
  }

  const SensorFitOptions& o_;
  Samples car_, pedestrian_, cyclist_;
};

Collector collect(std::span<const Sequence> sequences, const std::string& source,
                  const SensorFitOptions& o) {
  Collector c(o);
  for (const Sequence& seq : sequences) {
    const auto it = seq.detections.find(source);
    if (it == seq.detections.end())
      throw InputError(
          seq.name, "", "detections",
          fmt::format("sequence {} has no detections from source '{}'", seq.name, source));
    c.add(seq, it->second);
  }
  return c;
}

// Spread of the bulk of the errors: 1.4826 x the median absolute deviation, which equals the
// standard deviation for normal errors. Not the sample deviation: a few per cent of the gated
// matches are another object or a false box that fell inside the gate of a missed object, and
// their errors (a yaw anywhere in [-pi/2, pi/2), a size of another object) would dominate it.
double robust_sigma(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double median = upper_median(v);
  std::vector<double> d(v);
  for (double& x : d) x = std::abs(x - median);
  return 1.4826 * upper_median(std::move(d));
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * double(v.size() - 1) + 0.5)];
}

double normal_pdf(double x) {
  return std::exp(-0.5 * x * x) / std::sqrt(2 * kPi);
}

// The normal distribution that, cut to [lo, hi], has the sample's mean and spread (moment
// matching by fixed-point iteration): scores cut at a threshold are not normal themselves.
ScoreDistribution fit_score(const std::vector<double>& scores) {
  if (scores.empty()) return {};
  const auto [lo_it, hi_it] = std::minmax_element(scores.begin(), scores.end());
  ScoreDistribution s{mean(scores), sample_standard_deviation(scores), *lo_it, *hi_it};
  const double width = s.max - s.min;
  if (!(width > 0) || !(s.sigma > 0)) return {s.mean, 0.0, s.min, s.max};
  const double target_mean = s.mean, target_sd = s.sigma;
  double mu = target_mean, sigma = target_sd;
  for (int iter = 0; iter < 200; ++iter) {
    const double a = (s.min - mu) / sigma, b = (s.max - mu) / sigma;
    const double z = normal_cdf(b) - normal_cdf(a);
    if (!(z > 1e-12)) break;
    const double r = (normal_pdf(a) - normal_pdf(b)) / z;
    const double m = mu + sigma * r;
    const double var = sigma * sigma * (1 + (a * normal_pdf(a) - b * normal_pdf(b)) / z - r * r);
    if (!(var > 0)) break;
    mu = std::clamp(mu + (target_mean - m), s.min - 5 * width, s.max + 5 * width);
    sigma = std::clamp(sigma * target_sd / std::sqrt(var), 1e-6, 10 * width);
  }
  s.mean = mu, s.sigma = sigma;
  return s;
}

// (mean range, recall) per range bin, sparse bins merged into the previous one.
std::vector<std::pair<double, double>> fit_detection_probability(const Samples& s,
                                                                 const SensorFitOptions& o) {
  struct Bin {
    std::size_t n = 0, hits = 0;
    double range_sum = 0;
  };
  std::map<long, Bin> bins;
  for (const auto& [range, hit] : s.range_detected) {
    Bin& b = bins[static_cast<long>(std::floor(range / o.range_bin))];
    ++b.n, b.hits += hit, b.range_sum += range;
  }
  std::vector<Bin> merged;
  Bin open;
  for (const auto& [index, b] : bins) {
    open.n += b.n, open.hits += b.hits, open.range_sum += b.range_sum;
    if (open.n >= o.min_objects_per_bin) merged.push_back(std::exchange(open, Bin{}));
  }
  if (open.n > 0) {
    if (merged.empty())
      merged.push_back(open);
    else
      merged.back().n += open.n, merged.back().hits += open.hits,
          merged.back().range_sum += open.range_sum;
  }
  std::vector<std::pair<double, double>> table;
  for (const Bin& b : merged)
    table.emplace_back(b.range_sum / double(b.n), double(b.hits) / double(b.n));
  if (table.empty()) table.emplace_back(0.0, 0.0);  // never saw the class: nothing to detect
  return table;
}

// Share of false detections with one of the previous frame within `gate`.
double continued_share(const Samples& s, double gate) {
  std::size_t continued = 0, total = 0;
  for (std::size_t f = 1; f < s.false_positions.size(); ++f) {
    const auto& before = s.false_positions[f - 1];
    for (const Eigen::Vector2d& p : s.false_positions[f]) {
      ++total;
      continued += std::any_of(before.begin(), before.end(),
                               [&](const Eigen::Vector2d& q) { return (q - p).norm() <= gate; });
    }
  }
  return total ? double(continued) / double(total) : 0.0;
}

// Share of the near false boxes that move with their object: over the near false boxes that
// continue one from the previous frame (same nearest object, within `gate`), the least-squares
// slope b of the change of their offset from the object against the object's own move is 0
// for a box that follows the object and -1 for one that stands still; the share is 1 + b in
// [0, 1]. Zero unless the objects' squared moves add up to 4 m^2: the slope's standard error,
// about (0.3 m of noise) / sqrt(that sum), would exceed 0.15.
double follow_fraction(const Samples& s, double gate) {
  double along = 0, moved = 0;
  for (std::size_t f = 1; f < s.false_near_frames.size(); ++f)
    for (const NearFalse& b : s.false_near_frames[f]) {
      const NearFalse* from = nullptr;
      double best = gate;
      for (const NearFalse& a : s.false_near_frames[f - 1]) {
        if (a.host != b.host) continue;
        const Eigen::Vector2d step = b.object - a.object;
        // Continued as a box that stands still or as one that follows, whichever is nearer.
        const double d =
            std::min((b.position - a.position).norm(), (b.position - a.position - step).norm());
        if (d <= best) best = d, from = &a;
      }
      if (!from) continue;
      const Eigen::Vector2d step = b.object - from->object;
      along += ((b.position - b.object) - (from->position - from->object)).dot(step);
      moved += step.squaredNorm();
    }
  constexpr double kMinMoved = 4.0;  // m^2
  if (moved < kMinMoved) return 0.0;
  return std::clamp(1.0 + along / moved, 0.0, 1.0);
}

double pearson_correlation(const std::vector<std::pair<double, double>>& xy) {
  double mx = 0, my = 0;
  for (const auto& [x, y] : xy) mx += x, my += y;
  mx /= double(xy.size()), my /= double(xy.size());
  double sxy = 0, sxx = 0, syy = 0;
  for (const auto& [x, y] : xy) {
    sxy += (x - mx) * (y - my);
    sxx += (x - mx) * (x - mx);
    syy += (y - my) * (y - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

// A persisting false box jitters like a true one: the gate covers 3 sigma of the
// frame-to-frame difference of two noisy positions.
double persistence_gate(const Samples& s, const SensorFitOptions& o) {
  const double sigma =
      std::max(robust_sigma(s.position_error[0]), robust_sigma(s.position_error[1]));
  return std::max(o.persistence_distance, 3 * std::sqrt(2.0) * sigma);
}

ClassDetectionStatistics finish(const Samples& s, const SensorFitOptions& o) {
  ClassDetectionStatistics st = s.stats;
  st.near_false_follow_share = follow_fraction(s, persistence_gate(s, o));
  st.mean_miss_burst = s.bursts ? double(s.burst_frames) / double(s.bursts) : 0.0;
  st.mean_true_score = mean(s.true_scores);
  st.mean_false_score = mean(s.false_scores);
  st.near_false_detected_share =
      s.false_near.empty() ? 0.0 : double(s.false_near_seen) / double(s.false_near.size());
  st.tracks = s.track_recalls.size();
  if (!s.track_recalls.empty()) {
    const double m = mean(s.track_recalls);
    double ss = 0;
    for (double r : s.track_recalls) ss += (r - m) * (r - m);
    st.track_recall_variance = ss / double(s.track_recalls.size());
  }
  if (s.track_recall_scores.size() >= kMinTracks)
    st.recall_score_correlation = pearson_correlation(s.track_recall_scores);
  const double se = robust_sigma(s.errors), sd = robust_sigma(s.error_steps);
  if (se > 0 && s.error_steps.size() >= 4)
    st.position_error_correlation = 1 - sd * sd / (2 * se * se);
  return st;
}

DetectionStatistics statistics_of(Collector& c, const SensorFitOptions& o) {
  return {finish(c.samples(Category::Car), o), finish(c.samples(Category::Pedestrian), o),
          finish(c.samples(Category::Cyclist), o)};
}

// The scores at probabilities 0, 0.05, ..., 1 (empty for fewer than two scores).
std::vector<double> score_quantiles(std::vector<double> scores) {
  if (scores.size() < 2) return {};
  std::sort(scores.begin(), scores.end());
  constexpr int kSteps = 20;
  std::vector<double> q;
  for (int k = 0; k <= kSteps; ++k) q.push_back(quantile_at(scores, double(k) / kSteps));
  return q;
}

// The true scores' quantiles in up to four range bins of equal counts (at least 30 scores a bin;
// none below 60): SMURF's true scores fall with range (Pearson -0.55 for pedestrians), its false
// ones do not (+0.12), and a tracker's birth and report thresholds key on the scores.
std::vector<ScoreDistribution::RangeBin> scores_by_range(
    std::vector<std::pair<double, double>> range_scores) {
  constexpr std::size_t kMinPerBin = 30, kMaxBins = 4;
  const std::size_t bins = std::min(kMaxBins, range_scores.size() / kMinPerBin);
  if (bins < 2) return {};
  std::sort(range_scores.begin(), range_scores.end());
  std::vector<ScoreDistribution::RangeBin> out;
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t begin = b * range_scores.size() / bins,
                      end = (b + 1) * range_scores.size() / bins;
    std::vector<double> scores;
    for (std::size_t i = begin; i < end; ++i) scores.push_back(range_scores[i].second);
    const double edge = end < range_scores.size()
                            ? (range_scores[end - 1].first + range_scores[end].first) / 2
                            : range_scores[end - 1].first;
    out.push_back({edge, score_quantiles(std::move(scores))});
  }
  // Equal ranges at a boundary would give a bin no larger than the previous one.
  for (std::size_t b = 1; b < out.size(); ++b)
    out[b].max_range = std::max(out[b].max_range, std::nextafter(out[b - 1].max_range, INFINITY));
  return out;
}

// Doppler from the matched detections that hold radar points: the spread of the bulk of their
// radial-velocity errors (robust, as the box errors: a few matches are another object), their
// mean point count and the median and spread of their mean RCS; the share of matches whose box
// holds no point; the false boxes' own reflections. None below kMinRadarSamples.
constexpr std::size_t kMinRadarSamples = 10;

// Reflections in false boxes (none below kMinRadarSamples boxes with points). A box is static
// when its compensated radial velocity is within kStaticRadialSpeed of zero: on SMURF's clips
// 0008 + 0018 it is within 0.02 m/s for three quarters of the pedestrian and car false boxes
// with points, while a walking pedestrian's radial speed is near 1 m/s. The static ones'
// spread is robust (as the true errors'); the moving ones' is their root mean square about
// zero, a broad population.
std::optional<FalseDopplerModel> fit_false_doppler(const Samples& s) {
  if (s.false_radial.size() < kMinRadarSamples) return std::nullopt;
  FalseDopplerModel f;
  const std::size_t n = s.false_radial.size();
  f.empty_fraction = double(s.false_radar_empty) / double(s.false_radar_empty + n);
  f.mean_points = std::max(1.0, mean(s.false_points));
  std::vector<double> still, moving;
  for (double v : s.false_radial) (std::abs(v) <= kStaticRadialSpeed ? still : moving).push_back(v);
  f.static_sigma = robust_sigma(still);
  f.moving_fraction = double(moving.size()) / double(n);
  double squares = 0;
  for (double v : moving) squares += v * v;
  f.moving_sigma = moving.empty() ? 0.0 : std::sqrt(squares / double(moving.size()));
  return f;
}

std::optional<DopplerModel> fit_doppler(const Samples& s) {
  if (s.doppler_error.size() < kMinRadarSamples) return std::nullopt;
  DopplerModel m;
  m.sigma = std::max(1e-3, robust_sigma(s.doppler_error));
  m.mean_points = std::max(1.0, mean(s.radar_points));
  m.mean_rcs = quantile(s.radar_rcs, 0.5);
  m.rcs_sigma = robust_sigma(s.radar_rcs);
  m.empty_fraction = double(s.radar_empty) / double(s.radar_empty + s.doppler_error.size());
  m.false_boxes = fit_false_doppler(s);
  return m;
}

ClassSensorModel fit_class(const Samples& s, const SensorFitOptions& o) {
  ClassSensorModel c;
  c.detection_probability = fit_detection_probability(s, o);
  // Maximum-likelihood estimate of the chain: P(missed -> detected) = ended / followed.
  if (s.misses_followed > 0)
    c.mean_miss_burst =
        std::max(1.0, double(s.misses_followed) / double(std::max<std::size_t>(1, s.misses_ended)));
  for (int a = 0; a < 3; ++a) {
    c.position_sigma[a] = robust_sigma(s.position_error[a]);
    c.size_sigma[a] = robust_sigma(s.size_error[a]);
  }
  if (!s.yaw_error.empty()) {
    c.yaw_sigma = robust_sigma(s.yaw_error);
    c.yaw_flip_probability = double(s.yaw_flips) / double(s.yaw_error.size());
  }
  c.doppler = fit_doppler(s);
  c.true_score = fit_score(s.true_scores);
  c.false_score = fit_score(s.false_scores);
  // The measured score distributions themselves: on SMURF the cut normal with the measured mean
  // and spread puts a third more of the false boxes above 0.2 than there are.
  c.true_score.quantiles = score_quantiles(s.true_scores);
  c.true_score.by_range = scores_by_range(s.true_range_scores);
  c.false_score.quantiles = score_quantiles(s.false_scores);
  // Starting value of the centre errors' correlation; calibrate_rates moves it (and the
  // detectability spread and the share of false boxes beside detected objects) until the
  // simulation re-measures what was measured.
  const ClassDetectionStatistics measured = finish(s, o);
  c.position_error_correlation = std::clamp(measured.position_error_correlation, 0.0, 0.99);
  c.score_detectability_correlation = std::clamp(measured.recall_score_correlation, 0.0, 0.99);
  FalsePositiveModel& fp = c.false_positives;
  const std::size_t n_false = s.stats.false_positives;
  fp.rate = s.stats.frames ? double(n_false) / double(s.stats.frames) : 0.0;
  if (s.stats.frames) fp.objects_per_frame = double(s.stats.ground_truth) / double(s.stats.frames);
  if (n_false > 0) {
    const double continued = continued_share(s, persistence_gate(s, o));
    fp.mean_lifetime = std::min(1000.0, 1.0 / std::max(1e-3, 1.0 - continued));
    fp.near_object_fraction = double(s.false_near.size()) / double(n_false);
    if (!s.false_near.empty())
      fp.near_object_distance = {quantile(s.false_near, 0.05), quantile(s.false_near, 0.95)};
    for (int a = 0; a < 3; ++a)
      fp.box_size[a] = std::max(0.05, s.false_size_sum[a] / double(n_false));
    if (!s.false_near.empty())
      fp.near_detected_fraction = double(s.false_near_seen) / double(s.false_near.size());
    fp.near_follow_fraction = measured.near_false_follow_share;
  }
  return c;
}

// The 2 m gate biases the measurement itself: a false box that falls within the gate of a missed
// object counts as a hit and not as a false positive. A model that copies the measured recall
// and false-positive rate would therefore re-measure with a higher recall and fewer false
// positives. A few rounds of simulate-and-rescale on the same ground truth remove that bias.
// Each round's measurement is noisy (a class of a few tracks with long miss bursts varies by
// about 0.2 in recall from one simulation to the next), so round k applies its ratio to the
// power 1 / (k + 1): the first removes the bias, the later ones average their noise out
// (a Robbins-Monro step) instead of handing the last round's noise to the model.
void calibrate_rates(SensorFit& fit, std::span<const Sequence> sequences,
                     const SensorFitOptions& options) {
  // Each round pools simulations of at least 60,000 frames: one simulation of a few hundred
  // frames varies by ten per cent and more (misses come in bursts, clutter persists), and the
  // last round's noise stays in the model.
  constexpr int kRounds = 6;
  constexpr double kFramesPerRound = 120000;
  constexpr std::uint64_t kCalibrationSeed = 0x5E11F17;
  std::size_t frames = 0;
  for (const Sequence& s : sequences) frames += s.num_frames();
  const auto replicas = static_cast<std::size_t>(
      std::max(4.0, std::ceil(kFramesPerRound / double(std::max<std::size_t>(frames, 1)))));
  for (int round = 0; round < kRounds; ++round) {
    const DetectionStatistics again = measure_simulated(
        sequences, fit.model, mix_seed(kCalibrationSeed, static_cast<std::uint64_t>(round)),
        options, replicas);
    for (Category c : kTrackedCategories) {
      const ClassDetectionStatistics& want = fit.measured.for_category(c);
      const ClassDetectionStatistics& got = again.for_category(c);
      ClassSensorModel& m = *fit.model.for_category(c);
      const double step = 1.0 / (round + 1);
      if (want.recall() > 0 && got.recall() > 0) {
        const double ratio = std::pow(want.recall() / got.recall(), step);
        for (auto& [range, p] : m.detection_probability) p = std::clamp(p * ratio, 0.0, 1.0);
      }
      // Detectability: switched on when the first round (without it) leaves the tracks' recalls
      // less spread than measured by more than a fifth, then scaled by the ratio of the
      // variances squared (the variance grows ever more slowly with sigma).
      if (round == 0 && want.tracks >= kMinTracks &&
          want.track_recall_variance > kDetectabilityOn * got.track_recall_variance)
        m.detectability_sigma = 1.0;
      else if (m.detectability_sigma > 0 && want.track_recall_variance > 0 &&
               got.track_recall_variance > 0)
        m.detectability_sigma = std::clamp(
            m.detectability_sigma *
                std::pow(want.track_recall_variance / got.track_recall_variance, 2 * step),
            0.01, 5.0);
      const auto move = [&](double& x, double target, double now, double lo, double hi) {
        if (x > 0) x = std::clamp(x + step * (target - now), lo, hi);
      };
      move(m.position_error_correlation, want.position_error_correlation,
           got.position_error_correlation, 0.0, 0.99);
      move(m.false_positives.near_follow_fraction, want.near_false_follow_share,
           got.near_false_follow_share, 0.0, 1.0);
      move(m.score_detectability_correlation, want.recall_score_correlation,
           got.recall_score_correlation, 0.0, 0.99);
      move(m.false_positives.near_detected_fraction, want.near_false_detected_share,
           got.near_false_detected_share, 0.0, 1.0);
      if (want.false_positives_per_frame() > 0 && got.false_positives_per_frame() > 0)
        m.false_positives.rate = std::min(
            1000.0,
            m.false_positives.rate *
                std::pow(want.false_positives_per_frame() / got.false_positives_per_frame(), step));
    }
  }
}

}  // namespace

const ClassDetectionStatistics& DetectionStatistics::for_category(Category c) const {
  return c == Category::Car ? car : c == Category::Pedestrian ? pedestrian : cyclist;
}

DetectionStatistics measure_detections(std::span<const Sequence> sequences,
                                       const std::string& source, const SensorFitOptions& options) {
  Collector c = collect(sequences, source, options);
  return statistics_of(c, options);
}

SensorFit fit_sensor_model(std::span<const Sequence> sequences, const std::string& source,
                           const std::string& name, const SensorFitOptions& options) {
  Collector c = collect(sequences, source, options);
  SensorFit fit;
  fit.model.name = name;
  fit.model.description =
      fmt::format("fitted to detection source '{}' on {} sequence(s)", source, sequences.size());
  double range = 0, azimuth = 0;
  for (Category cat : kTrackedCategories) {
    const Samples& s = c.samples(cat);
    *fit.model.for_category(cat) = fit_class(s, options);
    range = std::max(range, s.max_range);
    azimuth = std::max(azimuth, s.max_azimuth);
  }
  fit.model.max_range = std::max(1.0, std::ceil(range));
  fit.model.half_field_of_view = std::clamp(std::ceil(azimuth), 1.0, 180.0);
  fit.measured = statistics_of(c, options);
  calibrate_rates(fit, sequences, options);
  return fit;
}

DetectionStatistics measure_simulated(std::span<const Sequence> sequences, const SensorModel& model,
                                      std::uint64_t seed, const SensorFitOptions& options,
                                      std::size_t replicas) {
  // Each replica's detections are measured against the sequence itself as they are drawn: no
  // copy of its ground truth per replica, no replica kept.
  Collector c(options);
  for (std::size_t r = 0; r < replicas; ++r)
    for (std::size_t i = 0; i < sequences.size(); ++i)
      c.add(sequences[i],
            simulate_detections(sequences[i], model, mix_seed(seed, r * sequences.size() + i)));
  return statistics_of(c, options);
}

}  // namespace motbench::sim
