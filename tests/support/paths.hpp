#pragma once
// Where tests find the real data and the reference outputs: MOTBENCH_DATA (data) or
// ../shared/data and ../shared/reference beside the source tree. Tests that need them call
// MOTBENCH_REQUIRE_DIR, which skips with a message when the folder is absent.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace motbench::test {

inline std::string shared_dir() {
  return std::string(MOTBENCH_SOURCE_DIR) + "/../shared";
}

inline std::string data_dir() {
  if (const char* env = std::getenv("MOTBENCH_DATA"); env && *env) return env;
  return shared_dir() + "/data";
}

inline std::string reference_dir() {
  return shared_dir() + "/reference";
}

// The motbench executable, for end-to-end tests of the command line.
inline std::string motbench_exe() {
  if (const char* env = std::getenv("MOTBENCH_EXE"); env && *env) return env;
  return std::string(MOTBENCH_BINARY_DIR) + "/cli/motbench";
}

// The test suite's own external tracker program (tests/programs/external_tracker.cpp).
inline std::string external_tracker_exe() {
  return MOTBENCH_EXTERNAL_TRACKER;
}

}  // namespace motbench::test

#define MOTBENCH_REQUIRE_DIR(path)                                                 \
  do {                                                                             \
    if (!std::filesystem::is_directory(path))                                      \
      GTEST_SKIP() << "skipped: " << (path) << " is absent (set MOTBENCH_DATA or " \
                   << "place the shared data beside the source tree)";             \
  } while (0)
