// `leaderboard --tuned`: a study folder written by hand becomes a row beside the presets with the
// numbers of its tracker.json, on the boards it was tuned for only, with its paired bootstrap
// gain over the best preset of each class; a study tuned on a shown sequence is refused before
// tracking; an offline study is listed last and never bold.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/results_json.hpp"
#include "core/io/input_error.hpp"
#include "optim/paired_bootstrap.hpp"
#include "optim/track_and_evaluate.hpp"
#include "results/leaderboard.hpp"
#include "results/leaderboard_gain.hpp"
#include "results/leaderboard_run.hpp"
#include "results/leaderboard_study.hpp"
#include "support/temp_folder.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/sequence_tracking.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string> kTrain{"0000", "0001", "0002", "0003",
                                      "0004", "0005", "0006", "0007"};

// A study folder as `motbench tune` writes it: tracker.json and study.json (only the fields
// the leaderboard reads, plus one it ignores).
fs::path write_study(const std::string& name, const json& tracker, const json& study) {
  static const test::TempFolder studies("tuned_rows");  // removed at exit
  const fs::path dir = studies / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "tracker.json") << tracker.dump(2);
  std::ofstream(dir / "study.json") << study.dump(2);
  return dir;
}

json study_json(const std::string& detections, const std::vector<std::string>& sequences,
                bool offline) {
  return {{"tuned_on",
           {{"dataset", "synthetic"}, {"detections", detections}, {"sequences", sequences}}},
          {"offline", offline},
          {"algorithm", "LN_COBYLA"}};
}

// The leaderboard's ab3dmot on [0, 1] scores with one changed threshold (car's GIoU gate).
json tuned_ab3dmot() {
  json config = load_tracker_config("ab3dmot", "vod-smurf").resolved();
  EXPECT_EQ(config["classes"]["car"]["similarity"]["threshold"], -0.5);
  config["classes"]["car"]["similarity"]["threshold"] = 0.3;
  return config;
}

struct BoardRun {
  Leaderboard board;
  nlohmann::ordered_json info;
};

BoardRun run_board(const std::vector<std::string>& presets, const std::vector<std::string>& tuned) {
  const LeaderboardPlan plan{{"synthetic"}, presets, "val", "", tuned, {}};
  BoardRun r;
  auto board = run_leaderboard(plan, RunControl{2, nullptr, {}}, {}, r.info);
  EXPECT_TRUE(board.has_value());
  if (board) r.board = std::move(*board);
  return r;
}

const LeaderboardCell* cell_of(const Leaderboard& lb, const std::string& tracker,
                               const std::string& source, const std::string& evaluation) {
  for (const auto& c : lb.cells)
    if (c.tracker == tracker && c.source == source && c.evaluation == evaluation) return &c;
  return nullptr;
}

double hota(const ClassMetrics& m) {
  return curve_mean(m.hota.hota);
}

