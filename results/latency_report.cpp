#include "results/latency_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/io/input_error.hpp"

namespace motbench {

namespace {

double positive_number(const nlohmann::json& v, const std::string& path,
                       const std::string& json_path, const std::string& field) {
  if (!v.is_number() || !(v.get<double>() > 0))
    throw InputError(path, json_path, field, "not a positive number");
  return v.get<double>();
}

const nlohmann::json& object_at(const nlohmann::json& j, const std::string& key,
                                const std::string& path, const std::string& json_path) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_object())
    throw InputError(path, json_path + "/" + key, key, "missing or not an object");
  return j[key];
}

Timings timings_from_json(const nlohmann::json& j, const std::string& path,
                          const std::string& json_path) {
  Timings t;
  for (const auto& [name, v] : j.items())
    t[name] = positive_number(v, path, json_path + "/" + name, name);
  return t;
}

double time_ratio(const Timings& t, const std::string& name) {
  const auto it = t.find(name), cal = t.find(kCalibrationBenchmark);
  if (it == t.end() || cal == t.end() || !(cal->second > 0)) return 0;
  return it->second / cal->second;
}

LatencyRow row_of(const std::string& name, const InstructionCount* base,
                  const InstructionCount* now, double tolerance) {
  LatencyRow row{name, base ? base->per_iteration : 0, now ? now->per_iteration : 0, 0, 0, ""};
  if (!base) return row.status = "new", row;
  if (!now) return row.status = "missing", row;
  row.instruction_ratio = now->per_iteration / base->per_iteration;
  if (now->iterations != base->iterations)
    row.status = fmt::format("iterations {} != {}", now->iterations, base->iterations);
  else
    row.status = row.instruction_ratio > 1 + tolerance ? "SLOWER" : "ok";
  return row;
}

}  // namespace

bool LatencyRow::fails() const {
  return status == "SLOWER" || status.starts_with("iterations");
}

bool LatencyReport::passed() const {
  return std::none_of(rows.begin(), rows.end(), [](const LatencyRow& r) { return r.fails(); });
}

std::vector<std::string> LatencyReport::failing() const {
  std::vector<std::string> names;
  for (const LatencyRow& r : rows)
    if (r.fails()) names.push_back(r.name);
  return names;
}

const LatencyBaseline* find_baseline(const LatencyBaselines& all, const Toolchain& toolchain) {
  const auto it = std::find_if(all.begin(), all.end(),
                               [&](const LatencyBaseline& b) { return b.toolchain == toolchain; });
  return it == all.end() ? nullptr : &*it;
}

void store_baseline(LatencyBaselines& all, LatencyBaseline b) {
  const auto it = std::find_if(all.begin(), all.end(), [&](const LatencyBaseline& old) {
    return old.toolchain == b.toolchain;
  });
  if (it == all.end())
    all.push_back(std::move(b));
  else
    *it = std::move(b);
}

std::vector<std::string> toolchain_differences(const Toolchain& baseline, const Toolchain& now) {
  std::vector<std::string> lines;
  const auto value = [](const Toolchain& t, const std::string& key) {
    const auto it = t.find(key);
    return it == t.end() ? std::string("(not recorded)") : it->second;
  };
  Toolchain keys = baseline;
  keys.insert(now.begin(), now.end());
  for (const auto& [key, unused] : keys) {
    const std::string here = value(now, key), there = value(baseline, key);
    if (here != there)
      lines.push_back(fmt::format("{}: {} here, {} in the baseline", key, here, there));
  }
  return lines;
}

nlohmann::json toolchain_to_json(const Toolchain& t) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : t) j[k] = v;
  return j;
}

Toolchain toolchain_from_json(const nlohmann::json& j, const std::string& path,
                              const std::string& json_path) {
  const nlohmann::json& o = object_at(j, "toolchain", path, json_path);
  Toolchain t;
  for (const auto& [k, v] : o.items()) {
    if (!v.is_string()) throw InputError(path, json_path + "/toolchain/" + k, k, "not a string");
    t[k] = v.get<std::string>();
  }
  return t;
}

nlohmann::json instruction_counts_to_json(const InstructionCounts& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, c] : counts)
    j[name] = {{"iterations", c.iterations}, {"per_iteration", c.per_iteration}};
  return j;
}

InstructionCounts instruction_counts_from_json(const nlohmann::json& j, const std::string& path,
                                               const std::string& json_path) {
  const nlohmann::json& o = object_at(j, "instructions", path, json_path);
  InstructionCounts counts;
  for (const auto& [name, v] : o.items()) {
    const std::string at = json_path + "/instructions/" + name;
    if (!v.is_object() || !v.contains("iterations") || !v["iterations"].is_number_integer() ||
        v["iterations"].get<std::int64_t>() < 1)
      throw InputError(path, at + "/iterations", "iterations", "missing or not a positive integer");
    if (!v.contains("per_iteration"))
      throw InputError(path, at + "/per_iteration", "per_iteration", "missing");
    counts[name] = {
        v["iterations"].get<std::int64_t>(),
        positive_number(v["per_iteration"], path, at + "/per_iteration", "per_iteration")};
  }
  return counts;
}

