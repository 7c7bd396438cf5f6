#pragma once
// A synthetic study objective with a known optimum, for testing the study engine without
// trackers: a real, a log-real and an integer parameter of a small JSON configuration.

#include <cmath>
#include <nlohmann/json.hpp>
#include <span>

#include "optim/scores.hpp"
#include "optim/space.hpp"

namespace motbench::test {

// Optimum: a = 0.3, b = 10^0.5, n = 3, where HOTA = 1.
inline constexpr double kBestA = 0.3, kBestLog10B = 0.5;
inline constexpr int kBestN = 3;

inline ParameterSpace synthetic_space() {
  return ParameterSpace::parse(nlohmann::json::parse(R"({"parameters": [
      {"name": "a", "path": "/classes/{class}/a", "type": "real", "bounds": [0, 1]},
      {"name": "b", "path": "/classes/{class}/b", "type": "log-real", "bounds": [0.01, 100]},
      {"name": "n", "path": "/classes/{class}/n", "type": "integer", "bounds": [1, 8]}]})"),
                               "synthetic-space.json");
}

// Defaults far from the optimum.
inline nlohmann::json synthetic_config() {
  return nlohmann::json::parse(R"({"classes": {
      "car": {"a": 0.9, "b": 0.02, "n": 7},
      "pedestrian": {"a": 0.1, "b": 50.0, "n": 1},
      "cyclist": {"a": 0.5, "b": 1.0, "n": 5}}})");
}

inline double synthetic_value(double a, double b, double n) {
  return 1 - (a - kBestA) * (a - kBestA) -
         0.1 * (std::log10(b) - kBestLog10B) * (std::log10(b) - kBestLog10B) -
         0.02 * (n - kBestN) * (n - kBestN);
}

// All five metrics differ, so a study maximising one of them is told apart.
inline Scores synthetic_scores(double a, double b, double n) {
  const double f = synthetic_value(a, b, n);
  return {{f, f - 0.1, 1 - a, f - 0.2 * a, 1 - std::abs(n - 5) / 10}, {}};
}

inline Scores synthetic_scores(std::span<const double> v) {
  return synthetic_scores(v[0], v[1], v[2]);
}

}  // namespace motbench::test
