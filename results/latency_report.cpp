#include "results/latency_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "core/io/input_error.hpp"

namespace motbench {

namespace {

double calibration_of(const Timings& t, const char* side) {
  const auto it = t.find(kCalibrationBenchmark);
  if (it == t.end() || !(it->second > 0))
    throw std::invalid_argument(std::string("no calibration timing in the ") + side);
  return it->second;
}

}  // namespace

bool LatencyReport::passed() const {
  return std::none_of(rows.begin(), rows.end(),
                      [](const LatencyRow& r) { return r.status == "SLOWER"; });
}

LatencyReport compare_latency(const Timings& baseline, const Timings& current, double tolerance) {
  const double cal_now = calibration_of(current, "current run");
  const auto cal_base = baseline.find(kCalibrationBenchmark);
  const double base_cal = cal_base == baseline.end() ? 0.0 : cal_base->second;
  LatencyReport report;
  report.calibration_ns = cal_now;
  for (const auto& [name, ns] : current) {
    if (name == kCalibrationBenchmark) continue;
    LatencyRow row{name, 0, ns / cal_now, 0, "new"};
    if (const auto it = baseline.find(name); it != baseline.end() && base_cal > 0) {
      row.baseline_ratio = it->second / base_cal;
      row.factor = row.ratio / row.baseline_ratio;
      row.status = row.factor > tolerance ? "SLOWER" : "ok";
    }
    report.rows.push_back(row);
  }
  for (const auto& [name, ns] : baseline) {
    if (name == kCalibrationBenchmark || current.count(name)) continue;
    report.rows.push_back(LatencyRow{name, base_cal > 0 ? ns / base_cal : 0, 0, 0, "missing"});
  }
  std::sort(report.rows.begin(), report.rows.end(),
            [](const LatencyRow& a, const LatencyRow& b) { return a.name < b.name; });
  return report;
}

Timings widen_baseline(const Timings& baseline, const Timings& current) {
  const double base_cal = calibration_of(baseline, "baseline");
  const double scale = base_cal / calibration_of(current, "current run");
  Timings out = baseline;
  for (const auto& [name, ns] : current) {
    if (name == kCalibrationBenchmark) continue;
    double& kept = out.try_emplace(name, 0.0).first->second;
    kept = std::max(kept, ns * scale);
  }
  return out;
}

nlohmann::json baseline_to_json(const Timings& t) {
  nlohmann::json bench = nlohmann::json::object();
  for (const auto& [name, ns] : t) bench[name] = ns;
  return {{"unit", "ns per iteration (median)"},
          {"calibration", kCalibrationBenchmark},
          {"benchmarks", std::move(bench)}};
}

Timings baseline_from_json(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object() || !j.contains("benchmarks") || !j["benchmarks"].is_object())
    throw InputError(path, "/benchmarks", "benchmarks", "missing or not an object");
  Timings t;
  for (const auto& [name, v] : j["benchmarks"].items()) {
    if (!v.is_number() || !(v.get<double>() > 0))
      throw InputError(path, "/benchmarks/" + name, name, "not a positive number");
    t[name] = v.get<double>();
  }
  return t;
}

std::string format_latency_report(const LatencyReport& r, double tolerance) {
  std::size_t width = 10;
  for (const auto& row : r.rows) width = std::max(width, row.name.size());
  std::string s = fmt::format(
      "calibration: {:.1f} ns; a benchmark fails when its ratio is more than {:.2f}x its baseline "
      "ratio\n",
      r.calibration_ns, tolerance);
  s += fmt::format("{:<{}}  {:>12}  {:>12}  {:>7}  {}\n", "benchmark", width, "baseline", "now",
                   "factor", "status");
  for (const auto& row : r.rows)
    s += fmt::format("{:<{}}  {:>12.5g}  {:>12.5g}  {:>7.3f}  {}\n", row.name, width,
                     row.baseline_ratio, row.ratio, row.factor, row.status);
  return s;
}

}  // namespace motbench
