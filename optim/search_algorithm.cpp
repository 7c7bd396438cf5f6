#include "optim/search_algorithm.hpp"

#include "core/io/input_error.hpp"

namespace motbench {

namespace {

using Kind = SearchAlgorithm::Kind;

const std::vector<SearchAlgorithm>& catalogue() {
  static const std::vector<SearchAlgorithm> all = {
      {"LN_COBYLA", Kind::Nlopt, nlopt::LN_COBYLA, true, false, false, false},
      {"LN_BOBYQA", Kind::Nlopt, nlopt::LN_BOBYQA, true, false, false, true},
      {"LN_NELDERMEAD", Kind::Nlopt, nlopt::LN_NELDERMEAD, true, false, false, false},
      {"LN_SBPLX", Kind::Nlopt, nlopt::LN_SBPLX, true, false, false, false},
      {"GN_DIRECT_L", Kind::Nlopt, nlopt::GN_DIRECT_L, false, false, false, false},
      {"GN_CRS2_LM", Kind::Nlopt, nlopt::GN_CRS2_LM, false, true, false, false},
      {"GN_ISRES", Kind::Nlopt, nlopt::GN_ISRES, false, true, false, false},
      {"GN_ESCH", Kind::Nlopt, nlopt::GN_ESCH, false, true, false, false},
      {"GN_MLSL_LDS", Kind::Nlopt, nlopt::GN_MLSL_LDS, false, true, true, false},
      {"RANDOM", Kind::Random, nlopt::GN_DIRECT_L, false, true, false, false},
      {"SOBOL", Kind::Sobol, nlopt::GN_DIRECT_L, false, true, false, false},
  };
  return all;
}

}  // namespace

std::vector<std::string> search_algorithm_names() {
  std::vector<std::string> names;
  for (const auto& a : catalogue()) names.push_back(a.name);
  return names;
}

SearchAlgorithm parse_search_algorithm(std::string_view name, const std::string& field) {
  for (const auto& a : catalogue())
    if (a.name == name) return a;
  std::string known;
  for (const auto& n : search_algorithm_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("", "", field,
                   "unknown algorithm '" + std::string(name) + "' (expected one of " + known + ")");
}

}  // namespace motbench
