#include "trackers/similarity/innovation_cache.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>

#include "core/filters/spd_inverse.hpp"

namespace motbench {

double fold_half_turn(double a) {
  a = wrap_angle(a);
  if (a > std::numbers::pi / 2) a -= std::numbers::pi;
  if (a < -std::numbers::pi / 2) a += std::numbers::pi;
  return a;
}

namespace {

double largest_xy_eigenvalue(const MeasurementCovariance& m) {
  return eigenvalue(BevForm{m(0, 0), m(0, 1), m(1, 1)}, 1);
}

// The inverse of S's (x, y) block widened by `extra` on its diagonal.
BevForm xy_information(const MeasurementCovariance& m, double extra) {
  const double a = m(0, 0) + extra, b = m(0, 1), c = m(1, 1) + extra;
  const double det = a * c - b * b;
  if (!(det > 0)) return {0, 0, 0};  // no bound rather than a wrong one
  return {c / det, -b / det, a / det};
}

double log_determinant(const Eigen::LLT<MeasurementCovariance>& llt) {
  return 2 * llt.matrixLLT().diagonal().array().log().sum();  // L's diagonal, not copied
}

// s = variance - c^T S^-1 c, the Doppler residual's variance given the box residual: a Schur
// complement of a covariance with R > 0 added, so positive but for rounding.
double conditional_variance(double variance, const MeasurementVector& cross,
                            const MeasurementVector& s_inverse_cross) {
  return std::max(variance - cross.dot(s_inverse_cross), 1e-12);
}

// z - H x of a pair, heading folded; inlined so that the box-only hot path stays one loop.
[[gnu::always_inline]] inline MeasurementVector residual(const MeasurementVector& z,
                                                         const MeasurementVector& predicted) {
  MeasurementVector y = z - predicted;
  y(3) = fold_half_turn(y(3));
  return y;
}

}  // namespace

void InnovationCache::fill_entry(const MeasurementCovariance& S,
                                 const std::optional<DopplerInnovation>& doppler, Entry& e,
                                 std::optional<DopplerEntry>& de) {
  const Eigen::LLT<MeasurementCovariance> llt(S);
  e.s_inverse = inverse_from_cholesky(llt.matrixLLT());
  e.log_det = log_determinant(llt);
  e.gate_scale = std::sqrt(largest_xy_eigenvalue(S));
  e.xy_information = xy_information(S, 0);
  de.reset();
  if (doppler) {
    DopplerEntry& d = de.emplace(DopplerEntry{});
    d.predicted = doppler->predicted;
    d.cross = doppler->cross;
    d.variance = doppler->variance;
    d.s_inverse_cross = e.s_inverse * doppler->cross;
    d.conditional_variance =
        conditional_variance(doppler->variance, doppler->cross, d.s_inverse_cross);
    d.log_term = std::log(2 * std::numbers::pi * d.conditional_variance);
    any_doppler_ = true;
  }
}

void InnovationCache::prepare(std::span<const Track* const> tracks,
                              std::span<const Detection> detections, const MotionModel& motion,
                              const DetectionNoise* noise) {
  entries_.resize(tracks.size());
  doppler_entries_.assign(tracks.size(), std::nullopt);
  any_doppler_ = false;
  per_detection_ = noise != nullptr;
  measurements_.resize(detections.size());
  dopplers_.resize(detections.size());
  for (std::size_t d = 0; d < detections.size(); ++d) {
    measurements_[d] = motion.measurement(detections[d]);
    dopplers_[d] = motion.doppler(detections[d]);
  }
  if (noise) {
    prepare_per_detection(tracks, detections, motion, *noise);
  } else {
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      const Innovation inn = motion.innovation(*tracks[t]);
      entries_[t].predicted = inn.predicted;
      fill_entry(inn.S, inn.doppler, entries_[t], doppler_entries_[t]);
    }
  }
  general_ = any_doppler_ || per_detection_;
}

void InnovationCache::prepare_per_detection(std::span<const Track* const> tracks,
                                            std::span<const Detection> detections,
                                            const MotionModel& motion,
                                            const DetectionNoise& noise) {
  const MeasurementVector r = motion.measurement_variance();
  extra_noise_.resize(detections.size());
  // R_d - R >= (s_min - 1) R, and its (x, y) block's largest eigenvalue is at most `widest`:
  // the bounds that keep the per-track gates valid for every pair.
  double s_min = noise.max_scale, widest = 0;
  for (std::size_t d = 0; d < detections.size(); ++d) {
    extra_noise_[d] = noise.extra(detections[d], r);
    s_min = std::min(s_min, noise.scale(detections[d]));
    widest = std::max(widest, largest_xy_eigenvalue(extra_noise_[d]));
  }
  track_covariances_.resize(tracks.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const Innovation inn = motion.innovation(*tracks[t]);
    track_covariances_[t] = inn.S;
    Entry& e = entries_[t];
    e.predicted = inn.predicted;
    // ln |S| and ln(2π s) of the smallest S any detection can give: lower bounds.
    MeasurementCovariance lowest = inn.S;
    lowest.diagonal() += (s_min - 1) * r;
    fill_entry(lowest, inn.doppler, e, doppler_entries_[t]);
    e.gate_scale = std::sqrt(largest_xy_eigenvalue(inn.S) + widest);
    e.xy_information = xy_information(inn.S, widest);
  }
}

// Flattened: the hot path of every Mahalanobis / A-LL pair without Doppler (GCC otherwise
// leaves Eigen's dot product out of line here, +0.6 % instructions a frame).
[[gnu::flatten]] double InnovationCache::box_squared_distance(std::size_t t, std::size_t d) const {
  const Entry& e = entries_[t];
  const MeasurementVector y = residual(measurements_[d], e.predicted);
  return y.dot(e.s_inverse * y);
}

double InnovationCache::joint_squared_distance(std::size_t t, std::size_t d,
                                               double* log_det) const {
  if (per_detection_) return pair_squared_distance(t, d, log_det);
  const Entry& e = entries_[t];
  if (log_det) *log_det = e.log_det;
  const std::optional<DopplerEntry>& de = doppler_entries_[t];
  if (!de || !dopplers_[d]) return box_squared_distance(t, d);
  // The box residual once for both terms.
  const MeasurementVector y = residual(measurements_[d], e.predicted);
  const double r = *dopplers_[d] - de->predicted - de->s_inverse_cross.dot(y);
  if (log_det) *log_det += de->log_term;
  return y.dot(e.s_inverse * y) + r * r / de->conditional_variance;
}

double InnovationCache::pair_squared_distance(std::size_t t, std::size_t d, double* log_det) const {
  const MeasurementVector y = residual(measurements_[d], entries_[t].predicted);
  const Eigen::LLT<MeasurementCovariance> llt(track_covariances_[t] + extra_noise_[d]);
  double d2 = y.dot(llt.solve(y));
  if (log_det) *log_det = log_determinant(llt);
  const std::optional<DopplerEntry>& de = doppler_entries_[t];
  if (!de || !dopplers_[d]) return d2;
  const MeasurementVector s_inverse_cross = llt.solve(de->cross);
  const double s = conditional_variance(de->variance, de->cross, s_inverse_cross);
  const double r = *dopplers_[d] - de->predicted - s_inverse_cross.dot(y);
  if (log_det) *log_det += std::log(2 * std::numbers::pi * s);
  return d2 + r * r / s;
}

}  // namespace motbench
