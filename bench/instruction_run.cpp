#include "bench/instruction_run.hpp"

#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include <tbb/global_control.h>

#include <stdexcept>

#include "bench/callgrind.hpp"
#include "bench/counted_iterations.hpp"
#include "bench/instruction_reporter.hpp"
#include "bench/measured_loop.hpp"
#include "bench/toolchain.hpp"
#include "core/io/text_file.hpp"

namespace motbench::bench {

SelfTest parse_self_test(const std::string& text) {
  const auto colon = text.rfind(':');
  SelfTest t;
  std::size_t used = 0;
  if (colon != std::string::npos && colon > 0) {
    t.filter = text.substr(0, colon);
    try {
      t.percent = std::stod(text.substr(colon + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
  }
  if (used == 0 || colon + 1 + used != text.size() || !(t.percent > 0))
    throw std::invalid_argument("--instructions-self-test=" + text +
                                ": expected REGEX:PERCENT, e.g. ^BM_X/64$:5");
  return t;
}

int run_instruction_count(const InstructionRun& run) {
  if (!callgrind::available()) {
    fmt::print(stderr,
               "motbench-bench: --instructions counts under Callgrind ({}): run it as valgrind "
               "--tool=callgrind --instr-atstart=no --callgrind-out-file=PREFIX motbench-bench "
               "--instructions=FILE --instructions-dumps=PREFIX (ci/latency-check does)\n",
               callgrind::header_version() == "none" ? "built without valgrind/callgrind.h"
                                                     : "not running under Valgrind");
    return 2;
  }
  if (run.dump_prefix.empty()) {
    fmt::print(stderr, "motbench-bench: --instructions needs --instructions-dumps=PREFIX\n");
    return 2;
  }
  // One thread: TBB's workers (the evaluation's classes run in parallel) would add their
  // scheduling and spinning to the count, which then varies from run to run.
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  instruction_count_settings().enabled = true;
  fix_counted_iterations();
  InstructionCounts counts, extra;
  InstructionReporter reporter(run.dump_prefix);
  reporter.counts = &counts;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  nlohmann::json out = {{"toolchain", toolchain_to_json(this_toolchain())}};
  if (run.self_test) {
    fmt::print("self-test: {} % more iterations inside the count of {}\n", run.self_test->percent,
               run.self_test->filter);
    instruction_count_settings().extra_work = run.self_test->percent / 100;
    reporter.counts = &extra;
    benchmark::RunSpecifiedBenchmarks(&reporter, run.self_test->filter);
    instruction_count_settings().extra_work = 0;
    out["self_test"] = {{"filter", run.self_test->filter},
                        {"percent", run.self_test->percent},
                        {"instructions", instruction_counts_to_json(extra)}};
  }
  benchmark::Shutdown();
  for (const std::string& e : reporter.errors) fmt::print("benchmark error: {}\n", e);
  if (!reporter.errors.empty()) {
    fmt::print("instruction counts NOT written: {} benchmark(s) failed\n", reporter.errors.size());
    return 1;
  }
  out["instructions"] = instruction_counts_to_json(counts);
  write_file_atomically(run.output, out.dump(2) + "\n");
  fmt::print("instruction counts of {} benchmarks written to {}\n", counts.size(), run.output);
  return 0;
}

}  // namespace motbench::bench
