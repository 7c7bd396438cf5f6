#pragma once
// The error catalogue's pieces shared by the reader tests: a reader with a valid sample, one bad
// input with where its error must point, and the cases every KITTI tracking-format reader
// shares.

#include <functional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "robustness_support.hpp"

namespace motbench::test {

// A reader: how to call it on a file, and a small valid file for it.
struct Reader {
  std::string name;
  std::string file_name;
  std::function<void(const std::string& path)> read;
  std::string valid;
};

inline void PrintTo(const Reader& r, std::ostream* os) {
  *os << r.name;
}

inline const std::string kLabelRow =
    "0 1 Car 0 0 -1.5 100 150 200 250 1.5 1.6 3.9 2.0 1.7 20.0 -1.57";

// One bad input: the reader, the file content, and where the error must point.
struct BadInput {
  std::string reader;
  std::string kind;  // test name
  std::string content;
  std::string where, field, text;
};

inline std::ostream& operator<<(std::ostream& os, const BadInput& b) {
  return os << b.reader << "_" << b.kind;
}

inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("'" + from + "' not in '" + s + "'");
  return s.replace(at, from.size(), to);
}

// Where a JSON syntax error is reported: "byte N", N the 1-based position of the offending
// character; `offset` (0-based) equal to the length means the document was cut off.
inline std::string byte_at(std::size_t offset) {
  return "byte " + std::to_string(offset + 1);
}

// Row `row` with column `col` (0-based, blank-separated) set to `value`.
inline std::string with_column(const std::string& row, std::size_t col, const std::string& value) {
  std::vector<std::string> cols;
  std::istringstream in(row);
  for (std::string c; in >> c;) cols.push_back(c);
  cols.at(col) = value;
  std::string out;
  for (const auto& c : cols) out += (out.empty() ? "" : " ") + c;
  return out;
}
inline std::string without_column(const std::string& row, std::size_t col) {
  std::vector<std::string> cols;
  std::istringstream in(row);
  for (std::string c; in >> c;) cols.push_back(c);
  cols.erase(cols.begin() + static_cast<long>(col));
  std::string out;
  for (const auto& c : cols) out += (out.empty() ? "" : " ") + c;
  return out;
}

// The KITTI tracking-format cases. `row` has 17 columns, or 18 (score last) when `results`
// requires the score. The evaluator reads rows in any frame order, as TrackEval does.
inline std::vector<BadInput> tracking_format_cases(const std::string& name, const std::string& row,
                                                   bool results, bool ordered = true) {
  const std::string r2 = with_column(row, 1, "2");  // another object in frame 0
  std::vector<BadInput> c = {
      {name, "TruncatedLine", r2 + "\n" + row.substr(0, row.find(" 200")), "2", "x2", "missing"},
      {name, "MissingColumn", without_column(row, 12) + "\n", "1", results ? "score" : "rotation_y",
       "missing"},
      {name, "ExtraColumn", row + (results ? "" : " 0.9") + " 7\n", "1", "column 19",
       "unexpected extra column"},
      {name, "NonNumeric", with_column(row, 13, "abc") + "\n", "1", "x", "'abc' is not a number"},
      {name, "NaN", with_column(row, 10, "nan") + "\n", "1", "h", "not finite"},
      {name, "Inf", with_column(row, 15, "-inf") + "\n", "1", "z", "not finite"},
      {name, "NonIntegerFrame", with_column(row, 0, "0.5") + "\n", "1", "frame", "not an integer"},
      {name, "NegativeSize", with_column(row, 11, "-1.6") + "\n", "1", "w", "not positive"},
      {name, "ZeroSize", with_column(row, 12, "0") + "\n", "1", "l", "not positive"},
      {name, "FrameBeyondSequence", with_column(row, 0, "5") + "\n", "1", "frame", "frame 5"},
      {name, "NegativeFrame", with_column(row, 0, "-1") + "\n", "1", "frame", "negative"},
      {name, "UnknownClass", with_column(row, 2, "Spaceship") + "\n", "1", "type", "'Spaceship'"},
  };
  if (ordered)
    c.push_back({name, "FramesOutOfOrder",
                 with_column(row, 0, "3") + "\n" + with_column(r2, 0, "1") + "\n", "2", "frame",
                 "out of order"});
  if (name != "KittiResults")  // results read as detections drop the track id
    c.push_back({name, "DuplicateIdInFrame", row + "\n" + row + "\n", "2", "id", "twice"});
  return c;
}

// Writes the case's file and checks the reader's error.
inline void check_bad_input(const Reader& r, const BadInput& b) {
  TempFolder dir("bad_input");
  const std::string path = dir.write(r.file_name, b.content);
  expect_named_error([&] { r.read(path); }, path, b.where, b.field, b.text);
}

}  // namespace motbench::test
