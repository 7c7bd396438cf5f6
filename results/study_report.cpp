#include "results/study_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "optim/tuning_report.hpp"
#include "results/svg_chart.hpp"

namespace motbench {

namespace {

std::string page_head(const std::string& title) {
  return "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
         "<meta charset=\"utf-8\"/>\n<title>" +
         xml_escape(title) +
         "</title>\n<style>\nbody{font-family:sans-serif;margin:2em;max-width:1200px}"
         "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px "
         "8px;text-align:right}td:first-child,th:first-child{text-align:left}"
         ".plots{display:flex;flex-wrap:wrap;gap:8px}td.text{text-align:left}\n"
         "</style>\n</head>\n<body>\n<h1>" +
         xml_escape(title) + "</h1>\n";
}

// A small scatter plot of a parameter's values against the score; the best point in red.
std::string scatter_svg(const std::string& title, const std::vector<double>& x,
                        const std::vector<double>& y, std::size_t best) {
  constexpr double W = 280, H = 190, L = 44, R = 10, T = 22, B = 30;
  auto span = [](const std::vector<double>& v) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double a : v)
      if (std::isfinite(a)) lo = std::min(lo, a), hi = std::max(hi, a);
    if (!(hi > lo)) lo -= 0.5, hi += 0.5;
    return std::pair{lo, hi};
  };
  // Pairs, not structured bindings: clang 14 (the asan preset) cannot capture those.
  const std::pair<double, double> xs = span(x), ys = span(y);
  auto px = [&](double v) { return L + (v - xs.first) / (xs.second - xs.first) * (W - L - R); };
  auto py = [&](double v) { return H - B - (v - ys.first) / (ys.second - ys.first) * (H - T - B); };
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"scatter\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\"><rect x=\"{2}\" y=\"{3}\" width=\"{4}\" height=\"{5}\" "
      "fill=\"#fafafa\" stroke=\"#999\"/><text x=\"{2}\" y=\"15\" font-size=\"12\">{6}</text>",
      W, H, L, T, W - L - R, H - T - B, xml_escape(title));
  s += fmt::format(
      "<text x=\"{}\" y=\"{}\" font-size=\"10\">{:.4g}</text><text x=\"{}\" y=\"{}\" "
      "font-size=\"10\" text-anchor=\"end\">{:.4g}</text><text x=\"2\" y=\"{}\" "
      "font-size=\"10\">{:.3g}</text><text x=\"2\" y=\"{}\" font-size=\"10\">{:.3g}</text>",
      L, H - 12, xs.first, W - R, H - 12, xs.second, H - B, ys.first, T + 10, ys.second);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    s += fmt::format(
        "<circle class=\"point\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{}\" fill=\"{}\" "
        "fill-opacity=\"0.6\"/>",
        px(x[i]), py(y[i]), i == best ? 4 : 2.5, i == best ? "#d73027" : "#4575b4");
  }
  return s + "</svg>\n";
}

std::string scores_row(const std::string& label, const Scores& s) {
  std::string row = "<tr><td>" + xml_escape(label) + "</td>";
  for (Metric m : all_metrics())
    row += s.has(m) ? fmt::format("<td>{:.4f}</td>", s.get(m)) : std::string("<td></td>");
  return row + "</tr>\n";
}

std::string scores_table(const TuningOutcome& o) {
  std::string s = "<table>\n<tr><th>scores</th>";
  for (Metric m : all_metrics()) s += "<th>" + xml_escape(std::string(metric_name(m))) + "</th>";
  s += "</tr>\n" + scores_row("train, default", o.train_default) +
       scores_row("train, tuned", o.train_tuned);
  if (o.holdout_default && o.holdout_tuned)
    s += scores_row("held out, default", *o.holdout_default) +
         scores_row("held out, tuned", *o.holdout_tuned);
  return s + "</table>\n";
}

std::string parameters_table(const TuningOutcome& o) {
  std::string s =
      "<table>\n<tr><th>parameter</th><th>bounds</th><th>default</th><th>tuned</th></tr>\n";
  const auto& params = o.space.parameters();
  for (std::size_t p = 0; p < params.size(); ++p)
    s += fmt::format("<tr><td>{}</td><td>[{:g}, {:g}]</td><td>{:.6g}</td><td>{:.6g}</td></tr>\n",
                     xml_escape(params[p].name), params[p].lower, params[p].upper,
                     p < o.default_values.size() ? o.default_values[p] : NAN,
                     p < o.tuned_values.size() ? o.tuned_values[p] : NAN);
  return s + "</table>\n";
}

std::string class_section(const TuningOutcome& o) {
  const std::string metric(metric_name(o.settings.metric));
  std::string s = fmt::format(
      "<h2 id=\"class-{0}\">{0}</h2>\n<p>{1} evaluations ({2}, seed {3}), "
      "maximising {4} on {5} training sequences.</p>\n",
      xml_escape(o.cls), o.study.evaluations.size(), xml_escape(o.settings.algorithm),
      o.settings.seed, xml_escape(metric), o.train.size());
  s += scores_table(o) + parameters_table(o);
  const std::vector<double> best = best_so_far(o.study);
  LineChart convergence{
      "Convergence — " + o.cls, "evaluation", metric + " (best so far)", {}, {}, 0.0, 1.0};
  std::vector<double> all;
  for (std::size_t i = 0; i < best.size(); ++i) {
    convergence.x.push_back(static_cast<double>(i + 1));
    all.push_back(o.study.evaluations[i].objective);
  }
  convergence.series = {{"best so far", best}, {"evaluated", all}};
  const auto finite_max = std::max_element(best.begin(), best.end());
  if (finite_max != best.end() && *finite_max > 1) convergence.y_max = std::ceil(*finite_max);
  s += to_svg(convergence) + "<h3>Parameters against " + xml_escape(metric) +
       "</h3>\n<div class=\"plots\">\n";
  for (std::size_t p = 0; p < o.space.size(); ++p) {
    std::vector<double> x;
    for (const StudyEvaluation& e : o.study.evaluations) x.push_back(e.values.at(p));
    s += scatter_svg(o.space.parameters()[p].name, x, all, o.study.best);
  }
  return s + "</div>\n";
}

