#pragma once
// LatencyReport: compares benchmark timings with a committed baseline. Every figure is divided
// by a calibration benchmark measured in the same process, so a uniformly slower (or busier)
// machine does not look like a regression; a benchmark fails when its ratio exceeds the
// baseline ratio by more than the tolerance factor.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace motbench {

// Median time per iteration (ns) of each benchmark, by name, including the calibration.
using Timings = std::map<std::string, double>;

inline constexpr const char* kCalibrationBenchmark = "BM_Calibration";

struct LatencyRow {
  std::string name;
  double baseline_ratio = 0;  // baseline time / baseline calibration (0 when new)
  double ratio = 0;           // current time / current calibration (0 when missing now)
  double factor = 0;          // ratio / baseline_ratio
  std::string status;         // "ok", "SLOWER", "new", "missing"
};

struct LatencyReport {
  std::vector<LatencyRow> rows;
  double calibration_ns = 0;
  bool passed() const;
};

// Throws std::invalid_argument when `current` has no calibration timing.
LatencyReport compare_latency(const Timings& baseline, const Timings& current, double tolerance);

// The baseline widened by a run on another machine (or a slower run on this one): per benchmark
// the larger of its baseline ratio and the run's ratio, in the baseline's calibration units, so
// a machine whose kernels are not uniformly slower than the calibration's passes too. Benchmarks
// new in the run are added; throws std::invalid_argument when either side lacks a calibration.
Timings widen_baseline(const Timings& baseline, const Timings& current);

nlohmann::json baseline_to_json(const Timings& t);
Timings baseline_from_json(const nlohmann::json& j, const std::string& path);

// The table printed by the check: name, baseline ratio, current ratio, factor, status.
std::string format_latency_report(const LatencyReport& r, double tolerance);

}  // namespace motbench
