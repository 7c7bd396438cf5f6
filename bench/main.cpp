// motbench-bench: the Google Benchmark suites, with Google Benchmark's usual flags, plus the
// latency regression gate:
//   --latency-check=FILE      run with repetitions, compare medians / calibration with FILE
//   --latency-update          with --latency-check: rewrite FILE from this run instead
//   --latency-widen           with --latency-check: keep in FILE, per benchmark, the slower
//                             of its ratio and this run's (a baseline valid on both machines)
//   --latency-tolerance=X     failing factor (default 1.5)
#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include <unistd.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/tracker_step_bench.hpp"
#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_table.hpp"
#include "results/latency_report.hpp"

namespace {

// Forwards to the console and keeps the median (or the single run) of every benchmark, in ns.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  motbench::Timings timings;
  std::vector<std::string> errors;  // benchmarks that failed to run: the gate fails on them

  explicit CollectingReporter(bool color) : ConsoleReporter(color ? OO_Defaults : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& run : runs) {
      if (run.error_occurred) {
        errors.push_back(run.benchmark_name() + ": " + run.error_message);
        continue;
      }
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
      if (!median && !single) continue;
      const double ns = run.GetAdjustedCPUTime() *
                        benchmark::GetTimeUnitMultiplier(benchmark::kNanosecond) /
                        benchmark::GetTimeUnitMultiplier(run.time_unit);
      timings[run.run_name.function_name +
              (run.run_name.args.empty() ? "" : "/" + run.run_name.args)] = ns;
    }
  }
};

bool take_flag(std::string_view arg, std::string_view name, std::string& value) {
  if (arg.substr(0, name.size()) != name) return false;
  if (arg.size() == name.size()) return value = "1", true;
  if (arg[name.size()] != '=') return false;
  value = std::string(arg.substr(name.size() + 1));
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string check_file, update, widen, tolerance_text = "1.5";
  std::vector<char*> args;
  std::vector<std::string> extra = {"--benchmark_repetitions=7", "--benchmark_min_time=0.05",
                                    "--benchmark_enable_random_interleaving=true",
                                    "--benchmark_report_aggregates_only=true"};
  for (int i = 0; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (take_flag(a, "--latency-check", check_file) || take_flag(a, "--latency-update", update) ||
        take_flag(a, "--latency-widen", widen) ||
        take_flag(a, "--latency-tolerance", tolerance_text))
      continue;
    args.push_back(argv[i]);
  }
  if (!check_file.empty()) {
    // The gate's defaults come first so that flags given on the command line override them.
    for (auto& e : extra) args.insert(args.begin() + 1, e.data());
  }
  // Google Benchmark's --benchmark_color does not reach a reporter passed in: decide here.
  bool color = ::isatty(STDOUT_FILENO) != 0;
  for (const char* a : args)
    if (const std::string_view v = a; v.starts_with("--benchmark_color=")) {
      const std::string_view value = v.substr(std::string_view("--benchmark_color=").size());
      color = value == "true" || value == "yes" || value == "1" || (value == "auto" && color);
    }
  motbench::bench::register_tracker_step_benchmarks();
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
  if (check_file.empty()) {
    // Plain runs keep Google Benchmark's own reporters (--benchmark_format=json and so on).
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  }
  CollectingReporter reporter(color);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  try {
    const double tolerance = std::stod(tolerance_text);
    const auto read_baseline = [&] {
      return motbench::baseline_from_json(
          motbench::parse_json_document(check_file, motbench::read_text_file(check_file)),
          check_file);
    };
    if (!update.empty() || !widen.empty()) {
      if (!reporter.errors.empty()) {
        for (const std::string& e : reporter.errors) fmt::print("benchmark error: {}\n", e);
        fmt::print("latency baseline NOT written: {} benchmark(s) failed\n",
                   reporter.errors.size());
        return 1;
      }
      const motbench::Timings written =
          update.empty() ? motbench::widen_baseline(read_baseline(), reporter.timings)
                         : reporter.timings;
      motbench::write_file_atomically(check_file,
                                      motbench::baseline_to_json(written).dump(2) + "\n");
      fmt::print("latency baseline {} {} ({} benchmarks)\n",
                 update.empty() ? "widened in" : "written to", check_file, written.size());
      return 0;
    }
    const auto baseline = read_baseline();
    const auto report = motbench::compare_latency(baseline, reporter.timings, tolerance);
    fmt::print("\n{}", motbench::format_latency_report(report, tolerance));
    for (const std::string& e : reporter.errors) fmt::print("benchmark error: {}\n", e);
    const bool passed = report.passed() && reporter.errors.empty();
    fmt::print("latency check: {}\n", passed ? "passed" : "FAILED");
    return passed ? 0 : 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "motbench-bench: {}\n", e.what());
    return 2;
  }
}
