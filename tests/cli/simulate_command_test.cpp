// `motbench simulate` and `motbench sensor-fit` end to end: the written folder has the KITTI
// layout and reads back (with `data info` and the library), the same seed writes the same bytes,
// the defaults write the built-in benchmark, real labels degrade with a chosen sensor, a fitted
// model is a sensor file simulate accepts; bad input exits 2 naming file, path and field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/data/kitti_layout_dataset.hpp"
#include "core/io/text_file.hpp"
#include "core/sim/kitti_export.hpp"
#include "core/sim/synthetic_dataset.hpp"
#include "run_motbench.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using test::read_whole_file;
using test::run_motbench;

std::vector<std::vector<std::string>> rows_of(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::stringstream words(line);
    rows.emplace_back();
    for (std::string w; words >> w;) rows.back().push_back(w);
  }
  return rows;
}

// Every file under `dir` by relative path, with its bytes.
std::map<std::string, std::string> folder_bytes(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = read_whole_file(e.path());
  return files;
}

TEST(SimulateCommand, WritesKittiLayoutThatReadsBack) {
  const test::TempFolder dir("simulate_layout");
  const auto r = run_motbench(
      "simulate --sensor radar,lidar --sequences 3 --frames 50 --seed 7 "
      "--out " +
      (dir / "a").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 sequences, 150 frames"), std::string::npos) << r.out;

  const fs::path a = dir / "a";
  EXPECT_EQ(read_whole_file(a / "evaluate_tracking.seqmap"),
            "0000 empty 000000 000050\n0001 empty 000000 000050\n0002 empty 000000 000050\n");
  EXPECT_EQ(read_whole_file(a / "evaluate_tracking.seqmap.val"), "0002 empty 000000 000050\n");
  for (const auto& row : rows_of(read_whole_file(a / "label_02/0001.txt")))
    ASSERT_EQ(row.size(), 17u);
  const auto detections = rows_of(read_whole_file(a / "detections/radar/0001.txt"));
  ASSERT_FALSE(detections.empty());
  // The radar preset has Doppler: every row ends with its radar columns (points, compensated
  // and relative radial velocity, RCS); the lidar's rows end with the score.
  for (const auto& row : detections) {
    ASSERT_EQ(row.size(), 22u);
    EXPECT_EQ(row[1], "-1");
    EXPECT_GE(std::stoi(row[18]), 1);
  }
  for (const auto& row : rows_of(read_whole_file(a / "detections/lidar/0001.txt")))
    ASSERT_EQ(row.size(), 18u);
  const auto poses = rows_of(read_whole_file(a / "poses/0002.txt"));
  ASSERT_EQ(poses.size(), 50u);
  EXPECT_EQ(poses[0].size(), 12u);
  const auto model = nlohmann::json::parse(read_whole_file(a / "sensor.json"));
  EXPECT_EQ(model["name"], "radar");
  EXPECT_EQ(nlohmann::json::parse(read_whole_file(a / "sensors/lidar.json"))["name"], "lidar");

  // `data info` on the folder: its splits, sources and the ground truth the library reads.
  const KittiLayoutDataset ds(detect_kitti_layout(a.string(), "a"));
  EXPECT_EQ(ds.protocol(), "vod");
  std::size_t cars = 0;
  for (const auto& seq : ds.sequences("all"))
    for (const auto& f : ds.load(seq, {}).ground_truth)
      for (const auto& g : f) cars += g.category == Category::Car;
  const auto info = run_motbench("data info --dataset " + a.string());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("splits: all (3 sequences), train (2 sequences), val (1 sequences)"),
            std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("split all: 3 sequences, 150 frames"), std::string::npos);
  EXPECT_NE(info.out.find("detections radar: 3 of 3 sequences, 150 frames"), std::string::npos);
  EXPECT_NE(info.out.find("detections lidar: 3 of 3 sequences"), std::string::npos);
  EXPECT_NE(info.out.find(fmt::format("  car{:>21}", cars)), std::string::npos) << info.out;
  fs::remove_all(dir);
}

