#pragma once
// What report.html adds to the leaderboard's tables so that people can read it: the best preset
// per board and class, the boards in reading order, HOTA per sequence, and the command that
// shows a board's weakest sequence (`motbench show`).

#include <optional>
#include <string>
#include <vector>

#include "results/leaderboard.hpp"

namespace motbench {

// The report's board order: boards on real detections first, then those on labels (as
// detections), each group in run order.
std::vector<BoardKey> report_board_order(const Leaderboard& lb);

// The best ranked row of a board for one class (neither offline nor without a value).
struct BestRow {
  std::string tracker;
  double hota = 0;  // a fraction
};
// Per class of the board's evaluation, in its order; nothing where no row is ranked.
std::vector<std::optional<BestRow>> best_rows(const Leaderboard& lb, const BoardKey& key);

// HOTA (class average) per sequence: rows trackers (board order), columns the sequences.
Table sequence_hota_table(const Leaderboard& lb, const BoardKey& key);

// `motbench show` for the board's weakest sequence: the sequence where the board's best preset
// row (by class-average HOTA, tuned rows left out) scores lowest, with that preset, its
// parameter set and the board's evaluation. Empty when the board has no preset row.
std::string weakest_sequence_command(const Leaderboard& lb, const BoardKey& key);

}  // namespace motbench