TEST(TunedRows, ARowBesideThePresetsWithTheNumbersOfItsTrackerJson) {
  const fs::path dir =
      write_study("ab3dmot-car", tuned_ab3dmot(), study_json("lidar", kTrain, false));
  const std::string preset_file = (dir / "tracker.json").string();
  // The same configuration once as a preset file (the existing path) and once as a study.
  const BoardRun run = run_board({"ab3dmot", preset_file}, {dir.string()});
  const Leaderboard& lb = run.board;

  std::vector<const LeaderboardCell*> tuned;
  for (const auto& c : lb.cells)
    if (c.tracker == "tuned:ab3dmot-car") tuned.push_back(&c);
  // Only the lidar boards (3d-iou and center-dist), not labels or radar.
  ASSERT_EQ(tuned.size(), 2u);
  EXPECT_EQ(lb.cells.size(), 3u * 2u * 2u + 2u);
  for (const auto* c : tuned) {
    EXPECT_EQ(c->source, "lidar");
    ASSERT_TRUE(c->tuned_on.has_value());
    EXPECT_EQ(*c->tuned_on, (TunedOn{"synthetic", "lidar", kTrain}));
    EXPECT_FALSE(c->offline);
    EXPECT_EQ(c->sequences, (std::vector<std::string>{"0008", "0009", "0010", "0011"}));
    const LeaderboardCell* as_preset = cell_of(lb, preset_file, "lidar", c->evaluation);
    ASSERT_NE(as_preset, nullptr);
    EXPECT_FALSE(as_preset->tuned_on.has_value());
    for (std::size_t k = 0; k < c->result.combined.size(); ++k)
      EXPECT_EQ(leaderboard_values(c->result.combined[k]),
                leaderboard_values(as_preset->result.combined[k]))
          << c->evaluation << " class " << k;
    EXPECT_EQ(hota(c->result.class_averaged), hota(as_preset->result.class_averaged));
    // The changed threshold matters: the row is not the preset's.
    const LeaderboardCell* preset = cell_of(lb, "ab3dmot", "lidar", c->evaluation);
    ASSERT_NE(preset, nullptr);
    EXPECT_NE(hota(c->result.combined[0]), hota(preset->result.combined[0])) << c->evaluation;
  }

  // Tracking and evaluating the configuration directly gives the same HOTA.
  const auto dataset = open_dataset("synthetic", "");
  const auto sequences =
      load_dataset_sequences(*dataset, dataset->sequences("val"), {"lidar"}, RunControl{});
  ASSERT_TRUE(sequences.has_value());
  const std::vector<TrackerConfig> configs{load_tracker_config(preset_file, "")};
  const EvalSettings& settings = tuned[0]->result.settings;
  const auto direct = run_configurations(
      RunRequest{configs, *sequences, "lidar", settings.classes, {settings}}, RunControl{});
  ASSERT_TRUE(direct.has_value());
  EXPECT_EQ(hota((*direct)[0][0].class_averaged), hota(tuned[0]->result.class_averaged));
  EXPECT_EQ(hota((*direct)[0][0].combined[0]), hota(tuned[0]->result.combined[0]));

  // leaderboard.json: every row says what it was tuned on and whether it is offline.
  const auto j = leaderboard_json(lb);
  for (const auto& board : j["boards"]) {
    std::vector<std::string> trackers;
    for (const auto& row : board["rows"]) {
      trackers.push_back(row["tracker"]);
      EXPECT_EQ(row["offline"], false);
      if (row["tracker"] == "tuned:ab3dmot-car")
        EXPECT_EQ(row["tuned_on"],
                  (nlohmann::ordered_json{
                      {"dataset", "synthetic"}, {"detections", "lidar"}, {"sequences", kTrain}}));
      else
        EXPECT_TRUE(row["tuned_on"].is_null()) << row["tracker"];
    }
    if (board["source"] == "lidar")
      EXPECT_EQ(trackers, (std::vector<std::string>{"ab3dmot", preset_file, "tuned:ab3dmot-car"}));
    else
      EXPECT_EQ(trackers, (std::vector<std::string>{"ab3dmot", preset_file}));
  }
  const std::string md = leaderboard_markdown(lb);
  EXPECT_NE(md.find("\n| tuned:ab3dmot-car (tuned on synthetic 8 sequences) |"), std::string::npos);
  EXPECT_NE(md.find("Rows named tuned:FOLDER are studies of motbench tune"), std::string::npos);
  EXPECT_NE(leaderboard_csv(lb).find(
                "\nsynthetic,lidar,val,3d-iou,car,tuned:ab3dmot-car (tuned on synthetic 8 "
                "sequences),"),
            std::string::npos);
  EXPECT_EQ(run.info["tuned"][0]["name"], "tuned:ab3dmot-car");
  EXPECT_EQ(run.info["tuned"][0]["folder"], dir.string());
  // As plain json (run.info is ordered): one comparison, not two viable ones (clang).
  EXPECT_EQ(nlohmann::json::parse(
                run.info["datasets"][0]["sources"]["lidar"]["configurations"]["tuned:ab3dmot-car"]
                    .dump()),
            load_tracker_config(preset_file, "").resolved());
  EXPECT_FALSE(
      run.info["datasets"][0]["sources"]["radar"]["configurations"].contains("tuned:ab3dmot-car"));
}

