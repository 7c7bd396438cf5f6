// Non-maximum suppression (trackers/preprocessing/nms) on 10, 100 and 1,000 boxes laid out as
// a detector reports them: objects at car spacing on a square whose area grows with the count
// (constant density), each reported about three times with small offsets and random scores.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"
#include "trackers/preprocessing/nms.hpp"

namespace motbench {
namespace {

void BM_Nms(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::mt19937 rng(static_cast<unsigned>(n));
  const double side = 8.0 * std::sqrt(static_cast<double>(n) / 3.0);  // ~64 m^2 per object
  std::uniform_real_distribution<double> pos(0.0, side), off(-0.4, 0.4), yaw(-3.1, 3.1),
      score(0.0, 1.0);
  std::vector<Box> boxes;
  std::vector<double> scores;
  Box object;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 3 == 0) object = Box{pos(rng), pos(rng), 0.8, 4.2, 1.8, 1.6, yaw(rng)};
    boxes.push_back(Box{object.x + off(rng), object.y + off(rng), object.z, object.l, object.w,
                        object.h, object.yaw + 0.1 * off(rng)});
    scores.push_back(score(rng));
  }
  NonMaximumSuppression nms(NmsOptions{0.1, NmsHeightOverlap::Exact});
  std::size_t kept = 0;
  for (auto _ : bench::measured(state)) {
    kept = nms.keep(boxes, scores).size();
    benchmark::DoNotOptimize(kept);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));  // boxes
  state.counters["kept"] = static_cast<double>(kept);
}

BENCHMARK(BM_Nms)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->Apply(bench::counted<64>);

}  // namespace
}  // namespace motbench
