#pragma once
// A tuned row's gain over the presets of its board: per class, the paired bootstrap interval
// over the board's sequences of HOTA(tuned) − HOTA(best preset row of that class), so that a
// tuned row above the presets can be told from one level with them within sequence noise.

#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "optim/paired_bootstrap.hpp"
#include "results/leaderboard.hpp"

namespace motbench {

struct PresetGain {
  std::string preset;          // the best preset row's tracker
  BootstrapInterval interval;  // HOTA(tuned) − HOTA(preset), fractions, BootstrapSettings{}
};

// The preset row (neither tuned nor offline) of `cells` (one board, in row order) with the
// highest HOTA of class `k`, the first of equals; none when no preset row has a finite HOTA.
const LeaderboardCell* best_preset(std::span<const LeaderboardCell* const> cells, std::size_t k);

// Per class of the board's evaluation (parallel to its classes): the gain of `row` over the
// best preset of that class. Nothing where it does not apply: `row` is not tuned, does not
// track the class, or the board has no preset with a HOTA for it.
std::vector<std::optional<PresetGain>> gains_over_best_preset(
    std::span<const LeaderboardCell* const> cells, const LeaderboardCell& row);

// Whether the board shows a tuned row, and so the gains; other boards are written as before.
bool has_tuned_row(std::span<const LeaderboardCell* const> cells);

// {"preset", "estimate", "lower", "upper", "standard_error", "level", "resamples", "seed",
// "sequences"}, or null.
nlohmann::ordered_json to_json(const std::optional<PresetGain>& gain);

// One line per tuned row of the board, in row order, in HOTA points (%):
// "tuned:NAME − best preset (castrack): car +1.84 [+0.44, +4.16], pedestrian …, cyclist –".
// When the best preset differs between classes each class names its own: "car (castrack) …".
// Empty for a board without tuned rows.
std::vector<std::string> preset_gain_lines(const Leaderboard& lb, const BoardKey& key);

}  // namespace motbench
