// BM_Calibration: a fixed arithmetic-and-memory kernel that every time of the latency report is
// divided by, so that the report compares ratios measured in the same process, not absolute
// times on a shared, noisy machine (the gate itself counts instructions).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"

namespace {

void BM_Calibration(benchmark::State& state) {
  std::array<double, 512> table{};
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = 1.0 + 1e-3 * static_cast<double>(i);
  std::uint32_t idx = 1;
  for (auto _ : motbench::bench::measured(state)) {
    double acc = 0;
    for (int i = 0; i < 256; ++i) {
      idx = idx * 1664525u + 1013904223u;  // LCG: data-dependent loads like a tracker's
      acc += table[idx & 511] * std::sqrt(acc + 1.0);
    }
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Calibration)->Apply(motbench::bench::counted<1000>);

}  // namespace
