#include "trackers/similarity/innovation_cache.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>

namespace motbench {

double fold_half_turn(double a) {
  a = wrap_angle(a);
  if (a > std::numbers::pi / 2) a -= std::numbers::pi;
  if (a < -std::numbers::pi / 2) a += std::numbers::pi;
  return a;
}

void InnovationCache::prepare(std::span<const Track* const> tracks,
                              std::span<const Detection> detections, const MotionModel& motion) {
  entries_.resize(tracks.size());
  doppler_entries_.assign(tracks.size(), std::nullopt);
  any_doppler_ = false;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const Innovation inn = motion.innovation(*tracks[t]);
    Entry& e = entries_[t];
    e.predicted = inn.predicted;
    const Eigen::LLT<MeasurementCovariance> llt(inn.S);
    e.s_inverse = llt.solve(MeasurementCovariance::Identity());
    e.log_det = 2 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
    const double a = inn.S(0, 0), b = inn.S(0, 1), c = inn.S(1, 1);
    const double lambda_max = (a + c) / 2 + std::sqrt((a - c) * (a - c) / 4 + b * b);
    e.gate_scale = std::sqrt(lambda_max);
    if (inn.doppler) {
      DopplerEntry& de = doppler_entries_[t].emplace(DopplerEntry{});
      de.predicted = inn.doppler->predicted;
      de.s_inverse_cross = e.s_inverse * inn.doppler->cross;
      // A Schur complement of a covariance with R > 0 added: positive but for rounding.
      de.conditional_variance =
          std::max(inn.doppler->variance - inn.doppler->cross.dot(de.s_inverse_cross), 1e-12);
      de.log_term = std::log(2 * std::numbers::pi * de.conditional_variance);
      any_doppler_ = true;
    }
  }
  measurements_.resize(detections.size());
  dopplers_.resize(detections.size());
  for (std::size_t d = 0; d < detections.size(); ++d) {
    measurements_[d] = motion.measurement(detections[d]);
    dopplers_[d] = motion.doppler(detections[d]);
  }
}

double InnovationCache::box_squared_distance(std::size_t t, std::size_t d) const {
  const Entry& e = entries_[t];
  MeasurementVector y = measurements_[d] - e.predicted;
  y(3) = fold_half_turn(y(3));
  return y.dot(e.s_inverse * y);
}

double InnovationCache::joint_squared_distance(std::size_t t, std::size_t d,
                                               double* log_det) const {
  // The box part through box_squared_distance: one copy of its quadratic form, which the
  // compiler then inlines in the hot path.
  const double d2 = box_squared_distance(t, d);
  const Entry& e = entries_[t];
  if (log_det) *log_det = e.log_det;
  const std::optional<DopplerEntry>& de = doppler_entries_[t];
  if (!de || !dopplers_[d]) return d2;
  MeasurementVector y = measurements_[d] - e.predicted;
  y(3) = fold_half_turn(y(3));
  const double r = *dopplers_[d] - de->predicted - de->s_inverse_cross.dot(y);
  if (log_det) *log_det += de->log_term;
  return d2 + r * r / de->conditional_variance;
}

}  // namespace motbench
