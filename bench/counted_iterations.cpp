#include "bench/counted_iterations.hpp"

#include <utility>
#include <vector>

namespace motbench::bench {

namespace {

// Filled during static initialisation by the BENCHMARK registrations, hence a function-local.
std::vector<std::pair<benchmark::internal::Benchmark*, benchmark::IterationCount>>& registry() {
  static std::vector<std::pair<benchmark::internal::Benchmark*, benchmark::IterationCount>> r;
  return r;
}

}  // namespace

void register_counted(benchmark::internal::Benchmark* family, benchmark::IterationCount n) {
  registry().emplace_back(family, n);
}

void fix_counted_iterations() {
  for (const auto& [family, n] : registry()) family->Iterations(n);
}

}  // namespace motbench::bench
