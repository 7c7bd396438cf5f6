#pragma once
// `motbench-bench --latency-compare=DIR`: the report of `ci/latency-check --against REF`. DIR/base
// and DIR/head each hold the instruction counts of one build (instructions.json, when that
// build can count them) and its timed runs (times-*.json, Google Benchmark's JSON output, one
// repetition of every benchmark per run, the runs of both builds interleaved). Per benchmark it
// prints the change of instructions and of the median CPU time, with the p-value of a
// two-sided Mann-Whitney U test over the runs, as Google Benchmark's tools/compare.py does.
#include <string>

namespace motbench::bench {

int run_latency_compare(const std::string& dir);

}  // namespace motbench::bench