// castrack on [0, 1] scores with a wider car gate and without the pipeline of `dropped`: a row
// with a class it does not track.
json tuned_castrack_without(const std::string& dropped) {
  json config = load_tracker_config("castrack", "vod-smurf").resolved();
  config["classes"]["car"]["similarity"]["threshold"] = 3;
  EXPECT_EQ(config["classes"].erase(dropped), 1u);
  return config;
}

// What the gain of one class is checked against: computed here from the per-sequence metrics of
// a direct run, not from the leaderboard.
struct ExpectedGain {
  std::string preset;
  BootstrapInterval interval;
};

// Class k of every sequence of one configuration's evaluation.
std::vector<ClassMetrics> class_per_sequence(const Evaluation& e, std::size_t k) {
  std::vector<ClassMetrics> out;
  for (const SequenceMetrics& s : e.sequences) out.push_back(s.classes[k]);
  return out;
}

// The gain of `tuned` over the preset (of `presets`, parallel to the first evaluations of
// `direct`) with the highest HOTA of class k, the first of equals.
ExpectedGain expected_gain(const RunResult& direct, const std::vector<std::string>& presets,
                           std::size_t tuned, std::size_t e, std::size_t k) {
  std::size_t best = 0;
  for (std::size_t p = 1; p < presets.size(); ++p)
    if (hota(direct[p][e].combined[k]) > hota(direct[best][e].combined[k])) best = p;
  return {presets[best], paired_bootstrap(class_per_sequence(direct[tuned][e], k),
                                          class_per_sequence(direct[best][e], k), Metric::HOTA,
                                          BootstrapSettings{})};
}

void expect_gain_json(const nlohmann::ordered_json& gain, const ExpectedGain& expected) {
  ASSERT_TRUE(gain.is_object()) << gain;
  EXPECT_EQ(gain["preset"], expected.preset);
  EXPECT_EQ(gain["estimate"].get<double>(), expected.interval.estimate);
  EXPECT_EQ(gain["lower"].get<double>(), expected.interval.lower);
  EXPECT_EQ(gain["upper"].get<double>(), expected.interval.upper);
  EXPECT_EQ(gain["standard_error"].get<double>(), expected.interval.standard_error);
  EXPECT_EQ(gain["level"].get<double>(), 0.95);
  EXPECT_EQ(gain["resamples"].get<std::size_t>(), 2000u);
  EXPECT_EQ(gain["seed"].get<std::uint64_t>(), 1u);
  EXPECT_EQ(gain["sequences"].get<std::size_t>(), 4u);  // the val sequences 0008-0011
  // The keys in the order the README gives.
  std::vector<std::string> keys;
  for (auto it = gain.begin(); it != gain.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"preset", "estimate", "lower", "upper", "standard_error",
                                      "level", "resamples", "seed", "sequences"}));
}

// The named preset is the first preset row of the JSON board with the highest HOTA of `cls`.
void expect_best_preset_row(const nlohmann::ordered_json& board, const std::string& cls,
                            const std::string& named, const std::vector<std::string>& presets) {
  double best = -1;
  std::string first_best;
  for (const auto& row : board["rows"]) {
    if (std::find(presets.begin(), presets.end(), row["tracker"]) == presets.end()) continue;
    const double h = row["classes"][cls]["HOTA"].get<double>();
    if (h > best) {
      best = h;
      first_best = row["tracker"];
    }
  }
  EXPECT_EQ(named, first_best) << board["evaluation"] << " " << cls;
}

