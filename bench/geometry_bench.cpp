// Per-pair cost of the overlap kernels on realistic car- and pedestrian-sized pairs.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"
#include "core/geometry/overlap.hpp"

namespace motbench {
namespace {

// Pairs as a tracker sees them: a predicted box and a detection near it (0-2 m, any heading).
std::vector<std::pair<Box, Box>> realistic_pairs(double l, double w, double h) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> off(-1.5, 1.5), yaw(-3.14, 3.14), scale(0.9, 1.1);
  std::vector<std::pair<Box, Box>> pairs;
  for (int i = 0; i < 1024; ++i) {
    const Box a{off(rng) * 20, off(rng) * 20, 0, l, w, h, yaw(rng)};
    const Box b{a.x + off(rng), a.y + off(rng), off(rng) * 0.1,        l * scale(rng),
                w * scale(rng), h * scale(rng), a.yaw + off(rng) * 0.2};
    pairs.emplace_back(a, b);
  }
  return pairs;
}

using KernelFn = double (*)(const Box&, const Box&);

void BM_Kernel(benchmark::State& state, KernelFn kernel, double l, double w, double h) {
  const auto pairs = realistic_pairs(l, w, h);
  std::size_t i = 0;
  for (auto _ : bench::measured(state)) {
    const auto& [a, b] = pairs[i++ & 1023];
    benchmark::DoNotOptimize(kernel(a, b));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

double bev_iou_fn(const Box& a, const Box& b) {
  return bev_iou(a, b);
}
double iou_3d_fn(const Box& a, const Box& b) {
  return iou_3d(a, b);
}
double giou_3d_fn(const Box& a, const Box& b) {
  return giou_3d(a, b);
}

BENCHMARK_CAPTURE(BM_Kernel, bev_iou_car, bev_iou_fn, 4.2, 1.8, 1.6)->Apply(bench::counted<1024>);
BENCHMARK_CAPTURE(BM_Kernel, bev_iou_pedestrian, bev_iou_fn, 0.8, 0.6, 1.7)
    ->Apply(bench::counted<1024>);
BENCHMARK_CAPTURE(BM_Kernel, iou_3d_car, iou_3d_fn, 4.2, 1.8, 1.6)->Apply(bench::counted<1024>);
BENCHMARK_CAPTURE(BM_Kernel, giou_3d_car, giou_3d_fn, 4.2, 1.8, 1.6)->Apply(bench::counted<1024>);
BENCHMARK_CAPTURE(BM_Kernel, giou_3d_pedestrian, giou_3d_fn, 0.8, 0.6, 1.7)
    ->Apply(bench::counted<1024>);

}  // namespace
}  // namespace motbench
