#pragma once
// What an instruction count depends on besides the code: the compiler and its flags, the C++
// and C libraries, Eigen, Google Benchmark (its loop) and Valgrind. The gate compares counts
// only with a baseline of the same toolchain; a new compiler changes them without a regression.
#include <string>

#include "results/latency_report.hpp"

namespace motbench::bench {

Toolchain this_toolchain();
// The CPU's model name from /proc/cpuinfo ("unknown" elsewhere); times depend on it.
std::string this_machine();

}  // namespace motbench::bench
