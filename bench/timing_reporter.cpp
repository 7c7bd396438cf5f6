#include "bench/timing_reporter.hpp"

namespace motbench::bench {

void TimingReporter::ReportRuns(const std::vector<Run>& runs) {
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

}  // namespace motbench::bench
