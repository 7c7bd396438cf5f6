#pragma once
// The fixed iteration count of a gated benchmark family when the bench binary counts
// instructions: `BENCHMARK(BM_X)->Apply(counted<64>)`. Google Benchmark otherwise chooses the
// iterations from the elapsed time, which would change what a per-iteration count averages
// over (another frame of a sequence, another pair of a table) from run to run. Under Callgrind
// code runs ~50x slower, so the counts are chosen for roughly 1-70 ms of native work.
#include <benchmark/benchmark.h>

namespace motbench::bench {

void register_counted(benchmark::internal::Benchmark* family, benchmark::IterationCount n);

template <benchmark::IterationCount N>
void counted(benchmark::internal::Benchmark* family) {
  register_counted(family, N);
}

// Gives every registered family its fixed count (for --instructions, before the run).
void fix_counted_iterations();

}  // namespace motbench::bench
