#pragma once
// TimingReporter: forwards every run to the console and keeps the median CPU time per
// iteration (or the single run's) of every benchmark, in ns, for the latency report.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "results/latency_report.hpp"

namespace motbench::bench {

class TimingReporter : public benchmark::ConsoleReporter {
 public:
  Timings timings;
  std::vector<std::string> errors;  // benchmarks that failed to run: the gate fails on them

  explicit TimingReporter(bool color) : ConsoleReporter(color ? OO_Defaults : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override;
};

}  // namespace motbench::bench
