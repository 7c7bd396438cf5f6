#pragma once
// InstructionReporter: after each benchmark that ran under Callgrind (one run of its fixed
// iterations, see bench/counted_iterations.hpp), dumps Callgrind's count — only the measured
// loop was instrumented since the previous dump — reads it back and keeps instructions per
// iteration. Prints one line per benchmark; times under Valgrind mean nothing.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "results/latency_report.hpp"

namespace motbench::bench {

class InstructionReporter : public benchmark::BenchmarkReporter {
 public:
  // `dump_prefix`: Valgrind's --callgrind-out-file; the n-th dump is `dump_prefix.n`.
  explicit InstructionReporter(std::string dump_prefix) : dump_prefix_(std::move(dump_prefix)) {}

  InstructionCounts* counts = nullptr;  // where the next benchmarks' counts go
  std::vector<std::string> errors;

  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override;

 private:
  std::string dump_prefix_;
  int dumps_ = 0;
  double count_of(const std::string& name);
};

}  // namespace motbench::bench
