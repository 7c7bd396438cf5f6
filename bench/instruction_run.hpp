#pragma once
// `motbench-bench --instructions=FILE`: runs the selected benchmarks under Callgrind, each for
// its fixed iterations with only its measured loop instrumented, and writes their instructions
// per iteration and this build's toolchain to FILE. With a self-test it then runs the
// benchmarks matching a regex again with that share of extra iterations inside the count.
#include <optional>
#include <string>

namespace motbench::bench {

struct SelfTest {
  std::string filter;  // benchmarks (Google Benchmark filter regex)
  double percent = 0;  // extra work in their measured loops
};
// "REGEX:PERCENT"; throws std::invalid_argument.
SelfTest parse_self_test(const std::string& text);

struct InstructionRun {
  std::string output;       // the counts file
  std::string dump_prefix;  // Valgrind's --callgrind-out-file
  std::optional<SelfTest> self_test;
};

// Runs benchmark::RunSpecifiedBenchmarks (flags already parsed); returns the exit code.
int run_instruction_count(const InstructionRun& run);

}  // namespace motbench::bench
