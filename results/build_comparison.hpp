#pragma once
// BuildComparison: two builds run on the same machine (`ci/latency-check --against REF`). Per
// benchmark: the change of instructions per iteration (exact, when both builds can count
// them), and the change of the median wall and CPU time over interleaved runs, each with the
// p-value of a two-sided Mann-Whitney U test — a difference is "significant" below
// alpha = 0.05, with at least 2 runs a side, as in Google Benchmark's tools/compare.py.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "results/latency_report.hpp"

namespace motbench {

struct BuildRuns {
  InstructionCounts instructions;  // empty when the build cannot count them
  std::map<std::string, std::vector<double>> wall_ns, cpu_ns;  // per benchmark, one per run
};

struct TimeChange {
  double base_median = 0, head_median = 0;  // ns; 0 when a side has no run
  double p_value = 1;                       // 1 when a side has fewer than 2 runs
  std::size_t base_runs = 0, head_runs = 0;
  double change() const;     // head / base - 1; 0 when unknown
  bool significant() const;  // p < 0.05 with >= 2 runs a side
};

struct BuildComparisonRow {
  std::string name;
  double base_instructions = 0, head_instructions = 0;  // per iteration; 0 when unknown
  TimeChange wall, cpu;
  double instruction_change() const;  // head / base - 1; 0 when unknown
};

// Every benchmark of either build; largest instruction change first, then by name.
std::vector<BuildComparisonRow> compare_builds(const BuildRuns& base, const BuildRuns& head);

std::string format_build_comparison(const std::vector<BuildComparisonRow>& rows);

}  // namespace motbench
