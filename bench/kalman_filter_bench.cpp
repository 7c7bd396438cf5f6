// Kalman predict and update of one track for the constant-velocity (AB3DMOT's 10-state) and
// constant-acceleration (CasTrack's 13-state) filters of core/filters, on the track storage the
// pipeline uses. Each timed call works on one of 64 tracks in turn, so the state is not always
// hot in registers.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"
#include "core/filters/constant_acceleration_kf.hpp"
#include "core/filters/constant_velocity_kf.hpp"
#include "trackers/track.hpp"

namespace motbench {
namespace {

constexpr std::size_t kTracks = 64;

ConstantVelocityKf ab3dmot_filter() {
  ConstantVelocityKf::Noise n;
  for (int i = 0; i < 11; ++i) {
    n.initial[i] = i < 7 ? 10.0 : 10000.0;
    n.process[i] = i < 7 ? 1.0 : 0.01;
  }
  n.measurement.fill(1.0);
  return ConstantVelocityKf(n, false);
}

ConstantAccelerationKf castrack_filter() {
  ConstantAccelerationKf::Noise n;
  n.initial.fill(0.01);
  n.process.fill(100.0);
  n.measurement.fill(0.001);
  return ConstantAccelerationKf(n);
}

ConstantVelocityKf::Measurement measurement(std::size_t i) {
  ConstantVelocityKf::Measurement z;
  z << 1.0 * i, 0.5 * i, 0.8, 0.3, 4.2, 1.8, 1.6;
  return z;
}

auto cv_x(Track& t) {
  return t.x.head<ConstantVelocityKf::kMaxStateSize>();
}
auto cv_p(Track& t) {
  return t.P.topLeftCorner<ConstantVelocityKf::kMaxStateSize, ConstantVelocityKf::kMaxStateSize>();
}

std::vector<Track> cv_tracks(const ConstantVelocityKf& kf) {
  std::vector<Track> tracks(kTracks);
  for (std::size_t i = 0; i < kTracks; ++i)
    kf.init(cv_x(tracks[i]), cv_p(tracks[i]), measurement(i));
  return tracks;
}

void set_counters(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations());
}

void BM_KalmanPredict_ConstantVelocity(benchmark::State& state) {
  const ConstantVelocityKf kf = ab3dmot_filter();
  std::vector<Track> tracks = cv_tracks(kf);
  std::size_t i = 0;
  for (auto _ : bench::measured(state)) {
    Track& t = tracks[i++ % kTracks];
    kf.predict(cv_x(t), cv_p(t), 1.0);
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

void BM_KalmanUpdate_ConstantVelocity(benchmark::State& state) {
  const ConstantVelocityKf kf = ab3dmot_filter();
  std::vector<Track> tracks = cv_tracks(kf);
  ConstantVelocityKf::Measurement y;
  y << 0.2, -0.1, 0.05, 0.02, 0.1, -0.05, 0.02;
  std::size_t i = 0;
  for (auto _ : bench::measured(state)) {
    Track& t = tracks[i++ % kTracks];
    kf.update(cv_x(t), cv_p(t), y);
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

std::vector<ConstantAccelerationKf::State> ca_states(
    const ConstantAccelerationKf& kf, std::vector<ConstantAccelerationKf::Covariance>& P) {
  std::vector<ConstantAccelerationKf::State> x(kTracks);
  P.resize(kTracks);
  for (std::size_t i = 0; i < kTracks; ++i) kf.init(x[i], P[i], measurement(i));
  return x;
}

void BM_KalmanPredict_ConstantAcceleration(benchmark::State& state) {
  const ConstantAccelerationKf kf = castrack_filter();
  std::vector<ConstantAccelerationKf::Covariance> P;
  std::vector<ConstantAccelerationKf::State> x = ca_states(kf, P);
  std::size_t i = 0;
  for (auto _ : bench::measured(state)) {
    const std::size_t k = i++ % kTracks;
    kf.predict(x[k], P[k], 0.1);
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

void BM_KalmanUpdate_ConstantAcceleration(benchmark::State& state) {
  const ConstantAccelerationKf kf = castrack_filter();
  std::vector<ConstantAccelerationKf::Covariance> P;
  std::vector<ConstantAccelerationKf::State> x = ca_states(kf, P);
  ConstantAccelerationKf::Measurement y;
  y << 0.2, -0.1, 0.05, 0.1, -0.05, 0.02, 0.02;
  std::size_t i = 0;
  for (auto _ : bench::measured(state)) {
    const std::size_t k = i++ % kTracks;
    kf.update(x[k], P[k], y);
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

BENCHMARK(BM_KalmanPredict_ConstantVelocity)->Apply(bench::counted<1024>);
BENCHMARK(BM_KalmanUpdate_ConstantVelocity)->Apply(bench::counted<1024>);
BENCHMARK(BM_KalmanPredict_ConstantAcceleration)->Apply(bench::counted<1024>);
BENCHMARK(BM_KalmanUpdate_ConstantAcceleration)->Apply(bench::counted<1024>);

}  // namespace
}  // namespace motbench
