#pragma once
// Runs the motbench executable for end-to-end tests of the command line: exit code, stdout and
// stderr of one call.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/paths.hpp"
#include "support/temp_folder.hpp"

namespace motbench::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `arguments` is appended to the executable's path as written (quote where needed); `launcher`
// (e.g. "mpirun -n 2") is put before it.
inline CommandResult run_motbench(const std::string& arguments, const std::string& launcher = "") {
  const TempFolder capture("cli_output");
  const std::string command = launcher + " '" + motbench_exe() + "' " + arguments + " >" +
                              capture.file("out") + " 2>" + capture.file("err");
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_whole_file(capture.file("out"));
  r.err = read_whole_file(capture.file("err"));
  return r;
}

// Whether `text` (a command's output) holds `part`.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace motbench::test