TEST(SimulateCommand, SameSeedSameBytesOtherSeedOtherBytes) {
  const test::TempFolder dir("simulate_seed");
  const std::string common = "simulate --sensor radar --sequences 2 --frames 40 --objects 20 ";
  for (const auto& [name, seed] : {std::pair{"a", 5}, {"b", 5}, {"c", 6}})
    ASSERT_EQ(
        run_motbench(common + "--seed " + std::to_string(seed) + " --out " + (dir / name).string())
            .exit_code,
        0);
  const auto a = folder_bytes(dir / "a"), b = folder_bytes(dir / "b"), c = folder_bytes(dir / "c");
  // seqmap (2 / 3 = no val split), 2 labels, 2 detections, 2 poses, sensor.json,
  // sensors/radar.json, dataset.json (the radar's score units)
  EXPECT_EQ(a.size(), 10u);
  EXPECT_EQ(a.at("dataset.json"),
            "{\n  \"sources\": {\n    \"radar\": {\n      \"score_units\": \"probabilities\",\n"
            "      \"sensor\": \"radar\"\n    }\n  }\n}\n");
  EXPECT_EQ(a, b);
  EXPECT_NE(a.at("detections/radar/0000.txt"), c.at("detections/radar/0000.txt"));
  EXPECT_NE(a.at("label_02/0001.txt"), c.at("label_02/0001.txt"));
  fs::remove_all(dir);
}

// --tiles 3: the --tiles 1 scene, untouched, plus two more 200 m and 400 m to the side (camera
// x = -y) with ids after those before them; --tiles 1 is the scene without the option.
TEST(SimulateCommand, TilesLayScenesSideBySide) {
  const test::TempFolder dir("simulate_tiles");
  const std::string common = "simulate --sensor radar --sequences 1 --frames 30 --objects 30 ";
  for (const auto& [name, tiles] :
       {std::pair{"plain", ""}, {"one", "--tiles 1 "}, {"three", "--tiles 3 "}})
    ASSERT_EQ(run_motbench(common + tiles + "--out " + (dir / name).string()).exit_code, 0);
  EXPECT_EQ(folder_bytes(dir / "plain"), folder_bytes(dir / "one"));
  for (const char* file : {"label_02/0000.txt", "detections/radar/0000.txt"}) {
    const auto plain = rows_of(read_whole_file(dir / "plain" / file));
    const auto three = rows_of(read_whole_file(dir / "three" / file));
    std::vector<std::vector<std::string>> near;
    int per_tile[3] = {0, 0, 0};
    std::set<int> ids[3];
    for (const auto& r : three) {
      const double x_cam = std::stod(r.at(13));
      const int tile = static_cast<int>(std::lround(-x_cam / 200));
      ASSERT_GE(tile, 0);
      ASSERT_LE(tile, 2);
      EXPECT_LT(std::abs(x_cam + 200.0 * tile), 60.0);
      ++per_tile[tile];
      ids[tile].insert(std::stoi(r.at(1)));
      if (tile == 0) near.push_back(r);
    }
    EXPECT_EQ(near, plain) << file;  // tile 0 is the scene itself
    EXPECT_GT(per_tile[1], 0);
    EXPECT_GT(per_tile[2], 0);
    if (std::string(file).rfind("label_02", 0) == 0) {  // ground-truth ids follow on
      EXPECT_LT(*ids[0].rbegin(), *ids[1].begin());
      EXPECT_LT(*ids[1].rbegin(), *ids[2].begin());
    }
  }
  EXPECT_EQ(run_motbench(common + "--tiles 0 --out " + (dir / "zero").string()).exit_code, 2);
  fs::remove_all(dir);
}

TEST(SimulateCommand, DefaultsWriteTheBuiltInBenchmark) {
  const test::TempFolder dir("simulate_builtin");
  ASSERT_EQ(run_motbench("simulate --sensor radar,lidar --out " + dir.string()).exit_code, 0);
  const auto builtin = make_synthetic_dataset();
  for (const std::string seq : {"0003", "0010"}) {
    const Sequence s = builtin->load(seq, {"radar", "lidar"});
    EXPECT_EQ(read_whole_file(dir / "detections/radar" / (seq + ".txt")),
              sim::format_kitti_detections(s.detections.at("radar")))
        << seq;
    EXPECT_EQ(read_whole_file(dir / "detections/lidar" / (seq + ".txt")),
              sim::format_kitti_detections(s.detections.at("lidar")))
        << seq;
  }
  EXPECT_EQ(rows_of(read_whole_file(dir / "evaluate_tracking.seqmap.val")).size(), 4u);
  fs::remove_all(dir);
}

