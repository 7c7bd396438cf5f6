#include "bench/instruction_reporter.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>

#include "bench/callgrind.hpp"
#include "bench/measured_loop.hpp"

namespace motbench::bench {

double InstructionReporter::count_of(const std::string& name) {
  callgrind::dump_stats(name);
  const std::string path = dump_prefix_ + "." + std::to_string(++dumps_);
  const double total = callgrind::read_dump_totals(path);
  std::filesystem::remove(path);
  return total;
}

void InstructionReporter::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& run : runs) {
    if (run.run_type != Run::RT_Iteration) continue;
    // Without the "/iterations:N" that Google Benchmark appends to fixed-iteration names.
    const std::string name =
        run.run_name.function_name + (run.run_name.args.empty() ? "" : "/" + run.run_name.args);
    const int loops = take_measured_loop_count();
    const double total = count_of(name);  // dumped in any case, so the next count starts at 0
    if (run.error_occurred) {
      errors.push_back(name + ": " + run.error_message);
    } else if (loops != 1 || run.iterations < 2) {
      // Uncounted families run one iteration (the count mode's tiny minimum time).
      errors.push_back(fmt::format(
          "{}: {} measured loop(s) of {} iteration(s); a counted benchmark runs one loop of its "
          "fixed iterations (bench/measured_loop.hpp, bench/counted_iterations.hpp)",
          name, loops, run.iterations));
    } else {
      const double per_iteration = total / static_cast<double>(run.iterations);
      (*counts)[name] = {run.iterations, per_iteration};
      fmt::print("{:<56} {:>16.1f} instructions per iteration ({} iterations)\n", name,
                 per_iteration, run.iterations);
      std::fflush(stdout);
    }
  }
}

}  // namespace motbench::bench
