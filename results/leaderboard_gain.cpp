#include "results/leaderboard_gain.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/eval/results_json.hpp"

namespace motbench {

namespace {

// A row the tuned rows are measured against: tuned rows are what is measured, and offline rows
// compete under other rules.
bool is_preset(const LeaderboardCell& c) {
  return !c.tuned_on && !c.offline;
}

double class_hota(const LeaderboardCell& c, std::size_t k) {
  return curve_mean(c.result.combined[k].hota.hota);
}

bool tracks(const LeaderboardCell& c, Category cls) {
  return std::find(c.untracked.begin(), c.untracked.end(), cls) == c.untracked.end();
}

// Class k of every sequence of the row, in the board's sequence order.
std::vector<ClassMetrics> per_sequence(const LeaderboardCell& c, std::size_t k) {
  std::vector<ClassMetrics> out;
  for (const SequenceMetrics& s : c.result.sequences) out.push_back(s.classes[k]);
  return out;
}

// A HOTA difference in points, signed, as the tables show values: two decimals.
std::string points(double fraction) {
  return fmt::format("{:+.2f}", 100.0 * fraction);
}

std::string interval_text(const BootstrapInterval& ci) {
  return fmt::format("{} [{}, {}]", points(ci.estimate), points(ci.lower), points(ci.upper));
}

// The best presets the gains name, each once, in class order.
std::vector<std::string> presets_named(const std::vector<std::optional<PresetGain>>& gains) {
  std::vector<std::string> names;
  for (const auto& g : gains)
    if (g && std::find(names.begin(), names.end(), g->preset) == names.end())
      names.push_back(g->preset);
  return names;
}

std::string gain_line(const LeaderboardCell& row,
                      const std::vector<std::optional<PresetGain>>& gains) {
  const std::vector<std::string> names = presets_named(gains);
  // One best preset for every class reads best in the heading; else each class names its own.
  const bool one_preset = names.size() == 1;
  const std::vector<Category>& classes = row.result.settings.classes;
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < classes.size(); ++k) {
    std::string part(category_name(classes[k]));
    if (!gains[k])
      part += " –";
    else if (one_preset)
      part += " " + interval_text(gains[k]->interval);
    else
      part += fmt::format(" ({}) {}", gains[k]->preset, interval_text(gains[k]->interval));
    parts.push_back(std::move(part));
  }
  return fmt::format("{} − best preset{}: {}", row.tracker,
                     one_preset ? " (" + names.front() + ")" : std::string(),
                     fmt::join(parts, ", "));
}

}  // namespace

const LeaderboardCell* best_preset(std::span<const LeaderboardCell* const> cells, std::size_t k) {
  const LeaderboardCell* best = nullptr;
  for (const LeaderboardCell* c : cells) {
    if (!is_preset(*c)) continue;
    const double h = class_hota(*c, k);
    if (std::isfinite(h) && (!best || h > class_hota(*best, k))) best = c;
  }
  return best;
}

std::vector<std::optional<PresetGain>> gains_over_best_preset(
    std::span<const LeaderboardCell* const> cells, const LeaderboardCell& row) {
  const std::vector<Category>& classes = row.result.settings.classes;
  std::vector<std::optional<PresetGain>> gains(classes.size());
  if (!row.tuned_on) return gains;
  for (std::size_t k = 0; k < classes.size(); ++k) {
    const LeaderboardCell* preset = best_preset(cells, k);
    // An untracked class has no tracks: its "gain" would only restate the preset's HOTA.
    if (!preset || !tracks(row, classes[k])) continue;
    // The bootstrap pairs sequence i of one row with sequence i of the other.
    if (preset->sequences != row.sequences)
      throw std::logic_error("gains_over_best_preset: " + row.tracker + " and " + preset->tracker +
                             " are not on the same sequences");
    gains[k] =
        PresetGain{preset->tracker, paired_bootstrap(per_sequence(row, k), per_sequence(*preset, k),
                                                     Metric::HOTA, BootstrapSettings{})};
  }
  return gains;
}

bool has_tuned_row(std::span<const LeaderboardCell* const> cells) {
  return std::any_of(cells.begin(), cells.end(),
                     [](const LeaderboardCell* c) { return c->tuned_on.has_value(); });
}

nlohmann::ordered_json to_json(const std::optional<PresetGain>& gain) {
  if (!gain) return nullptr;
  nlohmann::ordered_json j{{"preset", gain->preset}};
  const nlohmann::ordered_json interval = to_json(gain->interval);
  for (auto it = interval.begin(); it != interval.end(); ++it) j[it.key()] = *it;
  return j;
}

std::vector<std::string> preset_gain_lines(const Leaderboard& lb, const BoardKey& key) {
  const auto cells = board_cells(lb, key);
  std::vector<std::string> lines;
  for (const LeaderboardCell* c : cells)
    if (c->tuned_on) lines.push_back(gain_line(*c, gains_over_best_preset(cells, *c)));
  return lines;
}

}  // namespace motbench
