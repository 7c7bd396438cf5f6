#include "bench/latency_compare.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>

#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"
#include "results/build_comparison.hpp"

namespace motbench::bench {

namespace {

namespace fs = std::filesystem;

double ns_per(const std::string& unit, const std::string& path, const std::string& at) {
  if (unit == "ns") return 1;
  if (unit == "us") return 1e3;
  if (unit == "ms") return 1e6;
  if (unit == "s") return 1e9;
  throw InputError(path, at, "time_unit", "unknown unit '" + unit + "'");
}

// One Google Benchmark JSON output: every iteration run, one value per benchmark and run.
void add_timed_run(const std::string& path, BuildRuns& runs) {
  const nlohmann::json j = parse_json_document(path, read_text_file(path));
  if (!j.contains("benchmarks") || !j["benchmarks"].is_array())
    throw InputError(path, "/benchmarks", "benchmarks", "missing or not an array");
  for (std::size_t i = 0; i < j["benchmarks"].size(); ++i) {
    const nlohmann::json& b = j["benchmarks"][i];
    const std::string at = "/benchmarks/" + std::to_string(i);
    if (b.value("run_type", "iteration") != "iteration" || b.value("error_occurred", false))
      continue;
    if (!b.contains("name") || !b.contains("real_time") || !b.contains("cpu_time"))
      throw InputError(path, at, "name", "a run without name, real_time or cpu_time");
    const double scale = ns_per(b.value("time_unit", "ns"), path, at + "/time_unit");
    const std::string name = b["name"];
    runs.wall_ns[name].push_back(b["real_time"].get<double>() * scale);
    runs.cpu_ns[name].push_back(b["cpu_time"].get<double>() * scale);
  }
}

BuildRuns read_build(const fs::path& dir) {
  BuildRuns runs;
  if (const fs::path counts = dir / "instructions.json"; fs::exists(counts)) {
    const nlohmann::json j = parse_json_document(counts.string(), read_text_file(counts.string()));
    runs.instructions = instruction_counts_from_json(j, counts.string(), "");
  }
  std::vector<fs::path> timed;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().starts_with("times-")) timed.push_back(entry.path());
  std::sort(timed.begin(), timed.end());
  for (const fs::path& p : timed) add_timed_run(p.string(), runs);
  return runs;
}

}  // namespace

int run_latency_compare(const std::string& dir) {
  const BuildRuns base = read_build(fs::path(dir) / "base");
  const BuildRuns head = read_build(fs::path(dir) / "head");
  if (base.instructions.empty())
    fmt::print("(the base build has no instruction counts: times only)\n");
  fmt::print("\n{}", format_build_comparison(compare_builds(base, head)));
  return 0;
}

}  // namespace motbench::bench
