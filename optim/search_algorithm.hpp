#pragma once
// SearchAlgorithm: a study's optimiser by name — one of NLopt's derivative-free algorithms
// (LN_COBYLA, LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, GN_ESCH,
// GN_MLSL_LDS) or the built-in RANDOM and SOBOL searches.

#include <nlopt.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace motbench {

struct SearchAlgorithm {
  enum class Kind { Nlopt, Random, Sobol };
  std::string name;
  Kind kind = Kind::Sobol;
  nlopt::algorithm nlopt_id = nlopt::GN_DIRECT_L;
  bool local = false;               // starts from a point and converges to a local optimum
  bool stochastic = false;          // depends on the seed
  bool needs_local = false;         // GN_MLSL_LDS: runs a local optimiser from its sample points
  bool min_two_dimensions = false;  // LN_BOBYQA's quadratic model needs n >= 2
};

// Throws InputError naming the setting's `field` ("algorithm", "local_algorithm") and listing the
// known names.
SearchAlgorithm parse_search_algorithm(std::string_view name, const std::string& field);
std::vector<std::string> search_algorithm_names();

}  // namespace motbench