TEST(SimulateCommand, CustomSensorFileAndBadSensorFile) {
  const test::TempFolder dir("simulate_custom");
  // Cars always, exactly; pedestrians never; cyclists at the default (the perfect sensor).
  write_file_atomically((dir / "blind.json").string(),
                        R"({"name": "blind", "classes": {"pedestrian": )"
                        R"({"detection_probability": [[0, 0.0]]}}})");
  const auto r = run_motbench("simulate --sensor " + (dir / "blind.json").string() +
                              " --sequences 1 --frames 30 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t gt_cars = 0, det_cars = 0, det_pedestrians = 0;
  for (const auto& row : rows_of(read_whole_file(dir / "out/label_02/0000.txt")))
    gt_cars += row[2] == "Car";
  for (const auto& row : rows_of(read_whole_file(dir / "out/detections/blind/0000.txt"))) {
    det_cars += row[2] == "Car";
    det_pedestrians += row[2] == "Pedestrian";
  }
  EXPECT_GT(gt_cars, 0u);
  EXPECT_EQ(det_cars, gt_cars);
  EXPECT_EQ(det_pedestrians, 0u);

  write_file_atomically((dir / "bad.json").string(), R"({"classes": {"car": {"yaw_sigma": "x"}}})");
  const auto bad = run_motbench("simulate --sensor " + (dir / "bad.json").string() + " --out " +
                                (dir / "never").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad.json"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("/classes/car/yaw_sigma"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "never"));

  EXPECT_EQ(run_motbench("simulate --sensor sonar --out " + (dir / "never").string()).exit_code, 2);
  EXPECT_EQ(run_motbench("simulate --sequences 2 --val-sequences 3 --out x").exit_code, 2);
  EXPECT_EQ(run_motbench("simulate --sensor radar").exit_code, 2);  // no --out
  fs::remove_all(dir);
}

TEST(SimulateCommand, DegradesRealViewOfDelftLabels) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod");
  const test::TempFolder dir("simulate_vod");
  const auto r = run_motbench("simulate --from vod --split val --sensor perfect,radar --data " +
                              test::data_dir() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 sequences, 1296 frames"), std::string::npos) << r.out;  // 544+35+434+283
  // The perfect sensor detects every car, pedestrian and cyclist of the original label file.
  std::size_t tracked = 0;
  for (const auto& row : rows_of(read_whole_file(test::data_dir() + "/vod/label_02/0008.txt")))
    tracked += row[2] == "car" || row[2] == "pedestrian" || row[2] == "cyclist";
  EXPECT_EQ(rows_of(read_whole_file(dir / "detections/perfect/0008.txt")).size(), tracked);
  // Labels are in the KITTI camera frame with KITTI type names now: bicycle and rider are Misc.
  std::size_t misc = 0, rows = 0;
  for (const auto& row : rows_of(read_whole_file(dir / "label_02/0008.txt"))) {
    ++rows;
    misc += row[2] == "Misc";
  }
  EXPECT_EQ(rows, rows_of(read_whole_file(test::data_dir() + "/vod/label_02/0008.txt")).size());
  EXPECT_GT(misc, 0u);
  EXPECT_FALSE(fs::exists(dir / "poses"));  // View-of-Delft has no ego poses
  const auto radar = rows_of(read_whole_file(dir / "detections/radar/0008.txt"));
  EXPECT_GT(radar.size(), 0u);
  EXPECT_NE(radar.size(), tracked);
  fs::remove_all(dir);
}

TEST(SimulateCommand, FalsePositivesPerObjectScaleToTheWrittenSplitsDensity) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod");
  const test::TempFolder dir("simulate_per_object");
  // Only clutter for pedestrians: 0.5 a frame where there were 0.25 pedestrians a frame.
  const fs::path model = dir / "clutter.json";
  {
    std::ofstream f(model);
    f << R"({"name": "clutter", "classes": {"pedestrian": {"false_positives":
           {"rate": 0.5, "objects_per_frame": 0.25}}}})";
  }
  const fs::path out = dir / "sim";
  const auto r = run_motbench("simulate --from vod --split val --sensor " + model.string() +
                              " --false-positives per-object --data " + test::data_dir() +
                              " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The split's density, from the written label files: pedestrian rows over frames.
  std::size_t pedestrians = 0, frames = 0;
  for (const auto& line : rows_of(read_whole_file(out / "evaluate_tracking.seqmap"))) {
    frames += std::stoul(line[3]);
    for (const auto& row : rows_of(read_whole_file(out / "label_02" / (line[0] + ".txt"))))
      pedestrians += row[2] == "Pedestrian";
  }
  ASSERT_GT(pedestrians, 0u);
  const double density = double(pedestrians) / double(frames);
  const auto written = nlohmann::json::parse(read_whole_file(out / "sensors/clutter.json"));
  const auto& fp = written["classes"]["pedestrian"]["false_positives"];
  EXPECT_DOUBLE_EQ(fp["rate"].get<double>(), 0.5 * density / 0.25);
  EXPECT_DOUBLE_EQ(fp["objects_per_frame"].get<double>(), density);

  // Without --from, or with a model that has no density for a class the split holds: exit 2.
  const auto synthetic =
      run_motbench("simulate --false-positives per-object --out " + (dir / "never").string());
  EXPECT_EQ(synthetic.exit_code, 2);
  EXPECT_NE(synthetic.err.find("needs --from"), std::string::npos) << synthetic.err;
  const auto radar = run_motbench(
      "simulate --from vod --split val --sensor radar "
      "--false-positives per-object --data " +
      test::data_dir() + " --out " + (dir / "never").string());
  EXPECT_EQ(radar.exit_code, 2);
  EXPECT_NE(radar.err.find("objects_per_frame"), std::string::npos) << radar.err;
  EXPECT_FALSE(fs::exists(dir / "never"));
}