std::string interval_points(const BootstrapInterval& ci) {
  return fmt::format("{:+.2f} [{:+.2f}, {:+.2f}]", 100 * ci.estimate, 100 * ci.lower,
                     100 * ci.upper);
}

TEST(TunedRows, EachClassOfATunedRowHasItsPairedBootstrapGainOverTheBestPresetRow) {
  const std::vector<std::string> presets{"ab3dmot", "castrack", "simpletrack"};
  const fs::path no_cyclist = write_study("castrack-no-cyclist", tuned_castrack_without("cyclist"),
                                          study_json("lidar", kTrain, false));
  const fs::path no_pedestrian =
      write_study("castrack-no-pedestrian", tuned_castrack_without("pedestrian"),
                  study_json("lidar", kTrain, false));
  const BoardRun run = run_board(presets, {no_cyclist.string(), no_pedestrian.string()});
  const Leaderboard& lb = run.board;
  const std::vector<std::string> tuned_names{"tuned:castrack-no-cyclist",
                                             "tuned:castrack-no-pedestrian"};
  const std::vector<std::string> evaluations{"3d-iou", "center-dist"};

  // The presets (with the leaderboard's parameter set) and both studies, tracked and evaluated
  // directly on the val sequences under both evaluations: [configuration][evaluation].
  const auto dataset = open_dataset("synthetic", "");
  const auto sequences =
      load_dataset_sequences(*dataset, dataset->sequences("val"), {"lidar"}, RunControl{});
  ASSERT_TRUE(sequences.has_value());
  std::vector<TrackerConfig> configs;
  for (const std::string& p : presets)
    configs.push_back(load_tracker_config(p, params_for(p, synthetic_profile().source("lidar"))));
  for (const fs::path& dir : {no_cyclist, no_pedestrian})
    configs.push_back(load_tracker_config((dir / "tracker.json").string(), ""));
  std::vector<EvalSettings> settings;
  for (const std::string& e : evaluations) {
    const LeaderboardCell* cell = cell_of(lb, tuned_names[0], "lidar", e);
    ASSERT_NE(cell, nullptr) << e;
    settings.push_back(cell->result.settings);
  }
  const std::vector<Category> classes = settings[0].classes;
  ASSERT_EQ(classes,
            (std::vector<Category>{Category::Car, Category::Pedestrian, Category::Cyclist}));
  const auto direct = run_configurations(
      RunRequest{configs, *sequences, "lidar", classes, settings}, RunControl{2, nullptr, {}});
  ASSERT_TRUE(direct.has_value());

  const auto j = leaderboard_json(lb);
  const std::string md = leaderboard_markdown(lb);
  std::size_t tuned_boards = 0;
  for (const auto& board : j["boards"]) {
    if (board["source"] != "lidar") {
      // No tuned row: the board is written as before, without the field.
      for (const auto& row : board["rows"])
        for (const auto& [cls, cell] : row["classes"].items())
          EXPECT_FALSE(cell.contains("gain_over_best_preset")) << row["tracker"] << " " << cls;
      continue;
    }
    ++tuned_boards;
    const std::size_t e = std::find(evaluations.begin(), evaluations.end(), board["evaluation"]) -
                          evaluations.begin();
    ASSERT_LT(e, evaluations.size()) << board["evaluation"];
    std::vector<std::vector<ExpectedGain>> expected(tuned_names.size());  // [study][class]
    for (const auto& row : board["rows"]) {
      const auto study = std::find(tuned_names.begin(), tuned_names.end(), row["tracker"]);
      for (const auto& [cls, cell] : row["classes"].items()) {
        ASSERT_TRUE(cell.contains("gain_over_best_preset")) << row["tracker"] << " " << cls;
        const bool applies = study != tuned_names.end() && cls != "average" &&
                             !(row["tracker"] == tuned_names[0] && cls == "cyclist") &&
                             !(row["tracker"] == tuned_names[1] && cls == "pedestrian");
        if (!applies) {
          // A preset, the class average, or a class the study does not track.
          EXPECT_TRUE(cell["gain_over_best_preset"].is_null()) << row["tracker"] << " " << cls;
          continue;
        }
        const std::size_t s = study - tuned_names.begin();
        const std::string class_name = cls;  // clang 14 cannot capture a structured binding
        const std::size_t k =
            std::find_if(classes.begin(), classes.end(),
                         [&](Category c) { return category_name(c) == class_name; }) -
            classes.begin();
        ASSERT_LT(k, classes.size()) << cls;
        const ExpectedGain want = expected_gain(*direct, presets, presets.size() + s, e, k);
        expect_gain_json(cell["gain_over_best_preset"], want);
        expect_best_preset_row(board, cls, want.preset, presets);
        expected[s].resize(classes.size());
        expected[s][k] = want;
      }
    }
    // The Markdown lines under the board's tables, from the same intervals. The data decide the
    // two forms: car and pedestrian share their best preset, car and cyclist do not.
    const std::vector<ExpectedGain>& a = expected[0];
    const std::vector<ExpectedGain>& b = expected[1];
    ASSERT_EQ(a.size(), 3u);
    ASSERT_EQ(b.size(), 3u);
    ASSERT_EQ(a[0].preset, a[1].preset);
    ASSERT_NE(b[0].preset, b[2].preset);
    const std::string line_a = fmt::format(
        "tuned:castrack-no-cyclist − best preset ({}): car {}, pedestrian {}, cyclist –",
        a[0].preset, interval_points(a[0].interval), interval_points(a[1].interval));
    const std::string line_b = fmt::format(
        "tuned:castrack-no-pedestrian − best preset: car ({}) {}, pedestrian –, cyclist ({}) {}",
        b[0].preset, interval_points(b[0].interval), b[2].preset, interval_points(b[2].interval));
    const BoardKey key{"synthetic", "lidar", board["evaluation"]};
    EXPECT_EQ(preset_gain_lines(lb, key), (std::vector<std::string>{line_a, line_b}));
    // In leaderboard.md: after the board's class-average table, before the next board.
    const auto section = md.find("## synthetic / lidar / " + key.evaluation + "\n");
    const auto average = md.find("### synthetic / lidar / " + key.evaluation + " — class average");
    const auto next = md.find("\n## ", average);
    ASSERT_NE(section, std::string::npos);
    ASSERT_NE(average, std::string::npos);
    const auto at = md.find("\n\n" + line_a + "\n\n" + line_b + "\n\n", average);
    EXPECT_NE(at, std::string::npos) << md.substr(average, next - average);
    EXPECT_LT(at, next);
  }
  EXPECT_EQ(tuned_boards, 2u);
  // Only the lidar boards carry gain lines.
  std::size_t lines = 0;
  for (auto at = md.find("− best preset"); at != std::string::npos;
       at = md.find("− best preset", at + 1))
    ++lines;
  EXPECT_EQ(lines, 2u * 2u);
  for (const BoardKey& key : board_keys(lb))
    if (key.source != "lidar") {
      EXPECT_TRUE(preset_gain_lines(lb, key).empty()) << key.source;
    }
  EXPECT_NE(md.find("paired bootstrap 95 % interval over the board's sequences"),
            std::string::npos);
}