nlohmann::json baselines_to_json(const LatencyBaselines& all) {
  nlohmann::json list = nlohmann::json::array();
  for (const LatencyBaseline& b : all) {
    nlohmann::json times = nlohmann::json::object();
    for (const auto& [name, ns] : b.times) times[name] = ns;
    list.push_back({{"toolchain", toolchain_to_json(b.toolchain)},
                    {"machine", b.machine},
                    {"instructions", instruction_counts_to_json(b.instructions)},
                    {"times", std::move(times)}});
  }
  return {{"unit",
           "instructions: per iteration under Callgrind, fixed iterations; times: median CPU ns "
           "per iteration, compared as ratios to the calibration"},
          {"calibration", kCalibrationBenchmark},
          {"baselines", std::move(list)}};
}

LatencyBaselines baselines_from_json(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object() || !j.contains("baselines") || !j["baselines"].is_array())
    throw InputError(path, "/baselines", "baselines", "missing or not an array");
  LatencyBaselines all;
  for (std::size_t i = 0; i < j["baselines"].size(); ++i) {
    const nlohmann::json& b = j["baselines"][i];
    const std::string at = "/baselines/" + std::to_string(i);
    LatencyBaseline base;
    base.toolchain = toolchain_from_json(b, path, at);
    if (b.contains("machine") && b["machine"].is_string()) base.machine = b["machine"];
    base.instructions = instruction_counts_from_json(b, path, at);
    base.times = timings_from_json(object_at(b, "times", path, at), path, at + "/times");
    all.push_back(std::move(base));
  }
  return all;
}

LatencyReport compare_latency(const InstructionCounts& baseline, const InstructionCounts& now,
                              const Timings& time_baseline, const Timings& times,
                              double tolerance) {
  LatencyReport report;
  report.tolerance = tolerance;
  if (const auto cal = times.find(kCalibrationBenchmark); cal != times.end())
    report.calibration_ns = cal->second;
  std::map<std::string, int> names;
  for (const auto& [name, c] : baseline) names[name];
  for (const auto& [name, c] : now) names[name];
  for (const auto& [name, unused] : names) {
    const auto b = baseline.find(name), n = now.find(name);
    LatencyRow row = row_of(name, b == baseline.end() ? nullptr : &b->second,
                            n == now.end() ? nullptr : &n->second, tolerance);
    const double base_ratio = time_ratio(time_baseline, name), ratio = time_ratio(times, name);
    if (base_ratio > 0 && ratio > 0) row.time_factor = ratio / base_ratio;
    report.rows.push_back(std::move(row));
  }
  // Slowest first; rows without a ratio (new, missing) last, by name.
  std::stable_sort(report.rows.begin(), report.rows.end(),
                   [](const LatencyRow& a, const LatencyRow& b) {
                     return a.instruction_ratio > b.instruction_ratio;
                   });
  return report;
}

SelfTestResult check_self_test(const InstructionCounts& baseline, const InstructionCounts& now,
                               const InstructionCounts& extra, double tolerance) {
  InstructionCounts with_extra = now;
  for (const auto& [name, c] : extra) with_extra[name] = c;
  const LatencyReport report = compare_latency(baseline, with_extra, {}, {}, tolerance);
  SelfTestResult result;
  result.failing = report.failing();
  // Expected: what fails without the extra work (a real regression, if any), plus the
  // benchmarks of `extra`.
  std::vector<std::string> expected = compare_latency(baseline, now, {}, {}, tolerance).failing();
  for (const auto& [name, c] : extra) expected.push_back(name);
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  std::vector<std::string> failing_sorted = result.failing;
  std::sort(failing_sorted.begin(), failing_sorted.end());
  result.caught = !extra.empty() && failing_sorted == expected;
  for (const LatencyRow& r : report.rows)
    if (extra.count(r.name)) result.rows.push_back(r);
  return result;
}

std::string format_latency_report(const LatencyReport& r) {
  std::size_t width = 10;
  for (const auto& row : r.rows) width = std::max(width, row.name.size());
  std::string s = fmt::format(
      "a benchmark fails when it needs more than {:.1f} % more instructions per iteration than "
      "its baseline; times (ratio to the calibration{}, over the baseline's) are shown, never "
      "gated\n",
      100 * r.tolerance,
      r.calibration_ns > 0 ? fmt::format(", {:.1f} ns in this run", r.calibration_ns) : "");
  s += fmt::format("{:<{}}  {:>14}  {:>14}  {:>8}  {:>6}  {}\n", "benchmark", width,
                   "instr baseline", "instr now", "ratio", "time", "status");
  const auto number = [](double v, int precision) {
    return v > 0 ? fmt::format("{:.{}f}", v, precision) : std::string("-");
  };
  for (const auto& row : r.rows)
    s += fmt::format("{:<{}}  {:>14}  {:>14}  {:>8}  {:>6}  {}\n", row.name, width,
                     number(row.baseline_instructions, 1), number(row.instructions, 1),
                     number(row.instruction_ratio, 4), number(row.time_factor, 2), row.status);
  return s;
}

}  // namespace motbench
