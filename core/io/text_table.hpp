#pragma once
// TextTable: reads a whitespace- or comma-separated text file line by line and parses its
// columns as numbers with errors that name the file, the line and the column's name.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/input_error.hpp"

namespace motbench {

class TextTable {
 public:
  // `separator` is ',' for comma-separated files, ' ' for any run of blanks.
  TextTable(std::string path, std::string_view content, char separator);
  // The file at `path`, read chunk by chunk into one buffer as lines are asked for: a large
  // file is never held whole, and the buffer stays in cache. Throws InputError when the file
  // cannot be opened or read. `chunk_bytes` is the buffer's starting size (it grows only for a
  // longer line). Fields stay valid until the next call to next().
  static TextTable from_file(std::string path, char separator, std::size_t chunk_bytes = 1 << 16);
  TextTable(TextTable&&) noexcept;
  TextTable& operator=(TextTable&&) noexcept;
  ~TextTable();

  // Advances to the next non-empty line; false at the end.
  bool next();
  std::size_t line_number() const { return line_no_; }
  std::size_t columns() const { return num_fields_; }
  // Requires exactly `n` columns (or between n and m), else InputError. With the columns'
  // `names`, the error names the first missing column, or the first extra one ("column 19").
  void expect_columns(std::size_t n) const { expect_columns(n, n); }
  void expect_columns(std::size_t n, std::size_t m,
                      std::span<const std::string_view> names = {}) const;

  std::string_view text(std::size_t col) const;
  double number(std::size_t col, std::string_view name) const;  // finite double
  // Columns first … first + out.size() - 1 as numbers (names[k] names column first + k): one
  // call per row rather than per column, so the conversions overlap.
  void numbers(std::size_t first, std::span<double> out,
               std::span<const std::string_view> names) const;
  long integer(std::size_t col, std::string_view name) const;
  [[noreturn]] void fail(std::string_view name, const std::string& what) const;
  const std::string& path() const { return path_; }

 private:
  struct FileSource;
  // Moves the unread tail to the buffer's front and reads more of the file after it; false
  // when there is no file or nothing more to read.
  bool refill();
  void split_on_blanks(std::string_view line);
  void split_on_separator(std::string_view line);
  void add_field(std::string_view f) {
    if (num_fields_ == fields_.size()) grow_fields();
    fields_[num_fields_++] = f;
  }
  void grow_fields();
  std::string_view field(std::size_t col) const {  // std::out_of_range past the last column
    if (col >= num_fields_) column_out_of_range(col);
    return fields_[col];
  }
  [[noreturn]] void column_out_of_range(std::size_t col) const;

  std::string path_;
  std::string_view content_;
  char sep_;
  std::size_t pos_ = 0;
  std::size_t line_no_ = 0;
  std::vector<std::string_view> fields_;  // the line's fields are the first num_fields_
  std::size_t num_fields_ = 0;
  std::unique_ptr<FileSource> file_;  // only for from_file
};

}  // namespace motbench