// A hand-made row of a one-class board: its combined HOTA is `value` at every alpha.
LeaderboardCell hand_cell(const std::string& tracker, double value, bool tuned, bool offline) {
  LeaderboardCell c;
  c.tracker = tracker;
  c.sequences = {"a", "b"};
  c.result.settings.classes = {Category::Car};
  ClassMetrics m;
  m.hota.hota.fill(value);
  c.result.combined = {m};
  if (tuned) c.tuned_on = TunedOn{"synthetic", "lidar", {"x"}};
  c.offline = offline;
  return c;
}

TEST(TunedRows, TheBestPresetIsTheFirstRankedPresetRowWithTheHighestHota) {
  const std::vector<LeaderboardCell> cells{
      hand_cell("low", 0.2, false, false),    hand_cell("first", 0.5, false, false),
      hand_cell("equal", 0.5, false, false),  hand_cell("tuned:x", 0.9, true, false),
      hand_cell("offline", 0.8, false, true), hand_cell("nan", std::nan(""), false, false)};
  std::vector<const LeaderboardCell*> rows;
  for (const auto& c : cells) rows.push_back(&c);
  ASSERT_NE(best_preset(rows, 0), nullptr);
  EXPECT_EQ(best_preset(rows, 0)->tracker, "first");
  // Without a preset that has a HOTA there is nothing to compare with.
  const std::vector<const LeaderboardCell*> no_preset{&cells[3], &cells[4], &cells[5]};
  EXPECT_EQ(best_preset(no_preset, 0), nullptr);
  const auto none = gains_over_best_preset(no_preset, cells[3]);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_FALSE(none[0].has_value());
  // A preset row has no gain, whatever the board.
  const auto preset = gains_over_best_preset(rows, cells[1]);
  ASSERT_EQ(preset.size(), 1u);
  EXPECT_FALSE(preset[0].has_value());
  EXPECT_TRUE(to_json(preset[0]).is_null());
}

