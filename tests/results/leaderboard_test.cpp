// The main job on the built-in synthetic benchmark: independent of the thread count, the same
// numbers as evaluating the trackers' written output files, and Markdown / CSV / JSON / HTML
// telling the same story.
#include "results/leaderboard.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/data/ground_truth_file.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/protocol.hpp"
#include "core/eval/results_json.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "results/leaderboard_run.hpp"
#include "support/temp_folder.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/multi_class_tracker.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kPresets{"ab3dmot", "ab3dmot-mh", "ab3dmot-all"};

struct BoardRun {
  Leaderboard board;
  nlohmann::ordered_json info;
};

BoardRun run_synthetic(int threads) {
  LeaderboardPlan plan{{"synthetic"}, kPresets, "val", "", {}, {}};
  BoardRun r;
  auto board = run_leaderboard(plan, RunControl{threads, nullptr, {}}, {}, r.info);
  EXPECT_TRUE(board.has_value());
  r.board = std::move(*board);
  return r;
}

const BoardRun& shared_run() {
  static const BoardRun run = run_synthetic(2);
  return run;
}

TEST(Leaderboard, CoversEverySourceEvaluationAndPreset) {
  const Leaderboard& lb = shared_run().board;
  // synthetic: 3 sources x 2 evaluations (3d-iou, center-dist) x 3 presets.
  ASSERT_EQ(lb.cells.size(), 3u * 2u * 3u);
  const auto keys = board_keys(lb);
  ASSERT_EQ(keys.size(), 6u);
  EXPECT_EQ(keys[0], (BoardKey{"synthetic", "labels", "3d-iou"}));
  EXPECT_EQ(keys[1], (BoardKey{"synthetic", "labels", "center-dist"}));
  EXPECT_EQ(keys[5], (BoardKey{"synthetic", "radar", "center-dist"}));
  for (const auto& c : lb.cells) {
    EXPECT_EQ(c.sequences.size(), 4u);  // the val split
    EXPECT_EQ(c.frames, 4u * 200u);
  }
  // Perfect detections are tracked far better than radar ones by the same preset.
  const auto hota = [&](const std::string& source) {
    for (const auto& c : lb.cells)
      if (c.source == source && c.tracker == "ab3dmot" && c.evaluation == "center-dist")
        return curve_mean(c.result.class_averaged.hota.hota);
    return -1.0;
  };
  EXPECT_GT(hota("labels"), 0.8);
  EXPECT_GT(hota("labels"), hota("lidar"));
  EXPECT_GT(hota("lidar"), hota("radar"));
  EXPECT_GT(hota("radar"), 0.0);
}

TEST(Leaderboard, JsonIsByteIdenticalForOneTwoAndEightThreads) {
  const std::string two = leaderboard_json(shared_run().board).dump();
  EXPECT_EQ(leaderboard_json(run_synthetic(1).board).dump(), two);
  EXPECT_EQ(leaderboard_json(run_synthetic(8).board).dump(), two);
  EXPECT_EQ(leaderboard_csv(run_synthetic(8).board), leaderboard_csv(shared_run().board));
}

TEST(Leaderboard, NumbersEqualAnEvaluationOfTheWrittenTrackerFiles) {
  // Track the val split with one preset, write ground truth and results as KITTI files, evaluate
  // the files as `motbench eval` does, and compare with the leaderboard's cell.
  const auto dataset = open_dataset("synthetic", "");
  const test::TempFolder dir("leaderboard_files");
  fs::create_directories(dir / "gt");
  fs::create_directories(dir / "tracks");
  std::string seqmap;
  // The files are written as the evaluator reads them: in its protocol's convention.
  const EvalSettings settings = default_settings(*find_protocol(dataset->protocol()));
  MultiClassTracker tracker = build_tracker(load_tracker_config("ab3dmot-mh", "vod-smurf"));
  for (const std::string& name : dataset->sequences("val")) {
    const Sequence seq = dataset->load(name, {"radar"});
    std::ofstream(dir / "gt" / (name + ".txt"))
        << format_ground_truth(seq.ground_truth, settings.protocol.convention);
    write_tracking_results_file((dir / "tracks" / (name + ".txt")).string(),
                                tracker.run(seq, "radar"), settings.protocol.convention);
    seqmap += name + " empty 000000 " + std::to_string(seq.num_frames()) + "\n";
  }
  std::ofstream(dir / "seqmap") << seqmap;
  const FileEvaluation files = evaluate_files(
      EvalInputs{(dir / "gt").string(), (dir / "tracks").string(), (dir / "seqmap").string()},
      settings);

  const LeaderboardCell* cell = nullptr;
  for (const auto& c : shared_run().board.cells)
    if (c.tracker == "ab3dmot-mh" && c.source == "radar" && c.evaluation == "center-dist")
      cell = &c;
  ASSERT_NE(cell, nullptr);
  ASSERT_EQ(files.evaluation.combined.size(), cell->result.combined.size());
  for (std::size_t k = 0; k < files.evaluation.combined.size(); ++k) {
    const auto expected = leaderboard_values(files.evaluation.combined[k]);
    const auto actual = leaderboard_values(cell->result.combined[k]);
    for (std::size_t i = 0; i < expected.size(); ++i)
      EXPECT_NEAR(*actual[i], *expected[i], 1e-9) << "class " << k << " column " << i;
  }
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string item; std::getline(in, item, sep);) out.push_back(item);
  return out;
}

