#include "bench/latency_compare.hpp"

namespace motbench::bench {

int run_latency_compare(const std::string&) {
  return 2;
}

}  // namespace motbench::bench