TEST(TunedRows, AStudyTunedOnAShownSequenceIsRefusedBeforeTracking) {
  const fs::path dir =
      write_study("leaky", tuned_ab3dmot(), study_json("lidar", {"0003", "0009", "0011"}, false));
  const LeaderboardPlan plan{{"synthetic"}, {"ab3dmot"}, "val", "", {dir.string()}, {}};
  bool started = false;
  LeaderboardProgress progress;
  progress.start = [&](const std::string&, std::size_t) { started = true; };
  nlohmann::ordered_json info;
  try {
    run_leaderboard(plan, RunControl{}, progress, info);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.string() +
                  ": tuned on sequences 0009, 0011, which the board synthetic / lidar / val "
                  "shows: a study is never scored on the sequences it was tuned on");
    EXPECT_EQ(e.file(), dir.string());
  }
  EXPECT_FALSE(started);  // nothing was tracked

  // The same sequences on detections no board of the run shows: no row, no error.
  const fs::path elsewhere =
      write_study("elsewhere", tuned_ab3dmot(), study_json("pointrcnn", {"0009", "0011"}, false));
  const BoardRun run = run_board({"ab3dmot"}, {elsewhere.string()});
  EXPECT_EQ(run.board.cells.size(), 3u * 2u);
  for (const auto& c : run.board.cells) EXPECT_EQ(c.tracker, "ab3dmot");
}

