// motbench-bench: the Google Benchmark suites, with Google Benchmark's usual flags, plus the
// latency regression gate (ci/latency-check runs both steps):
//   --instructions=FILE         count instructions per iteration under Callgrind (each counted
//                               benchmark for its fixed iterations, only its measured loop) and
//     --instructions-dumps=P    write them to FILE; P is Valgrind's --callgrind-out-file
//     --instructions-self-test=REGEX:PERCENT
//                               then count the benchmarks matching REGEX again with PERCENT %
//                               extra iterations inside the count (the gate must catch them)
//   --latency-check=FILE        time the benchmarks natively and compare the counts of
//     --instructions-from=C     C with the baseline FILE of this toolchain (the gate)
//     --latency-update          store this run as FILE's baseline of this toolchain instead
//     --latency-tolerance=PCT   fail above PCT % more instructions (default 3)
//   --latency-compare=DIR       compare the runs in DIR/base and DIR/head (ci/latency-check
//                               --against): instruction change, time change, U test
#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include <unistd.h>

#include <string>
#include <vector>

#include "bench/instruction_run.hpp"
#include "bench/latency_check.hpp"
#include "bench/latency_compare.hpp"
#include "bench/tracker_step_bench.hpp"

namespace {

bool take_flag(std::string_view arg, std::string_view name, std::string& value) {
  if (arg.substr(0, name.size()) != name) return false;
  if (arg.size() == name.size()) return value = "1", true;
  if (arg[name.size()] != '=') return false;
  value = std::string(arg.substr(name.size() + 1));
  return true;
}

// Google Benchmark's --benchmark_color does not reach a reporter passed in: decide here.
bool color_of(const std::vector<char*>& args) {
  bool color = ::isatty(STDOUT_FILENO) != 0;
  for (const char* a : args)
    if (const std::string_view v = a; v.starts_with("--benchmark_color=")) {
      const std::string_view value = v.substr(std::string_view("--benchmark_color=").size());
      color = value == "true" || value == "yes" || value == "1" || (value == "auto" && color);
    }
  return color;
}

}  // namespace

int main(int argc, char** argv) {
  std::string instructions, dumps, self_test, check, counts, update, tolerance = "3", compare;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (take_flag(a, "--instructions", instructions) ||
        take_flag(a, "--instructions-dumps", dumps) ||
        take_flag(a, "--instructions-self-test", self_test) ||
        take_flag(a, "--latency-check", check) || take_flag(a, "--instructions-from", counts) ||
        take_flag(a, "--latency-update", update) ||
        take_flag(a, "--latency-tolerance", tolerance) ||
        take_flag(a, "--latency-compare", compare))
      continue;
    args.push_back(argv[i]);
  }
  // One handler for every mode: a bad file or flag is one line and exit 2.
  try {
    if (!compare.empty()) return motbench::bench::run_latency_compare(compare);
    // The modes' defaults come first so that flags given on the command line override them.
    std::vector<std::string> defaults;
    if (!instructions.empty())  // one run per benchmark; uncounted ones run a single iteration
      defaults = {"--benchmark_repetitions=1", "--benchmark_min_time=1e-9"};
    else if (!check.empty())
      defaults = {"--benchmark_repetitions=3", "--benchmark_min_time=0.05",
                  "--benchmark_enable_random_interleaving=true",
                  "--benchmark_report_aggregates_only=true"};
    for (auto& d : defaults) args.insert(args.begin() + 1, d.data());
    const bool color = color_of(args);
    motbench::bench::register_tracker_step_benchmarks();
    int n = static_cast<int>(args.size());
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
    if (!instructions.empty()) {
      motbench::bench::InstructionRun run{instructions, dumps, std::nullopt};
      if (!self_test.empty()) run.self_test = motbench::bench::parse_self_test(self_test);
      return motbench::bench::run_instruction_count(run);
    }
    if (!check.empty()) {
      if (counts.empty()) throw std::invalid_argument("--latency-check needs --instructions-from");
      return motbench::bench::run_latency_check(
          {check, counts, !update.empty(), std::stod(tolerance) / 100, color});
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "motbench-bench: {}\n", e.what());
    return 2;
  }
  // Plain runs keep Google Benchmark's own reporters (--benchmark_format=json and so on).
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
