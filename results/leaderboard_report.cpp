#include "results/leaderboard_report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "results/leaderboard_run.hpp"

namespace motbench {

namespace {

double class_average_hota(const SequenceMetrics& s) {
  return curve_mean(average_class_metrics(s.classes).hota.hota);
}

// The preset row with the best class-average HOTA (first of equals); tuned rows are studies'
// folders, which `motbench show --preset` does not name.
const LeaderboardCell* best_preset_cell(const Leaderboard& lb, const BoardKey& key) {
  const LeaderboardCell* best = nullptr;
  double best_hota = -1;
  for (const LeaderboardCell* c : board_cells(lb, key)) {
    if (c->tuned_on || c->tracker.starts_with("tuned:")) continue;
    const double h = curve_mean(c->result.class_averaged.hota.hota);
    if (h > best_hota) best = c, best_hota = h;
  }
  return best;
}

}  // namespace

std::vector<BoardKey> report_board_order(const Leaderboard& lb) {
  std::vector<BoardKey> keys = board_keys(lb);
  std::stable_partition(keys.begin(), keys.end(),
                        [](const BoardKey& k) { return k.source != "labels"; });
  return keys;
}

std::vector<std::optional<BestRow>> best_rows(const Leaderboard& lb, const BoardKey& key) {
  const Table t = class_hota_table(lb, key);
  const auto cells = board_cells(lb, key);
  std::vector<std::optional<BestRow>> out;
  for (std::size_t c = 0; c + 1 < t.columns.size(); ++c) {  // the last column is the average
    const std::optional<std::size_t> r = t.best_row(c);
    out.push_back(r ? std::optional<BestRow>(BestRow{cells[*r]->tracker, *t.values[*r][c]})
                    : std::nullopt);
  }
  return out;
}

Table sequence_hota_table(const Leaderboard& lb, const BoardKey& key) {
  Table t;
  t.title = fmt::format("HOTA per sequence (class average) — {} / {} / {}", key.dataset, key.source,
                        key.evaluation);
  const auto cells = board_cells(lb, key);
  if (cells.empty()) return t;
  for (const SequenceMetrics& s : cells.front()->result.sequences) t.columns.push_back({s.name});
  for (const LeaderboardCell* c : cells) {
    t.rows.push_back(row_label(*c));
    t.unranked.push_back(c->offline);
    std::vector<std::optional<double>> row;
    for (const SequenceMetrics& s : c->result.sequences) row.push_back(class_average_hota(s));
    t.values.push_back(std::move(row));
  }
  return t;
}

std::string weakest_sequence_command(const Leaderboard& lb, const BoardKey& key) {
  const LeaderboardCell* best = best_preset_cell(lb, key);
  if (!best || best->result.sequences.empty()) return "";
  const auto& seqs = best->result.sequences;
  const auto weakest = std::min_element(seqs.begin(), seqs.end(),
                                        [](const SequenceMetrics& a, const SequenceMetrics& b) {
                                          return class_average_hota(a) < class_average_hota(b);
                                        });
  std::string s =
      fmt::format("motbench show --dataset {} --detections {} --sequence {} --preset {}",
                  key.dataset, key.source, weakest->name, best->tracker);
  if (!best->params.empty()) s += " --params " + best->params;
  const EvalSettings& e = best->result.settings;
  s += fmt::format(" --protocol {} --sim {}", e.protocol.name, similarity_name(e.similarity.kind));
  if (e.similarity.kind == SimilarityKind::CenterDistance)
    s += fmt::format(" --d0 {:g}", e.similarity.zero_distance);
  if (e.min_height < 0) s += " --min-height -1";
  return s + fmt::format(" --out {}-{}-{}.html", key.dataset, key.source, weakest->name);
}

}  // namespace motbench
