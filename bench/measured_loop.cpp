#include "bench/measured_loop.hpp"

#include <cmath>

#include "bench/callgrind.hpp"

namespace motbench::bench {

namespace {

int measured_loops = 0;

// Callgrind instruments (and so counts) only between these; outside, code runs uninstrumented,
// several times faster, which keeps the setup of every benchmark cheap under Valgrind.
void start_count() {
  if (instruction_count_settings().enabled) callgrind::start_instrumentation();
}
void stop_count() {
  if (instruction_count_settings().enabled) callgrind::stop_instrumentation();
}

}  // namespace

InstructionCountSettings& instruction_count_settings() {
  static InstructionCountSettings settings;
  return settings;
}

int take_measured_loop_count() {
  const int n = measured_loops;
  measured_loops = 0;
  return n;
}

void pause_measurement(benchmark::State& state) {
  stop_count();
  state.PauseTiming();
}

void resume_measurement(benchmark::State& state) {
  state.ResumeTiming();
  start_count();
}

MeasuredLoop::Iterator MeasuredLoop::begin() {
  // What a range-for over the state does: begin(), then end(), which starts the timer.
  const benchmark::State::StateIterator inner = state_.begin();
  state_.end();
  const benchmark::IterationCount timed = state_.error_occurred() ? 0 : state_.max_iterations;
  const auto extra = static_cast<benchmark::IterationCount>(
      std::llround(static_cast<double>(timed) * instruction_count_settings().extra_work));
  ++measured_loops;
  start_count();
  return Iterator(inner, timed, extra);
}

MeasuredLoop::Iterator& MeasuredLoop::Iterator::operator++() {
  if (timed_left_ > 0) {
    --timed_left_;
    ++inner_;
  } else {
    --extra_left_;
  }
  return *this;
}

bool MeasuredLoop::Iterator::operator!=(Sentinel) {
  if (timed_left_ > 0 || extra_left_ > 0) return true;
  stop_count();
  // The state's iterator ignores its argument: at zero iterations left it stops the timer and
  // reports the end of the loop.
  return inner_ != inner_;
}

}  // namespace motbench::bench
