#pragma once
// Table: a leaderboard as data — row labels (trackers), metric columns, values — written as
// Markdown (best value of each column in bold), CSV and JSON, so all three agree by
// construction.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace motbench {

struct Column {
  std::string name;              // "HOTA", "IDSW", ...
  bool higher_is_better = true;  // IDSW: lower is better
  bool percent = true;           // fractions shown as percentages with two decimals
};

struct Table {
  std::string title;
  std::string row_header = "tracker";
  std::vector<std::string> rows;
  std::vector<Column> columns;
  // values[row][column]; nullopt where a row has no value (e.g. no detections for a class).
  std::vector<std::vector<std::optional<double>>> values;
  // Per row: shown but never the best of a column (an offline tracker competes under other
  // rules). Empty: every row is ranked.
  std::vector<bool> unranked;

  // Index of the best ranked row of a column, or nothing when the column has no ranked value.
  // Ties: first row.
  std::optional<std::size_t> best_row(std::size_t column) const;
};

std::string to_markdown(const Table& t);
std::string to_csv(const Table& t);
nlohmann::json to_json(const Table& t);
// A CSV field, quoted when it holds a separator, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s);
// A value as shown in Markdown/CSV/HTML: percentages with two decimals, counts as integers.
std::string format_cell(const Column& c, const std::optional<double>& v);

}  // namespace motbench
