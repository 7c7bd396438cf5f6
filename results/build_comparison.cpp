#include "results/build_comparison.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "results/mann_whitney_u.hpp"

namespace motbench {

namespace {

constexpr double kAlpha = 0.05;
constexpr std::size_t kMinimumRuns = 2;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

const std::vector<double>& runs_of(const std::map<std::string, std::vector<double>>& m,
                                   const std::string& name) {
  static const std::vector<double> none;
  const auto it = m.find(name);
  return it == m.end() ? none : it->second;
}

TimeChange time_change(const std::vector<double>& base, const std::vector<double>& head) {
  TimeChange t{median(base), median(head), 1, base.size(), head.size()};
  if (base.size() >= kMinimumRuns && head.size() >= kMinimumRuns)
    t.p_value = mann_whitney_u(base, head).p_value;
  return t;
}

double relative_change(double base, double head) {
  return base > 0 && head > 0 ? head / base - 1 : 0;
}

std::string percent(double change, bool known) {
  return known ? fmt::format("{:+.2f} %", 100 * change) : std::string("-");
}

std::string time_cells(const TimeChange& t) {
  const bool known = t.base_median > 0 && t.head_median > 0;
  const bool tested = t.base_runs >= kMinimumRuns && t.head_runs >= kMinimumRuns;
  return fmt::format("{:>9}  {:>6}  {:<3}", percent(t.change(), known),
                     tested ? fmt::format("{:.4f}", t.p_value) : std::string("-"),
                     t.significant() ? "yes" : "no");
}

}  // namespace

double TimeChange::change() const {
  return relative_change(base_median, head_median);
}

bool TimeChange::significant() const {
  return base_runs >= kMinimumRuns && head_runs >= kMinimumRuns && p_value < kAlpha;
}

double BuildComparisonRow::instruction_change() const {
  return relative_change(base_instructions, head_instructions);
}

std::vector<BuildComparisonRow> compare_builds(const BuildRuns& base, const BuildRuns& head) {
  std::map<std::string, int> names;
  for (const BuildRuns* side : {&base, &head}) {
    for (const auto& [name, c] : side->instructions) names[name];
    for (const auto& [name, runs] : side->wall_ns) names[name];
  }
  std::vector<BuildComparisonRow> rows;
  for (const auto& [name, unused] : names) {
    BuildComparisonRow row;
    row.name = name;
    if (const auto it = base.instructions.find(name); it != base.instructions.end())
      row.base_instructions = it->second.per_iteration;
    if (const auto it = head.instructions.find(name); it != head.instructions.end())
      row.head_instructions = it->second.per_iteration;
    row.wall = time_change(runs_of(base.wall_ns, name), runs_of(head.wall_ns, name));
    row.cpu = time_change(runs_of(base.cpu_ns, name), runs_of(head.cpu_ns, name));
    rows.push_back(std::move(row));
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return a.instruction_change() > b.instruction_change();
  });
  return rows;
}

std::string format_build_comparison(const std::vector<BuildComparisonRow>& rows) {
  std::size_t width = 10, base_runs = 0, head_runs = 0;
  for (const auto& r : rows) {
    width = std::max(width, r.name.size());
    base_runs = std::max(base_runs, r.wall.base_runs);
    head_runs = std::max(head_runs, r.wall.head_runs);
  }
  std::string s = fmt::format(
      "head against base: instructions per iteration (Callgrind) and median times over {} vs {} "
      "interleaved runs; p: two-sided Mann-Whitney U test, significant below {}\n",
      base_runs, head_runs, kAlpha);
  s += fmt::format(
      "{:<{}}  {:>14}  {:>14}  {:>9}  {:>10}  {:>10}  {:>9}  {:>6}  {:<3}  {:>9}  "
      "{:>6}  {:<3}\n",
      "benchmark", width, "instr base", "instr head", "instr", "wall base", "wall head", "wall",
      "p", "sig", "cpu", "p", "sig");
  const auto count = [](double v) { return v > 0 ? fmt::format("{:.1f}", v) : std::string("-"); };
  const auto ns = [](double v) {
    return v > 0 ? fmt::format("{:.4g} us", v / 1e3) : std::string("-");
  };
  for (const auto& r : rows)
    s += fmt::format(
        "{:<{}}  {:>14}  {:>14}  {:>9}  {:>10}  {:>10}  {}  {}\n", r.name, width,
        count(r.base_instructions), count(r.head_instructions),
        percent(r.instruction_change(), r.base_instructions > 0 && r.head_instructions > 0),
        ns(r.wall.base_median), ns(r.wall.head_median), time_cells(r.wall), time_cells(r.cpu));
  return s;
}

}  // namespace motbench
