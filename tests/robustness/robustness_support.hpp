#pragma once
// Helpers of the robustness tests: a temporary folder per test (support/temp_folder.hpp), and
// the check that a reader refused bad input with one InputError naming the file, the line (or
// JSON path) and the field.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/io/input_error.hpp"
#include "support/temp_folder.hpp"

namespace motbench::test {

// `read` must throw InputError naming `file`, `where` (a line number or a JSON path; empty
// for problems of the whole file) and `field` (empty: none), with `text` in the message.
inline void expect_named_error(const std::function<void()>& read, const std::string& file,
                               const std::string& where, const std::string& field,
                               const std::string& text) {
  try {
    read();
    ADD_FAILURE() << "accepted silently; expected an error in " << file << " at '" << where
                  << "', field '" << field << "'";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.file(), file) << message;
    EXPECT_EQ(e.where(), where) << message;
    EXPECT_EQ(e.field(), field) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    // The message itself names all three, as the CLI prints nothing else.
    EXPECT_EQ(message.rfind(file, 0), 0u) << message;
    if (!where.empty()) {
      const std::string located = file + (where[0] == '/' ? " at " : ":") + where;
      EXPECT_NE(message.find(located), std::string::npos) << message << " lacks " << located;
    }
    if (!field.empty()) {
      EXPECT_NE(message.find("field '" + field + "'"), std::string::npos) << message;
    }
    EXPECT_NE(message.find(text), std::string::npos) << message << " lacks '" << text << "'";
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a " << typeid(e).name() << " instead of InputError: " << e.what();
  }
}

}  // namespace motbench::test
