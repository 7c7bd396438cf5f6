// What report.html adds for its readers: boards on detectors before boards on labels, the best
// row per class, HOTA per sequence, and a `motbench show` command that runs.
#include "results/leaderboard_report.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/io/child_process.hpp"
#include "results/leaderboard_run.hpp"
#include "support/paths.hpp"
#include "support/temp_folder.hpp"

namespace motbench {
namespace {

const Leaderboard& board() {
  static const Leaderboard lb = [] {
    LeaderboardPlan plan{{"synthetic"}, {"ab3dmot", "castrack", "centerpoint"}, "val", "", {}, {}};
    nlohmann::ordered_json info;
    return *run_leaderboard(plan, RunControl{2, nullptr, {}}, {}, info);
  }();
  return lb;
}

TEST(LeaderboardReport, BoardsOnDetectorsComeBeforeBoardsOnLabels) {
  const std::vector<BoardKey> keys = report_board_order(board());
  ASSERT_EQ(keys.size(), 6u);
  for (std::size_t k = 0; k < keys.size(); ++k)
    EXPECT_EQ(keys[k].source == "labels", k >= 4) << keys[k].source;
  EXPECT_EQ(keys[0], (BoardKey{"synthetic", "lidar", "3d-iou"}));
}

TEST(LeaderboardReport, BestRowIsTheHighestClassHota) {
  for (const BoardKey& key : board_keys(board())) {
    const auto best = best_rows(board(), key);
    const auto cells = board_cells(board(), key);
    ASSERT_EQ(best.size(), 3u);
    for (std::size_t c = 0; c < 3; ++c) {
      double top = -1;
      std::string who;
      for (const LeaderboardCell* cell : cells)
        if (const double h = curve_mean(cell->result.combined[c].hota.hota); h > top)
          top = h, who = cell->tracker;
      ASSERT_TRUE(best[c]);
      EXPECT_EQ(best[c]->tracker, who);
      EXPECT_EQ(best[c]->hota, top);
    }
  }
}

TEST(LeaderboardReport, HotaPerSequenceOfEveryRow) {
  const BoardKey key{"synthetic", "radar", "center-dist"};
  const Table t = sequence_hota_table(board(), key);
  const auto cells = board_cells(board(), key);
  ASSERT_EQ(t.rows.size(), cells.size());
  ASSERT_EQ(t.columns.size(), 4u);  // the four val sequences
  for (std::size_t r = 0; r < cells.size(); ++r)
    for (std::size_t s = 0; s < 4; ++s) {
      EXPECT_EQ(t.columns[s].name, cells[r]->result.sequences[s].name);
      // The class average of the sequence: the mean of its classes' HOTA.
      double sum = 0;
      for (const ClassMetrics& m : cells[r]->result.sequences[s].classes)
        sum += curve_mean(m.hota.hota);
      EXPECT_NEAR(*t.values[r][s], sum / 3, 1e-12);
    }
}

TEST(LeaderboardReport, TheWeakestSequenceCommandRuns) {
  const BoardKey key{"synthetic", "radar", "center-dist"};
  const std::string command = weakest_sequence_command(board(), key);
  // The best preset row by class-average HOTA, and its lowest sequence.
  const Table t = sequence_hota_table(board(), key);
  const auto cells = board_cells(board(), key);
  std::size_t best = 0;
  for (std::size_t r = 1; r < cells.size(); ++r)
    if (curve_mean(cells[r]->result.class_averaged.hota.hota) >
        curve_mean(cells[best]->result.class_averaged.hota.hota))
      best = r;
  std::size_t weakest = 0;
  for (std::size_t s = 1; s < t.columns.size(); ++s)
    if (*t.values[best][s] < *t.values[best][weakest]) weakest = s;
  const std::string expected = "motbench show --dataset synthetic --detections radar --sequence " +
                               t.columns[weakest].name + " --preset " + cells[best]->tracker +
                               " --params vod-smurf --protocol vod --sim center-dist --d0 ";
  EXPECT_EQ(command.substr(0, expected.size()), expected) << command;
  // Run as written (in a temporary folder: it names its own output file).
  std::vector<std::string> argv;
  std::stringstream words(command);
  for (std::string w; words >> w;) argv.push_back(w);
  argv[0] = test::motbench_exe();
  const test::TempFolder folder("show_command");
  const std::string dir = folder.string();
  const ProcessOutcome r =
      run_child_process({argv, dir, dir + "/show.out", dir + "/show.err", 120});
  EXPECT_TRUE(r.succeeded()) << command << "\n" << first_lines(dir + "/show.err", 5);
}

}  // namespace
}  // namespace motbench
