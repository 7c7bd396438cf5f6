#pragma once
// ScoreUnits: the units a detection source's scores are in. A score threshold means nothing
// without them: PointRCNN's logits run from about -1 to 16, SMURF's probabilities lie in [0, 1].

#include <optional>
#include <string_view>

namespace motbench {

enum class ScoreUnits { Unknown, Probabilities, Logits };

// "unknown", "probabilities", "logits".
std::string_view score_units_name(ScoreUnits units);
// "probabilities" or "logits"; nothing for another name ("unknown" included: units are declared
// or left out).
std::optional<ScoreUnits> parse_score_units(std::string_view name);

}  // namespace motbench
