#include "bench/toolchain.hpp"

#include <gnu/libc-version.h>

#include <Eigen/Core>
#include <fstream>
#include <string>

#include "bench/callgrind.hpp"

namespace motbench::bench {

namespace {

std::string standard_library() {
#if defined(_LIBCPP_VERSION)
  return "libc++ " + std::to_string(_LIBCPP_VERSION);
#elif defined(__GLIBCXX__)
  return "libstdc++ " + std::to_string(_GLIBCXX_RELEASE) + " (" + std::to_string(__GLIBCXX__) + ")";
#else
  return "unknown";
#endif
}

}  // namespace

Toolchain this_toolchain() {
  return {
      {"compiler", MOTBENCH_CXX_COMPILER},
      {"flags", MOTBENCH_CXX_FLAGS},
      {"c++ library", standard_library()},
      {"glibc", gnu_get_libc_version()},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"google benchmark", MOTBENCH_BENCHMARK_VERSION},
      {"valgrind", callgrind::header_version()},
  };
}

std::string this_machine() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("model name")) {
      const auto colon = line.find(':');
      if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2);
    }
  return "unknown";
}

}  // namespace motbench::bench
