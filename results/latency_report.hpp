#pragma once
// LatencyReport: the latency gate. It compares the instructions per iteration of every gated
// benchmark (counted by Callgrind over a fixed number of iterations, setup excluded) with the
// committed baseline of the same toolchain, and fails when one needs more than the tolerance
// more. Instruction counts of one binary are the same on any x86-64 machine and almost the same
// from run to run, unlike times. Times are still compared — each median divided by the
// calibration benchmark of its own run — and printed beside, but never fail the gate.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace motbench {

// Median CPU time per iteration (ns) of each benchmark, by name, including the calibration.
using Timings = std::map<std::string, double>;

inline constexpr const char* kCalibrationBenchmark = "BM_Calibration";

struct InstructionCount {
  std::int64_t iterations = 0;  // counted iterations (fixed per benchmark family)
  double per_iteration = 0;     // instructions
};
using InstructionCounts = std::map<std::string, InstructionCount>;

// What the counts depend on besides the code: compiler and library versions, by name.
using Toolchain = std::map<std::string, std::string>;

// One toolchain's baseline; the file holds one per toolchain it was measured with.
struct LatencyBaseline {
  Toolchain toolchain;
  std::string machine;  // where the times were measured (informational)
  InstructionCounts instructions;
  Timings times;
};
using LatencyBaselines = std::vector<LatencyBaseline>;

// The baseline of exactly this toolchain, or nullptr.
const LatencyBaseline* find_baseline(const LatencyBaselines& all, const Toolchain& toolchain);
// Replaces the baseline of b.toolchain, or adds it.
void store_baseline(LatencyBaselines& all, LatencyBaseline b);
// "compiler: GNU 13.2.0 here, GNU 12.2.0 in the baseline", one line per differing entry.
std::vector<std::string> toolchain_differences(const Toolchain& baseline, const Toolchain& now);

nlohmann::json baselines_to_json(const LatencyBaselines& all);
LatencyBaselines baselines_from_json(const nlohmann::json& j, const std::string& path);
nlohmann::json instruction_counts_to_json(const InstructionCounts& counts);
InstructionCounts instruction_counts_from_json(const nlohmann::json& j, const std::string& path,
                                               const std::string& json_path);
nlohmann::json toolchain_to_json(const Toolchain& t);
Toolchain toolchain_from_json(const nlohmann::json& j, const std::string& path,
                              const std::string& json_path);

struct LatencyRow {
  std::string name;
  double baseline_instructions = 0;  // per iteration; 0 when new
  double instructions = 0;           // per iteration; 0 when missing now
  double instruction_ratio = 0;      // now / baseline; 0 when either is missing
  double time_factor = 0;            // (time / calibration) now over the baseline's; 0 when unknown
  // "ok", "SLOWER" (fails), "new", "missing", or "iterations N != M" (fails: re-baseline)
  std::string status;
  bool fails() const;
};

struct LatencyReport {
  std::vector<LatencyRow> rows;  // largest instruction ratio first
  double tolerance = 0;          // a fraction: 0.03 fails above +3 %
  double calibration_ns = 0;     // this run's, 0 without timings
  bool passed() const;
  std::vector<std::string> failing() const;  // names of the failing rows
};

// Instruction counts decide; `times` (this run) and `time_baseline` only fill time_factor.
LatencyReport compare_latency(const InstructionCounts& baseline, const InstructionCounts& now,
                              const Timings& time_baseline, const Timings& times, double tolerance);

// The gate's self-test: `now` with the counts of `extra` (a run that added a known amount of
// work to some benchmarks) must fail on exactly the benchmarks of `extra` — besides those that
// fail in `now` already (a real regression).
struct SelfTestResult {
  bool caught = false;  // failing == now's failing + the names of `extra`, and extra not empty
  std::vector<std::string> failing;  // what the gate named
  std::vector<LatencyRow> rows;      // the rows of the benchmarks of `extra`
};
SelfTestResult check_self_test(const InstructionCounts& baseline, const InstructionCounts& now,
                               const InstructionCounts& extra, double tolerance);

// The table printed by the check: benchmark, instructions (baseline, now, ratio), time factor,
// status.
std::string format_latency_report(const LatencyReport& r);

}  // namespace motbench
