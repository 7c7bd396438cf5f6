#include "bench/callgrind.hpp"

#include <sstream>

#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define MOTBENCH_HAVE_CALLGRIND 1
#else
#define MOTBENCH_HAVE_CALLGRIND 0
#endif

namespace motbench::bench::callgrind {

bool available() {
#if MOTBENCH_HAVE_CALLGRIND
  return RUNNING_ON_VALGRIND != 0;
#else
  return false;
#endif
}

std::string header_version() {
#if MOTBENCH_HAVE_CALLGRIND
  return std::to_string(__VALGRIND_MAJOR__) + "." + std::to_string(__VALGRIND_MINOR__);
#else
  return "none";
#endif
}

void start_instrumentation() {
#if MOTBENCH_HAVE_CALLGRIND
  CALLGRIND_START_INSTRUMENTATION;
#endif
}

void stop_instrumentation() {
#if MOTBENCH_HAVE_CALLGRIND
  CALLGRIND_STOP_INSTRUMENTATION;
#endif
}

void dump_stats(const std::string& reason) {
#if MOTBENCH_HAVE_CALLGRIND
  CALLGRIND_DUMP_STATS_AT(reason.c_str());
#else
  (void)reason;
#endif
}

double read_dump_totals(const std::string& path) {
  std::istringstream in(read_text_file(path));
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.starts_with("totals:")) continue;
    std::istringstream fields(line.substr(7));
    double total = -1;
    if (!(fields >> total) || total < 0)
      throw InputError(path, std::to_string(number), "totals", "not a non-negative count");
    return total;
  }
  throw InputError(path, "", "totals", "no totals line (not a Callgrind dump?)");
}

}  // namespace motbench::bench::callgrind
