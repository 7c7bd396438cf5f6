#pragma once
// The timed loop of a gated benchmark, `for (auto _ : measured(state)) { ... }`. It is Google
// Benchmark's own loop (same iterations, same timer); when the bench binary counts
// instructions under Callgrind (`--instructions`), the loop's body is also the only code whose
// instructions count: setup before the loop and teardown after it stay outside, as does code
// between pause_measurement() and resume_measurement(). For the gate's self-test the loop can
// run a known share of extra iterations inside the count (extra work the gate must catch).
#include <benchmark/benchmark.h>

namespace motbench::bench {

struct InstructionCountSettings {
  bool enabled = false;   // bracket every measured loop with Callgrind's instrumentation
  double extra_work = 0;  // self-test: extra iterations, as a share of the timed ones
};

// Process-wide; main sets it before running the benchmarks.
InstructionCountSettings& instruction_count_settings();

// Measured loops started since the previous call: exactly one per benchmark run is expected
// when counting (0 means the benchmark does not use measured(); more, that it ran twice).
int take_measured_loop_count();

// Google Benchmark's PauseTiming / ResumeTiming, which also leave and re-enter the count.
void pause_measurement(benchmark::State& state);
void resume_measurement(benchmark::State& state);

class MeasuredLoop {
 public:
  struct Sentinel {};
  class Iterator {
   public:
    Iterator(benchmark::State::StateIterator inner, benchmark::IterationCount timed,
             benchmark::IterationCount extra)
        : inner_(inner), timed_left_(timed), extra_left_(extra) {}
    benchmark::State::StateIterator::Value operator*() const { return {}; }
    Iterator& operator++();
    bool operator!=(Sentinel);

   private:
    benchmark::State::StateIterator inner_;
    benchmark::IterationCount timed_left_, extra_left_;
  };

  explicit MeasuredLoop(benchmark::State& state) : state_(state) {}
  Iterator begin();
  Sentinel end() const { return {}; }

 private:
  benchmark::State& state_;
};

inline MeasuredLoop measured(benchmark::State& state) {
  return MeasuredLoop(state);
}

}  // namespace motbench::bench