TEST(SensorFitCommand, FitsSmurfAndTheModelDrivesSimulate) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod/detections/smurf");
  const test::TempFolder dir("sensor_fit");
  const auto r =
      run_motbench("sensor-fit --dataset vod --detections smurf --fidelity-seeds 0 --data " +
                   test::data_dir() + " --out " + (dir / "smurf.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("HOTA (%)"), std::string::npos) << r.out;  // no fidelity table
  EXPECT_NE(r.out.find("2 sequence(s) (0008 0018)"), std::string::npos) << r.out;
  const auto model = nlohmann::json::parse(read_whole_file(dir / "smurf.json"));
  EXPECT_EQ(model["name"], "vod-smurf-fit");
  // Where it was fitted: simulate carries it into its folder, tune and the leaderboard on
  // (LeaderboardCommand.AStudyTunedOnASimulationJoinsTheRealSourcesBoard).
  EXPECT_EQ(model["fitted_on"], (nlohmann::json{{"dataset", "vod"}, {"detections", "smurf"}}));
  // shared/data/README.md: pedestrian recall 34 % (0008) and 48 % (0018), car 0 % and 10 %;
  // 2-4 detections per class and frame.
  const auto& ped = model["classes"]["pedestrian"];
  EXPECT_GT(ped["false_positives"]["rate"].get<double>(), 1.0);
  double best_ped = 0, best_car = 0;
  for (const auto& point : ped["detection_probability"])
    best_ped = std::max(best_ped, point[1].get<double>());
  for (const auto& point : model["classes"]["car"]["detection_probability"])
    best_car = std::max(best_car, point[1].get<double>());
  EXPECT_GT(best_ped, 0.34);
  EXPECT_LT(best_car, 0.25);
  // The per-object terms the SMURF pedestrians show (README, "Fidelity by tracking"): their
  // tracks' recalls vary far more than independent frames give (17 tracks, variance 0.139 against
  // 0.080), their centre errors last (lag-1 correlation 0.75), their near false boxes lie beside
  // detected objects (0.74); the scores' quantiles at 0, 0.05, ..., 1.
  EXPECT_GT(ped["detectability_sigma"].get<double>(), 0.5);
  EXPECT_GT(ped["position_error_correlation"].get<double>(), 0.5);
  EXPECT_GT(ped["false_positives"]["near_detected_fraction"].get<double>(), 0.5);
  EXPECT_EQ(ped["true_score"]["quantiles"].size(), 21u);
  EXPECT_EQ(ped["false_score"]["quantiles"].size(), 21u);
  // The radar inside the boxes (README, "The false boxes' own reflections"): false boxes hold
  // no point far more often than true ones, fewer points when they do, and mostly stand still.
  const auto& doppler = ped["doppler"];
  const auto& clutter = doppler["false_boxes"];
  EXPECT_GT(clutter["empty_fraction"].get<double>(), 0.3);
  EXPECT_GT(clutter["empty_fraction"].get<double>(), 2 * doppler["empty_fraction"].get<double>());
  EXPECT_LT(clutter["mean_points"].get<double>(), doppler["mean_points"].get<double>());
  EXPECT_LT(clutter["moving_fraction"].get<double>(), 0.3);
  // ... and the table printed says the same, to its digits.
  EXPECT_NE(
      r.out.find(fmt::format(
          "pedestrian{:>13.3f}{:>8.1f}{:>10.2f}{:>15.3f}{:>8.1f}{:>7.2f}",
          doppler["empty_fraction"].get<double>(), doppler["mean_points"].get<double>(),
          doppler["sigma"].get<double>(), clutter["empty_fraction"].get<double>(),
          clutter["mean_points"].get<double>(), 1 - clutter["moving_fraction"].get<double>())),
      std::string::npos)
      << r.out;
  const auto sim = run_motbench("simulate --sensor " + (dir / "smurf.json").string() +
                                " --sequences 1 --frames 20 --out " + (dir / "sim").string());
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_TRUE(fs::exists(dir / "sim/detections/vod-smurf-fit/0000.txt"));
  const auto bad = run_motbench("sensor-fit --dataset vod --detections radar --data " +
                                test::data_dir() + " --out " + (dir / "x.json").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown detection source 'radar'"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

// The fidelity table: every preset's HOTA per class on the real SMURF detections (those the
// leaderboard's vod / smurf board gives) against the fitted model's simulations.
TEST(SensorFitCommand, PrintsEveryPresetsHotaOnRealAndSimulatedDetections) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod/detections/smurf");
  const test::TempFolder dir("sensor_fit_fidelity");
  const auto r = run_motbench(
      "sensor-fit --dataset vod --detections smurf --fidelity-seeds 2 "
      "--threads 2 --data " +
      test::data_dir() + " --out " + (dir / "smurf.json").string() + " --fidelity-out " +
      (dir / "fidelity.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("HOTA (%) on the real detections and on the fitted model simulated from "
                       "the same ground truth (vod protocol, center-dist d0 4 m; simulated: "
                       "mean ± sd of 2 seed(s) from seed 1"),
            std::string::npos)
      << r.out;
  // The preset column is as wide as the longest name.
  EXPECT_NE(r.out.find("preset             |  real     simulated   diff |"), std::string::npos)
      << r.out;
  const std::vector<std::string> presets{"ab3dmot",           "ab3dmot-mh",  "ab3dmot-all",
                                         "castrack",          "simpletrack", "centerpoint",
                                         "ab3dmot-mh-doppler"};
  std::size_t preset_lines = 0;
  for (const auto& row : rows_of(r.out))
    if (row.size() == 1 + 3 * 6 && row[1] == "|") {
      EXPECT_EQ(row[0], presets.at(preset_lines));
      ++preset_lines;
    }
  EXPECT_EQ(preset_lines, presets.size()) << r.out;
  EXPECT_NE(r.err.find("fidelity"), std::string::npos) << r.err;  // the progress line

  const auto j = nlohmann::json::parse(read_whole_file(dir / "fidelity.json"));
  EXPECT_EQ(j["params"], "vod-smurf");
  EXPECT_EQ(j["zero_distance"], 4.0);
  EXPECT_EQ(j["sequences"], (std::vector<std::string>{"0008", "0018"}));
  ASSERT_EQ(j["rows"].size(), 21u);
  // The real column is the leaderboard's vod / smurf board.
  const auto lb = run_motbench("leaderboard --datasets vod --threads 2 --data " + test::data_dir() +
                               " --out " + (dir / "lb").string());
  ASSERT_EQ(lb.exit_code, 0) << lb.err;
  const auto board = nlohmann::json::parse(read_whole_file(dir / "lb/leaderboard.json"));
  std::size_t compared = 0;
  for (const auto& b : board["boards"])
    if (b["source"] == "smurf")
      for (const auto& row : j["rows"])
        for (const auto& lb_row : b["rows"])
          if (lb_row["tracker"] == row["preset"]) {
            EXPECT_NEAR(lb_row["classes"][row["class"].get<std::string>()]["HOTA"].get<double>(),
                        row["real"].get<double>(), 1e-12)
                << row;
            ++compared;
          }
  EXPECT_EQ(compared, 21u);
  for (const auto& row : j["rows"]) {
    ASSERT_EQ(row["simulated"].size(), 2u);
    EXPECT_NEAR(row["simulated_mean"].get<double>(),
                (row["simulated"][0].get<double>() + row["simulated"][1].get<double>()) / 2, 1e-15);
    EXPECT_NEAR(row["difference"].get<double>(),
                row["simulated_mean"].get<double>() - row["real"].get<double>(), 1e-15);
    double below = 0;
    for (const auto& v : row["simulated"])
      below += v < row["real"] ? 1.0 : v == row["real"] ? 0.5 : 0.0;
    EXPECT_EQ(row["real_percentile"].get<double>(), below / 2) << row;
  }
  EXPECT_NE(r.out.find("real HOTA's percentile among its 2 simulations (ties count half): from "),
            std::string::npos)
      << r.out;
  // A faithful model's reference: with two seeds each simulation's "others" are the other one,
  // so both count the presets whose two simulations lie within 3 points of each other.
  EXPECT_NE(r.out.find("presets within 3 points of the simulations' mean"), std::string::npos)
      << r.out;
  ASSERT_EQ(j["faithful"].size(), 3u);
  for (const auto& f : j["faithful"]) {
    std::size_t close = 0, real_within = 0, presets = 0;
    for (const auto& row : j["rows"]) {
      if (row["class"] != f["class"]) continue;
      ++presets;
      close +=
          std::abs(row["simulated"][0].get<double>() - row["simulated"][1].get<double>()) <= 0.03;
      real_within += std::abs(row["difference"].get<double>()) <= 0.03;
    }
    EXPECT_EQ(f["presets"], presets) << f;
    EXPECT_EQ(f["within"], nlohmann::json::array({close, close})) << f;
    EXPECT_EQ(f["real_within"], real_within) << f;
    EXPECT_EQ(f["tolerance"], 0.03);
  }
  fs::remove_all(dir);
}

// An exported folder evaluates from its files as the leaderboard evaluates it in memory: the
// files are in the KITTI camera frame (with Misc for View-of-Delft's ignored classes) though the
// folder's protocol is vod, and eval reads them in the folder's convention.
void expect_files_evaluate_as_in_memory(const fs::path& dir) {
  const auto t = run_motbench("track --dataset " + dir.string() +
                              " --detections radar --preset ab3dmot --params vod-smurf --split val "
                              "--out " +
                              (dir / "tracks").string());
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto e = run_motbench("eval --dataset " + dir.string() + " --split val --tracker " +
                              (dir / "tracks").string() + " --out " + (dir / "eval.json").string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto lb = run_motbench("leaderboard --datasets " + dir.string() +
                               " --presets ab3dmot --out " + (dir / "lb").string());
  ASSERT_EQ(lb.exit_code, 0) << lb.err;
  const nlohmann::json eval = nlohmann::json::parse(read_whole_file(dir / "eval.json"));
  const nlohmann::json board = nlohmann::json::parse(read_whole_file(dir / "lb/leaderboard.json"));
  std::size_t compared = 0;
  for (const auto& b : board["boards"])
    if (b["source"] == "radar")
      for (const char* cls : {"car", "pedestrian", "cyclist"}) {
        const double in_memory = b["rows"][0]["classes"][cls]["HOTA"].get<double>();
        EXPECT_GT(in_memory, 0.02) << cls;
        EXPECT_NEAR(eval["classes"][cls]["HOTA"].get<double>(), in_memory, 1e-6) << cls;
        ++compared;
      }
  EXPECT_EQ(compared, 3u);
}

TEST(SimulateCommand, AnExportEvaluatesFromItsFilesAsInMemory) {
  const test::TempFolder dir("simulate_eval");
  ASSERT_EQ(run_motbench("simulate --sensor radar --sequences 3 --frames 60 --objects 40 --out " +
                         dir.string())
                .exit_code,
            0);
  expect_files_evaluate_as_in_memory(dir);
  fs::remove_all(dir);
}

TEST(SimulateCommand, AViewOfDelftExportEvaluatesFromItsFiles) {
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/vod");
  const test::TempFolder dir("simulate_vod_eval");
  const auto r = run_motbench("simulate --from vod --split val --sensor radar --data " +
                              test::data_dir() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_files_evaluate_as_in_memory(dir);  // Misc rows used to stop eval (issue 17)
  fs::remove_all(dir);
}

TEST(SimulateCommand, HelpDocumentsEveryOption) {
  const auto r = run_motbench("simulate --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--sensor", "--sequences", "--val-sequences", "--frames", "--objects",
                             "--seed", "--ego-translation-noise", "--ego-yaw-noise", "--from",
                             "--split", "--false-positives", "--data", "--out"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  const auto fit = run_motbench("sensor-fit --help");
  for (const char* option : {"--dataset", "--detections", "--split", "--out", "--name",
                             "--match-distance", "--seed", "--replicas", "--fidelity-seeds",
                             "--fidelity-tolerance", "--fidelity-out", "--threads", "--data"})
    EXPECT_NE(fit.out.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace motbench
