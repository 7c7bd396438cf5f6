#pragma once
// `motbench-bench --latency-check=BASELINE --instructions-from=COUNTS`: times the selected
// benchmarks natively, then compares COUNTS (from a run under Callgrind, --instructions) with
// the baseline of the same toolchain — the gate — and prints the table of every benchmark with
// the time factor beside; with --latency-update it stores this run as the baseline of its
// toolchain instead (other toolchains' baselines stay).
#include <string>

namespace motbench::bench {

struct LatencyCheck {
  std::string baseline;  // bench/baseline.json
  std::string counts;    // written by --instructions
  bool update = false;
  double tolerance = 0.03;  // a fraction
  bool color = false;
};

// Runs benchmark::RunSpecifiedBenchmarks (flags already parsed); returns the exit code.
int run_latency_check(const LatencyCheck& check);

}  // namespace motbench::bench