std::string combinations_table(const nlohmann::ordered_json& combinations,
                               const std::string& metric) {
  std::string s =
      "<table class=\"combinations\">\n<tr><th>#</th><th>candidate</th><th>components"
      "</th><th>train " +
      xml_escape(metric) + "</th><th>evaluations</th><th>rung</th></tr>\n";
  std::size_t rank = 0;
  for (const nlohmann::ordered_json& c : combinations) {
    std::string components;
    if (c.contains("components"))
      for (const auto& [stage, value] : c["components"].items())
        components += (components.empty() ? "" : ", ") + stage + ": " +
                      (value.is_string() ? value.get<std::string>() : value.dump());
    const nlohmann::ordered_json train = c.value("train", nlohmann::ordered_json::object());
    s += fmt::format(
        "<tr><td>{}</td><td class=\"text\">{}</td><td class=\"text\">{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td></tr>\n",
        ++rank, xml_escape(c.value("candidate", "")), xml_escape(components),
        train.contains(metric) && train[metric].is_number()
            ? fmt::format("{:.4f}", train[metric].get<double>())
            : std::string(),
        c.value("evaluations", 0), c.value("rung", 0));
  }
  return s + "</table>\n";
}

}  // namespace

std::string convergence_svg(const std::vector<TuningOutcome>& outcomes) {
  LineChart chart;
  chart.title = "Convergence: best " + std::string(metric_name(outcomes[0].settings.metric)) +
                " on the training split";
  chart.x_label = "evaluation";
  chart.y_label = std::string(metric_name(outcomes[0].settings.metric));
  std::size_t n = 1;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<Series> series;
  const auto add = [&](const std::string& name, std::vector<double> values) {
    for (double v : values) lo = std::min(lo, v), hi = std::max(hi, v);
    n = std::max(n, values.size());
    series.push_back({name, std::move(values)});
  };
  for (const auto& o : outcomes) {
    add(o.cls + " " + o.settings.algorithm, best_so_far(o.study));
    if (o.baseline) add(o.cls + " " + o.baseline->algorithm, best_so_far(o.baseline->study));
    const double d = o.train_default.get(o.settings.metric);
    add(o.cls + " defaults", std::vector<double>(2, d));
  }
  for (auto& s : series) {
    // A flat line across the whole chart for the defaults; NaN (a gap) after a study ended.
    const bool flat = s.name.ends_with(" defaults");
    const double last = s.values.back();
    s.values.resize(n, flat ? last : std::nan(""));
  }
  for (std::size_t i = 0; i < n; ++i) chart.x.push_back(static_cast<double>(i + 1));
  chart.series = std::move(series);
  const double margin = std::max(0.01, (hi - lo) * 0.1);
  chart.y_min = std::max(0.0, lo - margin);
  chart.y_max = std::min(1.0, hi + margin);
  if (chart.y_max <= chart.y_min) chart.y_max = chart.y_min + 0.01;
  return to_svg(chart);
}

std::string tuning_report_html(const std::vector<TuningOutcome>& outcomes) {
  std::string title = "motbench tune";
  if (!outcomes.empty()) title += ": " + outcomes.front().preset;
  std::string s = page_head(title);
  for (const TuningOutcome& o : outcomes) s += class_section(o);
  return s + "</body>\n</html>\n";
}

std::string pipeline_report_html(const nlohmann::ordered_json& study) {
  const std::string metric = study.value("metric", "HOTA");
  std::string s = page_head("motbench tune --search pipeline");
  s += "<p>" + xml_escape(study.value("method", "")) + "</p>\n";
  if (!study.contains("classes")) return s + "</body>\n</html>\n";
  for (const auto& [cls, c] : study["classes"].items()) {
    s += "<h2 id=\"class-" + xml_escape(cls) + "\">" + xml_escape(cls) + "</h2>\n";
    const nlohmann::ordered_json combinations =
        c.value("combinations", nlohmann::ordered_json::array());
    BarChart bars{
        "Training " + metric + " of the best 20 combinations (# as in the table) — " + cls,
        metric,
        {},
        {{"train", {}}},
        1.0};
    for (const nlohmann::ordered_json& k : combinations) {
      if (bars.categories.size() == 20) break;
      const nlohmann::ordered_json train = k.value("train", nlohmann::ordered_json::object());
      // Ranks, not the long candidate names, fit under the bars; the table names them.
      bars.categories.push_back(fmt::format("#{}", bars.categories.size() + 1));
      bars.series[0].values.push_back(
          train.contains(metric) && train[metric].is_number() ? train[metric].get<double>() : NAN);
    }
    if (!bars.categories.empty()) s += to_svg(bars);
    s += combinations_table(combinations, metric);
  }
  return s + "</body>\n</html>\n";
}

}  // namespace motbench
