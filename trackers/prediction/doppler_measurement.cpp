#include "trackers/prediction/doppler_measurement.hpp"

#include <cmath>
#include <limits>

namespace motbench {

std::optional<double> DopplerMeasurement::of(const Detection& d) const {
  if (!d.radar || d.radar->num_points < s_.min_points) return std::nullopt;
  if (s_.velocity == DopplerSettings::Velocity::Relative)
    return d.radar->mean_relative_radial_velocity;
  return d.radar->mean_radial_velocity;
}

std::optional<DopplerMeasurement::Linearisation> DopplerMeasurement::linearise(
    const Track& track) const {
  const StateVector& x = track.x;
  const double c = velocity_unit_;
  const double px = x(layout_.px), py = x(layout_.py);
  const double vx = c * x(layout_.vx), vy = c * x(layout_.vy);  // m/s
  const double r = std::sqrt(px * px + py * py);                // no overflow at tracking ranges
  if (!(r > 0)) return std::nullopt;  // at the sensor no line of sight is defined
  Linearisation l;
  const double ux = px / r, uy = py / r;
  l.h = ux * vx + uy * vy;
  // ∂h/∂p = (v − h u) / r, ∂h/∂v_state = c u.
  const double J[4] = {(vx - l.h * ux) / r, (vy - l.h * uy) / r, c * ux, c * uy};
  const int idx[4] = {layout_.px, layout_.py, layout_.vx, layout_.vy};
  // h' has four non-zero entries: P h'ᵀ is four columns of P, h' P h'ᵀ four entries of it.
  l.pht.setZero();
  for (int k = 0; k < 4; ++k) l.pht += J[k] * track.P.col(idx[k]);
  double hph = 0;
  for (int k = 0; k < 4; ++k) hph += J[k] * l.pht(idx[k]);
  l.variance = s_.variance + hph;
  return l;
}

void DopplerMeasurement::update(Track& track, const Detection& detection) const {
  const std::optional<double> vr = of(detection);
  if (!vr) return;
  const auto l = linearise(track);
  if (!l) return;
  track.x += l->pht * ((*vr - l->h) / l->variance);
  // A scalar measurement with the optimal gain K = P h'ᵀ / s: the Joseph form reduces to the
  // symmetric rank-one P − (P h'ᵀ)(P h'ᵀ)ᵀ / s, which touches only the entries Doppler links —
  // the rows and columns where P h'ᵀ is not zero (the (x, y, vx, vy) block of a CV filter).
  int rows[kMaxStateDim], n = 0;
  for (int i = 0; i < kMaxStateDim; ++i)
    if (l->pht(i) != 0) rows[n++] = i;
  double scaled[kMaxStateDim];
  for (int b = 0; b < n; ++b) scaled[b] = l->pht(rows[b]) / l->variance;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) track.P(rows[a], rows[b]) -= l->pht(rows[a]) * scaled[b];
}

void DopplerMeasurement::init_velocity(Track& track, const Detection& detection) const {
  const std::optional<double> vr = of(detection);
  if (!s_.birth || !vr) return;
  const double px = track.x(layout_.px), py = track.x(layout_.py);
  const double r = std::sqrt(px * px + py * py);  // no overflow at tracking ranges
  if (!(r > 0)) return;
  const Eigen::Vector2d u(px / r, py / r), t(-u.y(), u.x());
  const double c = velocity_unit_;
  track.x(layout_.vx) = *vr * u.x() / c;
  track.x(layout_.vy) = *vr * u.y() / c;
  // Velocity covariance (state units): `variance` / c² along u, P0's own variance across it.
  const Eigen::Matrix2d p0{{track.P(layout_.vx, layout_.vx), track.P(layout_.vx, layout_.vy)},
                           {track.P(layout_.vy, layout_.vx), track.P(layout_.vy, layout_.vy)}};
  const Eigen::Matrix2d pv =
      s_.variance / (c * c) * u * u.transpose() + t.dot(p0 * t) * t * t.transpose();
  track.P(layout_.vx, layout_.vx) = pv(0, 0);
  track.P(layout_.vx, layout_.vy) = track.P(layout_.vy, layout_.vx) = pv(0, 1);
  track.P(layout_.vy, layout_.vy) = pv(1, 1);
}

std::optional<DopplerInnovation> DopplerMeasurement::innovation(const Track& track) const {
  const auto l = linearise(track);
  if (!l) return std::nullopt;
  DopplerInnovation inn;
  inn.predicted = l->h;
  inn.variance = l->variance;
  for (int m = 0; m < 7; ++m) inn.cross(m) = l->pht(layout_.measured[m]);
  return inn;
}

std::optional<DopplerMeasurement> doppler_of(const ConfigNode& node,
                                             const DopplerStateLayout& layout,
                                             double velocity_unit) {
  const auto d = node.optional_child("doppler");
  if (!d) return std::nullopt;
  DopplerSettings s;
  s.variance = d->number("variance", s.variance, 1e-12, std::numeric_limits<double>::max());
  s.min_points = d->integer("min_points", s.min_points, 1, 1000000);
  s.velocity = d->choice("velocity", {"compensated", "relative"}, "compensated") == "relative"
                   ? DopplerSettings::Velocity::Relative
                   : DopplerSettings::Velocity::Compensated;
  s.birth = d->boolean("birth", s.birth);
  d->reject_unknown_keys();
  return DopplerMeasurement(s, layout, velocity_unit);
}

}  // namespace motbench
