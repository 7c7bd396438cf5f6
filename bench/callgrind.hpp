#pragma once
// Callgrind's client requests, for the instruction count of the latency gate. The bench binary
// builds without Valgrind's headers (Debian's `valgrind` package ships them); then
// callgrind_available() is false and the requests do nothing.
#include <string>

namespace motbench::bench::callgrind {

// True when built with <valgrind/callgrind.h> and running under Valgrind now.
bool available();
// Valgrind's version the headers came with ("3.19"), or "none".
std::string header_version();

// With --instr-atstart=no, instructions count only between these two.
void start_instrumentation();
void stop_instrumentation();

// Writes the costs counted since the previous dump to the next dump file (`PREFIX.1`, `.2`, ...,
// where PREFIX is Valgrind's --callgrind-out-file) and clears them; `reason` is recorded there.
void dump_stats(const std::string& reason);

// The instruction total of one dump file (its "totals:" line); throws InputError.
double read_dump_totals(const std::string& path);

}  // namespace motbench::bench::callgrind
