#include "core/io/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

extern char** environ;

namespace motbench {

std::string ProcessOutcome::describe(double timeout_s) const {
  if (!started) return "could not start: " + error;
  if (timed_out) return fmt::format("timed out after {} s (killed)", timeout_s);
  if (exit_code) return fmt::format("exit code {}", *exit_code);
  if (signal) return fmt::format("killed by signal {} ({})", *signal, strsignal(*signal));
  return "ended for an unknown reason";
}

namespace {

// posix_spawn file actions that start the child in the working directory and point stdin at
// /dev/null and stdout / stderr at the files.
class Redirections {
 public:
  explicit Redirections(const ProcessRequest& r) {
    posix_spawn_file_actions_init(&actions_);
    const int flags = O_WRONLY | O_CREAT | O_TRUNC;
    posix_spawn_file_actions_addopen(&actions_, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions_, 1, target(r.stdout_path), flags, 0644);
    posix_spawn_file_actions_addopen(&actions_, 2, target(r.stderr_path), flags, 0644);
    // A glibc extension (since 2.29, every supported Debian): the child starts in the folder.
    if (!r.working_directory.empty())
      posix_spawn_file_actions_addchdir_np(&actions_, r.working_directory.c_str());
  }
  ~Redirections() { posix_spawn_file_actions_destroy(&actions_); }
  Redirections(const Redirections&) = delete;
  Redirections& operator=(const Redirections&) = delete;
  const posix_spawn_file_actions_t* get() const { return &actions_; }

 private:
  static const char* target(const std::string& path) {
    return path.empty() ? "/dev/null" : path.c_str();
  }
  posix_spawn_file_actions_t actions_;
};

// The child in its own process group, so that a timeout kills everything it started.
class OwnProcessGroup {
 public:
  OwnProcessGroup() {
    posix_spawnattr_init(&attr_);
    posix_spawnattr_setflags(&attr_, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr_, 0);
  }
  ~OwnProcessGroup() { posix_spawnattr_destroy(&attr_); }
  OwnProcessGroup(const OwnProcessGroup&) = delete;
  OwnProcessGroup& operator=(const OwnProcessGroup&) = delete;
  const posix_spawnattr_t* get() const { return &attr_; }

 private:
  posix_spawnattr_t attr_;
};

void record_status(int status, ProcessOutcome& out) {
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
}

}  // namespace

ProcessOutcome run_child_process(const ProcessRequest& request) {
  using Clock = std::chrono::steady_clock;
  ProcessOutcome out;
  if (request.argv.empty()) {
    out.error = "empty command";
    return out;
  }
  std::vector<char*> argv;
  for (const std::string& a : request.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Redirections redirections(request);
  OwnProcessGroup group;
  const auto start = Clock::now();
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], redirections.get(), group.get(), argv.data(), environ);
  if (rc != 0) {
    out.error = fmt::format("{}: {}", request.argv[0], std::strerror(rc));
    return out;
  }
  out.started = true;
  auto pause = std::chrono::microseconds(200);
  while (true) {
    int status = 0;
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      record_status(status, out);
      break;
    }
    if (done < 0 && errno != EINTR) {
      out.error = std::strerror(errno);
      break;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (request.timeout_s > 0 && elapsed >= request.timeout_s) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      out.timed_out = true;
      record_status(status, out);
      break;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

std::string first_lines(const std::string& path, std::size_t max_lines) {
  std::ifstream in(path);
  std::string out, line;
  for (std::size_t n = 0; n < max_lines && std::getline(in, line); ++n)
    out += (n ? "\n" : "") + line;
  return out;
}

}  // namespace motbench