TEST(TunedRows, AnOfflineStudyIsListedLastAndNeverBold) {
  // CenterPoint beats ab3dmot on perfect detections, so ranked it would be bold.
  const fs::path offline =
      write_study("centerpoint-all", load_tracker_config("centerpoint", "vod-smurf").resolved(),
                  study_json("labels", kTrain, true));
  const fs::path online =
      write_study("ab3dmot-car", tuned_ab3dmot(), study_json("labels", kTrain, false));
  const BoardRun run = run_board({"ab3dmot"}, {offline.string(), online.string()});
  const Leaderboard& lb = run.board;
  const std::string label = "tuned:centerpoint-all (tuned on synthetic 8 sequences; offline)";

  const LeaderboardCell* c = cell_of(lb, "tuned:centerpoint-all", "labels", "3d-iou");
  const LeaderboardCell* a = cell_of(lb, "ab3dmot", "labels", "3d-iou");
  ASSERT_NE(c, nullptr);
  ASSERT_NE(a, nullptr);
  EXPECT_TRUE(c->offline);
  EXPECT_GT(hota(c->result.class_averaged), hota(a->result.class_averaged) + 0.05);

  const auto tables = per_class_tables(lb, "synthetic", "labels", "3d-iou");
  ASSERT_EQ(tables.size(), 4u);
  for (const Table& t : tables) {
    // Run order was ab3dmot, offline study, online study: the offline row moves last.
    EXPECT_EQ(t.rows, (std::vector<std::string>{
                          "ab3dmot", "tuned:ab3dmot-car (tuned on synthetic 8 sequences)", label}));
    EXPECT_EQ(t.unranked, (std::vector<bool>{false, false, true}));
    for (std::size_t col = 0; col < t.columns.size(); ++col) EXPECT_NE(t.best_row(col), 2u);
  }
  EXPECT_EQ(tables.back().best_row(0), 0u);  // HOTA, class average: ab3dmot, not CenterPoint

  const std::string md = leaderboard_markdown(lb);
  const auto row_at = md.find("| " + label + " |");
  ASSERT_NE(row_at, std::string::npos);
  std::size_t offline_rows = 0;
  for (std::size_t at = row_at; at != std::string::npos;
       at = md.find("| " + label + " |", at + 1)) {
    const std::string line = md.substr(at, md.find('\n', at) - at);
    EXPECT_EQ(line.find("**"), std::string::npos) << line;
    ++offline_rows;
  }
  EXPECT_EQ(offline_rows, 2u * 4u);  // two evaluations x (three classes, average)
  EXPECT_NE(md.find("Offline trackers (their track filter uses later frames) are listed last and "
                    "never marked best."),
            std::string::npos);

  // Table 4 keeps it last and unbold too.
  const Table t4 = table4(lb, "synthetic", "3d-iou");
  ASSERT_FALSE(t4.rows.empty());
  EXPECT_EQ(t4.rows.back(), label + " / Label");
  for (std::size_t col = 0; col < t4.columns.size(); ++col)
    EXPECT_NE(t4.best_row(col), t4.rows.size() - 1);

  const std::string html = leaderboard_html(lb, run.info);
  const auto tr = html.find("<tr><td>" + label + "</td>");
  ASSERT_NE(tr, std::string::npos);
  EXPECT_EQ(html.substr(tr, html.find("</tr>", tr) - tr).find("<b>"), std::string::npos);

  const auto json = leaderboard_json(lb);  // kept alive: the loop iterates into it
  for (const auto& board : json["boards"]) {
    if (board["source"] != "labels") continue;
    ASSERT_EQ(board["rows"].size(), 3u);
    EXPECT_EQ(board["rows"][2]["tracker"], "tuned:centerpoint-all");
    EXPECT_EQ(board["rows"][2]["offline"], true);
    EXPECT_EQ(board["rows"][1]["offline"], false);
  }
}

TEST(TunedRows, AnOfflineTrackFilterMakesAStudyOfflineWhateverStudyJsonSays) {
  json config = load_tracker_config("ab3dmot", "vod-smurf").resolved();
  config["classes"]["car"]["offline_filter"] = {{"min_mean_score", 0.5}};
  const fs::path dir = write_study("filtered", config, study_json("lidar", kTrain, false));
  const TunedStudy study = read_tuned_study(dir.string() + "/");
  EXPECT_EQ(study.name, "tuned:filtered");
  EXPECT_TRUE(study.offline);
  EXPECT_FALSE(is_offline(load_tracker_config("ab3dmot", "vod-smurf")));
}

