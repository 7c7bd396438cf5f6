#include "bench/latency_check.hpp"

#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include <filesystem>

#include "bench/timing_reporter.hpp"
#include "bench/toolchain.hpp"
#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"
#include "results/latency_report.hpp"

namespace motbench::bench {

namespace {

struct CountsFile {
  Toolchain toolchain;
  InstructionCounts instructions;
  InstructionCounts self_test;  // empty without one
  double self_test_percent = 0;
};

CountsFile read_counts(const std::string& path) {
  const nlohmann::json j = parse_json_document(path, read_text_file(path));
  CountsFile f{toolchain_from_json(j, path, ""), instruction_counts_from_json(j, path, ""), {}, 0};
  if (j.contains("self_test")) {
    f.self_test = instruction_counts_from_json(j["self_test"], path, "/self_test");
    f.self_test_percent = j["self_test"].value("percent", 0.0);
  }
  return f;
}

LatencyBaselines read_baselines(const std::string& path, bool may_be_absent) {
  if (may_be_absent && !std::filesystem::exists(path)) return {};
  return baselines_from_json(parse_json_document(path, read_text_file(path)), path);
}

int update_baseline(const LatencyCheck& check, const CountsFile& counts, const Timings& times) {
  LatencyBaselines all = read_baselines(check.baseline, true);
  store_baseline(all, {counts.toolchain, this_machine(), counts.instructions, times});
  write_file_atomically(check.baseline, baselines_to_json(all).dump(2) + "\n");
  fmt::print("latency baseline of this toolchain written to {} ({} benchmarks; {} toolchain(s))\n",
             check.baseline, counts.instructions.size(), all.size());
  return 0;
}

// Prints the self-test's verdict; true when the gate caught the added work.
bool report_self_test(const CountsFile& counts, const InstructionCounts& baseline,
                      double tolerance) {
  const SelfTestResult r =
      check_self_test(baseline, counts.instructions, counts.self_test, tolerance);
  for (const LatencyRow& row : r.rows)
    fmt::print("self-test: +{} % work in the measured loop of {}: ratio {:.4f}, {}\n",
               counts.self_test_percent, row.name, row.instruction_ratio,
               row.fails() ? "caught" : "NOT caught");
  if (!r.caught) {
    std::string named;
    for (const std::string& n : r.failing) named += " " + n;
    fmt::print("self-test FAILED: the gate named{}\n", named.empty() ? " nothing" : named);
  }
  return r.caught;
}

}  // namespace

int run_latency_check(const LatencyCheck& check) {
  TimingReporter reporter(check.color);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  {
    const CountsFile counts = read_counts(check.counts);
    if (counts.toolchain != this_toolchain())
      throw InputError(check.counts, "/toolchain", "toolchain",
                       "counted by another build than this one");
    for (const std::string& e : reporter.errors) fmt::print("benchmark error: {}\n", e);
    if (check.update) {
      if (!reporter.errors.empty()) {
        fmt::print("latency baseline NOT written: {} benchmark(s) failed\n",
                   reporter.errors.size());
        return 1;
      }
      return update_baseline(check, counts, reporter.timings);
    }
    const LatencyBaselines all = read_baselines(check.baseline, false);
    const LatencyBaseline* same = find_baseline(all, counts.toolchain);
    const LatencyBaseline none;
    const LatencyBaseline& shown = same ? *same : all.empty() ? none : all.front();
    if (!same) {
      fmt::print("\nNo baseline in {} for this toolchain, so instruction counts are NOT gated:\n",
                 check.baseline);
      for (const std::string& d : toolchain_differences(shown.toolchain, counts.toolchain))
        fmt::print("  {}\n", d);
      fmt::print(
          "The table compares with the first baseline for information. Record one for "
          "this toolchain with 'ci/latency-check --update' and commit it.\n");
    }
    const LatencyReport report = compare_latency(shown.instructions, counts.instructions,
                                                 shown.times, reporter.timings, check.tolerance);
    fmt::print("\n{}", format_latency_report(report));
    bool passed = reporter.errors.empty() && (!same || report.passed());
    if (same && !counts.self_test.empty())
      passed = report_self_test(counts, same->instructions, check.tolerance) && passed;
    fmt::print("latency check: {}\n", passed ? (same ? "passed" : "passed (not gated)") : "FAILED");
    return passed ? 0 : 1;
  }
}

}  // namespace motbench::bench
