#pragma once
// InputError: bad input found while reading a file, naming the file, the line (or JSON path)
// and the field, so the CLI can print one clear line and exit 2.

#include <stdexcept>
#include <string>

namespace motbench {

class InputError : public std::runtime_error {
 public:
  // `where` is a line number ("12"), a JSON path ("/tracker/min_hits") or empty.
  InputError(std::string file, std::string where, std::string field, const std::string& what);

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& field() const { return field_; }
  // What is wrong, without the file, place and field.
  const std::string& message() const { return message_; }

 private:
  std::string file_, where_, field_, message_;
};

}  // namespace motbench