TEST(Leaderboard, MarkdownCsvAndJsonAgree) {
  const Leaderboard& lb = shared_run().board;
  const auto json = leaderboard_json(lb);
  const std::string csv = leaderboard_csv(lb);
  const std::string md = leaderboard_markdown(lb);
  const auto columns = leaderboard_columns();
  std::stringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(
      line,
      "dataset,source,split,evaluation,class,tracker,HOTA,DetA,AssA,LocA,MOTA,MOTP,IDSW,IDF1");
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    const auto f = split(line, ',');
    ASSERT_EQ(f.size(), 14u) << line;
    const nlohmann::ordered_json* values = nullptr;
    for (const auto& board : json["boards"])
      if (board["dataset"] == f[0] && board["source"] == f[1] && board["evaluation"] == f[3])
        for (const auto& row : board["rows"])
          if (row["tracker"] == f[5]) values = &row["classes"][f[4]];
    ASSERT_NE(values, nullptr) << line;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const double v = std::stod(f[6 + i]);
      EXPECT_EQ(v, (*values)[columns[i].name].get<double>()) << line;
      // The Markdown shows the same value in the column's format.
      EXPECT_NE(md.find(format_cell(columns[i], v)), std::string::npos) << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, lb.cells.size() * 4);  // three classes and the average per cell
  EXPECT_NE(md.find("## Table 4 layout — synthetic / center-dist"), std::string::npos);
  EXPECT_NE(md.find("## Table 5 layout — synthetic / radar / center-dist"), std::string::npos);
  EXPECT_NE(md.find("| A-LL / pedestrian |"), std::string::npos);
}

TEST(Leaderboard, WrittenFilesAndWellFormedHtmlWithEveryTable) {
  const BoardRun& run = shared_run();
  const test::TempFolder dir("leaderboard_out");
  write_leaderboard(dir.string(), run.board, run.info);
  for (const char* f :
       {"leaderboard.md", "leaderboard.csv", "leaderboard.json", "report.html", "run.json"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  const std::string html = read_text_file((dir / "report.html").string());
  std::size_t tables = 0;
  for (std::size_t at = html.find("<table>"); at != std::string::npos;
       at = html.find("<table>", at + 1))
    ++tables;
  // Five tables per board (three classes, average, HOTA per sequence), plus Table 4 and Table 5
  // per evaluation and the summary.
  EXPECT_EQ(tables, board_keys(run.board).size() * 5 + 2 * 2 + 1);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org"));  // no external assets
  const std::string cmd = "xmllint --noout '" + (dir / "report.html").string() + "'";
  if (std::system("command -v xmllint > /dev/null") == 0) {
    EXPECT_EQ(std::system(cmd.c_str()), 0);
  }
  const auto info = nlohmann::json::parse(read_text_file((dir / "run.json").string()));
  EXPECT_EQ(info["split"], "val");
  EXPECT_EQ(info["datasets"][0]["name"], "synthetic");
  EXPECT_TRUE(info["datasets"][0]["sources"]["radar"]["configurations"].contains("ab3dmot-all"));
  EXPECT_GT(info["wall_seconds"].get<double>(), 0.0);
}

TEST(Leaderboard, AnUnknownPresetIsAnInputError) {
  LeaderboardPlan plan{{"synthetic"}, {"no-such-preset"}, "val", "", {}, {}};
  nlohmann::ordered_json info;
  EXPECT_THROW(run_leaderboard(plan, {}, {}, info), InputError);
}

TEST(Leaderboard, AbsentRealDataIsSkippedWithANote) {
  std::vector<std::string> skipped;
  const auto names = available_datasets({"synthetic", "kitti"}, "/nonexistent", &skipped);
  EXPECT_EQ(names, std::vector<std::string>{"synthetic"});
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_EQ(skipped[0].rfind("kitti: ", 0), 0u);
}

}  // namespace
}  // namespace motbench
