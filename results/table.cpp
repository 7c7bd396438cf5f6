#include "results/table.hpp"

#include <fmt/format.h>

#include <cmath>

namespace motbench {

std::optional<std::size_t> Table::best_row(std::size_t column) const {
  std::optional<std::size_t> best;
  for (std::size_t r = 0; r < values.size(); ++r) {
    const auto& v = values[r][column];
    if (!v || !std::isfinite(*v) || (r < unranked.size() && unranked[r])) continue;
    const bool better = !best || (columns[column].higher_is_better ? *v > *values[*best][column]
                                                                   : *v < *values[*best][column]);
    if (better) best = r;
  }
  return best;
}

std::string format_cell(const Column& c, const std::optional<double>& v) {
  if (!v) return "–";
  if (!std::isfinite(*v)) return "nan";
  return c.percent ? fmt::format("{:.2f}", 100.0 * *v) : fmt::format("{:.0f}", *v);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string to_markdown(const Table& t) {
  std::string s;
  if (!t.title.empty()) s += "### " + t.title + "\n\n";
  s += "| " + t.row_header + " |";
  std::string rule = "|---|";
  for (const auto& c : t.columns) {
    s += " " + c.name + (c.percent ? " %" : "") + " |";
    rule += "---:|";
  }
  s += "\n" + rule + "\n";
  std::vector<std::optional<std::size_t>> best(t.columns.size());
  for (std::size_t c = 0; c < t.columns.size(); ++c) best[c] = t.best_row(c);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    // A '|' in a label (a study folder's name) would end the cell.
    std::string label;
    for (char ch : t.rows[r]) label += ch == '|' ? std::string("\\|") : std::string(1, ch);
    s += "| " + label + " |";
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const std::string cell = format_cell(t.columns[c], t.values[r][c]);
      s += best[c] == r ? " **" + cell + "** |" : " " + cell + " |";
    }
    s += "\n";
  }
  return s;
}

std::string to_csv(const Table& t) {
  std::string s = csv_field(t.row_header);
  for (const auto& c : t.columns) s += "," + csv_field(c.name);
  s += "\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    s += csv_field(t.rows[r]);
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const auto& v = t.values[r][c];
      // CSV keeps full precision fractions (machine-readable); Markdown shows percentages.
      s += v ? fmt::format(",{:.17g}", *v) : std::string(",");
    }
    s += "\n";
  }
  return s;
}

nlohmann::json to_json(const Table& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    nlohmann::json row = {{t.row_header, t.rows[r]}};
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const auto& v = t.values[r][c];
      row[t.columns[c].name] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    }
    rows.push_back(std::move(row));
  }
  return {{"title", t.title}, {"rows", std::move(rows)}};
}

}  // namespace motbench