// The error's file, JSON path and field.
void expect_error(const std::string& folder, const std::string& file, const std::string& where,
                  const std::string& field, const std::string& text) {
  try {
    read_tuned_study(folder);
    ADD_FAILURE() << "no error for " << file;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.where(), where);
    EXPECT_EQ(e.field(), field);
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(TunedRows, AClassThatChoseAGivenConfigurationIsNamedInTheRowLabel) {
  // A pipeline search whose pedestrian choice is another study's tracker (tune --candidates):
  // its numbers were not tuned on the row's training data, so the label names it.
  json study = study_json("labels", kTrain, false);
  study["classes"] = {{"car", {{"candidate", "threshold+cv+bev_giou+hungarian+count"}}},
                      {"pedestrian", {{"candidate", "given:s_fp"}}},
                      {"cyclist", {{"candidate", "preset:castrack"}}}};
  const TunedStudy s = read_tuned_study(write_study("with-given", tuned_ab3dmot(), study).string());
  EXPECT_EQ(s.tuned_on.given,
            (std::vector<std::pair<std::string, std::string>>{{"pedestrian", "given:s_fp"}}));
  LeaderboardCell cell;
  cell.tracker = s.name;
  cell.tuned_on = s.tuned_on;
  EXPECT_EQ(row_label(cell),
            "tuned:with-given (tuned on synthetic 8 sequences; pedestrian: given:s_fp)");
  EXPECT_EQ(
      to_json(s.tuned_on)["given"],
      nlohmann::ordered_json::parse(R"([{"class": "pedestrian", "candidate": "given:s_fp"}])"));
  // Without a given choice nothing changes: no "given" key, the label as before.
  study["classes"]["pedestrian"]["candidate"] = "preset:simpletrack";
  const TunedStudy plain =
      read_tuned_study(write_study("no-given", tuned_ab3dmot(), study).string());
  EXPECT_TRUE(plain.tuned_on.given.empty());
  EXPECT_FALSE(to_json(plain.tuned_on).contains("given"));
}

TEST(TunedRows, ABadStudyFolderIsAnInputErrorNamingFileAndField) {
  const json tracker = tuned_ab3dmot();
  const json good = study_json("lidar", kTrain, false);
  fs::path dir = write_study("bad", tracker, good);
  const std::string study_file = (dir / "study.json").string();

  fs::remove(dir / "tracker.json");
  expect_error(dir.string(), (dir / "tracker.json").string(), "", "", "missing");
  dir = write_study("bad", tracker, good);
  fs::remove(dir / "study.json");
  expect_error(dir.string(), study_file, "", "", "missing");

  json j = good;
  j.erase("tuned_on");
  expect_error(write_study("bad", tracker, j).string(), study_file, "", "tuned_on", "missing");
  j = good;
  j["tuned_on"] = "synthetic";
  expect_error(write_study("bad", tracker, j).string(), study_file, "/tuned_on", "tuned_on",
               "expected {");
  j = good;
  j["tuned_on"]["dataset"] = 3;
  expect_error(write_study("bad", tracker, j).string(), study_file, "/tuned_on", "dataset",
               "not a non-empty string");
  j = good;
  j["tuned_on"].erase("detections");
  expect_error(write_study("bad", tracker, j).string(), study_file, "/tuned_on", "detections",
               "missing");
  j = good;
  j["tuned_on"]["sequences"] = {"0000", 1};
  expect_error(write_study("bad", tracker, j).string(), study_file, "/tuned_on/sequences/1",
               "sequences", "not a sequence name");
  j = good;
  j["tuned_on"]["sequences"] = json::array();
  expect_error(write_study("bad", tracker, j).string(), study_file, "/tuned_on/sequences",
               "sequences", "lists no sequence");
  j = good;
  j["offline"] = "no";
  expect_error(write_study("bad", tracker, j).string(), study_file, "", "offline",
               "not true or false");
  expect_error((dir / "nowhere").string(), (dir / "nowhere").string(), "", "", "not a folder");

  // Two folders of one name would be one row.
  const fs::path a = write_study("a/same", tracker, good);
  const fs::path b = write_study("b/same", tracker, good);
  nlohmann::ordered_json info;
  try {
    run_leaderboard({{"synthetic"}, {"ab3dmot"}, "val", "", {a.string(), b.string()}, {}}, {}, {},
                    info);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), b.string());
    EXPECT_NE(std::string(e.what()).find("tuned:same like that of " + a.string()),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace motbench
