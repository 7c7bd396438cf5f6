#include "core/data/score_units.hpp"

namespace motbench {

std::string_view score_units_name(ScoreUnits units) {
  switch (units) {
    case ScoreUnits::Probabilities:
      return "probabilities";
    case ScoreUnits::Logits:
      return "logits";
    case ScoreUnits::Unknown:
      break;
  }
  return "unknown";
}

std::optional<ScoreUnits> parse_score_units(std::string_view name) {
  for (const ScoreUnits units : {ScoreUnits::Probabilities, ScoreUnits::Logits})
    if (score_units_name(units) == name) return units;
  return std::nullopt;
}

}  // namespace motbench
