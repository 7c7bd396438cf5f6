#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace motbench::cli {

namespace {
// motbench-bench is built beside motbench (build/*/bench/ next to build/*/cli/).
std::string bench_binary() {
  namespace fs = std::filesystem;
  const fs::path self = fs::read_symlink("/proc/self/exe");
  for (const fs::path& p : {self.parent_path() / "motbench-bench",
                            self.parent_path().parent_path() / "bench" / "motbench-bench"})
    if (fs::exists(p)) return p.string();
  throw UsageError("motbench-bench was not found beside " + self.string() +
                   " (build the motbench-bench target)");
}
}  // namespace

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Run the latency benchmarks (Google Benchmark). Every other argument goes to "
      "motbench-bench:\n"
      "Google Benchmark's flags (--benchmark_filter=REGEX, --benchmark_format=json,\n"
      "--benchmark_out=FILE, --benchmark_repetitions=N, ...) and the regression gate's\n"
      "steps (--instructions=FILE under Callgrind, --latency-check=bench/baseline.json\n"
      "--instructions-from=FILE [--latency-update] [--latency-tolerance=3]; see bench/main.cpp).\n"
      "The gate itself is ci/latency-check.");
  cmd->allow_extras();
  cmd->prefix_command();
  cmd->callback([cmd] {
    const std::string exe = bench_binary();
    std::vector<std::string> args = cmd->remaining();
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    throw std::runtime_error("cannot run " + exe);
  });
}

}  // namespace motbench::cli
