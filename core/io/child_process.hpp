#pragma once
// ChildProcess: runs a program (argv, no shell) with its standard output and error sent to
// files, waits at most a timeout, and on timeout kills it with its whole process group, so an
// external tracker that starts helpers (python, a shell) leaves nothing running.

#include <optional>
#include <string>
#include <vector>

namespace motbench {

struct ProcessOutcome {
  bool started = false;          // false: the program could not be executed (see `error`)
  bool timed_out = false;        // killed after the timeout
  std::optional<int> exit_code;  // set when it exited normally
  std::optional<int> signal;     // set when a signal ended it (SIGKILL after a timeout)
  std::string error;             // why it did not start (strerror of exec)
  double seconds = 0;            // wall time

  bool succeeded() const { return exit_code && *exit_code == 0; }
  // "exit code 3", "killed by signal 11", "timed out after 2 s", "could not start: ..."
  std::string describe(double timeout_s) const;
};

struct ProcessRequest {
  std::vector<std::string> argv;         // argv[0] is looked up in PATH when it has no '/'
  std::string working_directory;         // empty: the current one
  std::string stdout_path, stderr_path;  // empty: /dev/null
  double timeout_s = 0;                  // <= 0: no limit
};

ProcessOutcome run_child_process(const ProcessRequest& request);

// The first `max_lines` lines of a text file (empty when missing), for error messages.
std::string first_lines(const std::string& path, std::size_t max_lines);

}  // namespace motbench
