// Datasets in KITTI layout and their detection sources: KITTI splits and PointRCNN counts (the
// figures of shared/data/README.md), View-of-Delft labels against the radar JSON's ground truth,
// SMURF detections and radar summaries checked by hand against 0008.json, labels as
// detections with dropped classes and frames, tracker results written and fed back in, lazy
// loading, and the catalogue's names.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/data/ab3dmot_detection_file.hpp"
#include "core/data/dataset_summary.hpp"
#include "core/data/kitti_layout_dataset.hpp"
#include "core/data/labels_as_detections.hpp"
#include "core/data/smurf_detection_file.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/io/text_file.hpp"
#include "data_test_support.hpp"
#include "support/temp_folder.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

KittiLayoutDataset kitti() {
  return KittiLayoutDataset(detect_kitti_layout(test::kitti_dir(), "kitti"));
}

TEST(KittiLayoutDataset, KittiSplitsSourcesAndPointRcnnCounts) {
  MOTBENCH_REQUIRE_DIR(test::kitti_dir());
  const KittiLayoutDataset ds = kitti();
  EXPECT_EQ(ds.convention(), FileConvention::KittiCamera);
  EXPECT_EQ(ds.protocol(), "kitti");
  EXPECT_EQ(ds.splits(), (std::vector<std::string>{"all", "train", "val"}));
  EXPECT_EQ(ds.sequences("all").size(), 21u);
  EXPECT_EQ(ds.sequences("train"),
            (std::vector<std::string>{"0000", "0002", "0003", "0004", "0005", "0007", "0009",
                                      "0011", "0017", "0020"}));
  EXPECT_EQ(ds.sequences("val"),
            (std::vector<std::string>{"0001", "0006", "0008", "0010", "0012", "0013", "0014",
                                      "0015", "0016", "0018", "0019"}));
  EXPECT_EQ(ds.num_frames("0001"), 447u);
  EXPECT_EQ(ds.detection_sources(), (std::vector<std::string>{"pointrcnn", "labels"}));
  test::expect_input_error([&] { ds.sequences("test"); }, "", "split", "unknown split 'test'");
  test::expect_input_error([&] { ds.load("0000", {"smurf"}); }, "", "detections",
                           "unknown detection source 'smurf'");

  // README: Car 48,553 boxes, Pedestrian 23,462, Cyclist 8,456; val = 3,908 frames.
  const DatasetSummary all = summarize_dataset(ds, "all", {"pointrcnn"});
  const auto& pointrcnn = all.sources.at(0).classes;
  EXPECT_EQ(pointrcnn.at(Category::Car).detections, 48553u);
  EXPECT_EQ(pointrcnn.at(Category::Pedestrian).detections, 23462u);
  EXPECT_EQ(pointrcnn.at(Category::Cyclist).detections, 8456u);
  EXPECT_EQ(pointrcnn.size(), 3u);
  EXPECT_EQ(summarize_dataset(ds, "val", {}).frames, 3908u);
  // Scores are logits, about -1 ... 16.
  EXPECT_GT(pointrcnn.at(Category::Car).score_quantiles[4], 15.0);
  EXPECT_LT(pointrcnn.at(Category::Car).score_quantiles[0], 0.0);
}

TEST(KittiLayoutDataset, PointRcnnRowByHand) {
  MOTBENCH_REQUIRE_DIR(test::kitti_dir());
  // pointrcnn_Car/0000.txt line 1: "0,2,298.3125,165.1800,458.2292,293.4391,8.2981,1.9605,
  // 1.8137,4.7549,-4.5720,1.8435,13.5308,-2.1125,-1.7867" (h w l x y z rotation_y).
  const Sequence s = kitti().load("0000", {"pointrcnn"});
  const Detection& d = s.detections.at("pointrcnn")[0][0];
  EXPECT_EQ(d.category, Category::Car);
  EXPECT_DOUBLE_EQ(d.score, 8.2981);
  EXPECT_NEAR(d.box.x, 13.5308, 1e-12);
  EXPECT_NEAR(d.box.y, 4.5720, 1e-12);
  EXPECT_NEAR(d.box.z, -1.8435 + 1.9605 / 2, 1e-12);
  EXPECT_NEAR(d.box.yaw, 2.1125 - std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(d.box.l, 4.7549);
  ASSERT_TRUE(d.image_box.has_value());
  EXPECT_DOUBLE_EQ(d.image_box->x2, 458.2292);
  EXPECT_DOUBLE_EQ(d.alpha, -1.7867);
  EXPECT_DOUBLE_EQ(s.timestamps[10], 1.0);
  ASSERT_TRUE(s.calibration.has_value());
}

TEST(KittiLayoutDataset, VodLabelBoxAgreesWithTheRadarJsonGroundTruth) {
  MOTBENCH_REQUIRE_DIR(test::vod_dir() + "/radar");
  const KittiLayoutDataset ds(detect_kitti_layout(test::vod_dir(), "vod"));
  EXPECT_EQ(ds.convention(), FileConvention::VodRadar);
  EXPECT_EQ(ds.protocol(), "vod");
  EXPECT_EQ(ds.sequences("val"), (std::vector<std::string>{"0000", "0008", "0012", "0018"}));
  EXPECT_EQ(ds.sequences("all").size(), 17u);
  const Sequence s = ds.load("0008", {});
  // radar/0008.json frame 03575: the first car, global id 1686 = label id 7 + 1679.
  const auto j = nlohmann::json::parse(read_text_file(test::vod_dir() + "/radar/0008.json"));
  const auto& box = j["ground_truth_bboxes_hwlxyza"]["03575"]["car"][0];
  EXPECT_EQ(j["ground_truth_IDs"][0][0].get<int>(), 1686);  // a list, one entry per frame
  const GroundTruthObject& g = s.ground_truth[0][0];
  EXPECT_EQ(g.track_id, 7);
  EXPECT_EQ(g.category, Category::Car);
  EXPECT_NEAR(g.box.h, box[0].get<double>(), 1e-12);
  EXPECT_NEAR(g.box.w, box[1].get<double>(), 1e-12);
  EXPECT_NEAR(g.box.l, box[2].get<double>(), 1e-12);
  EXPECT_NEAR(g.box.x, box[3].get<double>(), 1e-12);
  EXPECT_NEAR(g.box.y, box[4].get<double>(), 1e-12);
  EXPECT_NEAR(g.box.z, box[5].get<double>(), 1e-12);
  EXPECT_NEAR(wrap_angle(g.box.yaw - box[6].get<double>()), 0.0, 1e-12);
}

TEST(KittiLayoutDataset, SmurfDetectionsAndRadarSummariesByHand) {
  MOTBENCH_REQUIRE_DIR(test::vod_dir() + "/detections/smurf");
  const KittiLayoutDataset ds(detect_kitti_layout(test::vod_dir(), "vod"));
  EXPECT_EQ(ds.detection_sources(), (std::vector<std::string>{"smurf", "labels"}));
  EXPECT_TRUE(ds.has_detections("0008", "smurf"));
  EXPECT_FALSE(ds.has_detections("0000", "smurf"));
  const Sequence s = ds.load("0008", {"smurf"});
  const auto& f0 = s.detections.at("smurf")[0];
  // Frame 03575: 5 cars, 1 pedestrian, 1 cyclist; bbox_mask rows in that order.
  ASSERT_EQ(f0.size(), 7u);
  const Detection& ped = f0[5];
  EXPECT_EQ(ped.category, Category::Pedestrian);
  EXPECT_DOUBLE_EQ(ped.score, 0.4801);
  // [1.68, 0.6896, 0.7044, 3.2858846523306267, -2.484136950955377, -0.45729226556055425,
  //  -0.46599632679489655]
  EXPECT_DOUBLE_EQ(ped.box.h, 1.68);
  EXPECT_DOUBLE_EQ(ped.box.l, 0.7044);
  EXPECT_DOUBLE_EQ(ped.box.x, 3.2858846523306267);
  EXPECT_DOUBLE_EQ(ped.box.z, -0.45729226556055425);
  EXPECT_DOUBLE_EQ(ped.box.yaw, -0.46599632679489655);
  // Its 7 radar points (computed from the JSON by hand, python): mean velocity_r_compensated
  // -0.35620907906975063, mean RCS -16.92904281616211.
  ASSERT_TRUE(ped.radar.has_value());
  EXPECT_EQ(ped.radar->num_points, 7);
  EXPECT_NEAR(ped.radar->mean_radial_velocity, -0.35620907906975063, 1e-12);
  EXPECT_NEAR(ped.radar->mean_rcs, -16.92904281616211, 1e-9);
  EXPECT_EQ(f0[6].category, Category::Cyclist);
  EXPECT_EQ(f0[6].radar->num_points, 5);
  EXPECT_NEAR(f0[6].radar->mean_radial_velocity, -0.011658045090734958, 1e-12);
  // The same points' velocity_r, as measured by the moving radar (python, by hand).
  ASSERT_TRUE(ped.radar->mean_relative_radial_velocity.has_value());
  EXPECT_NEAR(*ped.radar->mean_relative_radial_velocity, -1.0698912824903215, 1e-12);
  EXPECT_NEAR(*f0[6].radar->mean_relative_radial_velocity, -0.7869540214538574, 1e-12);
  // The points' (x, y) sample covariance (python, by hand; their mean (3.326, -2.566) lies
  // inside the box: positions are in the radar frame, the tracking frame).
  ASSERT_TRUE(ped.radar->point_covariance_xy.has_value());
  EXPECT_NEAR((*ped.radar->point_covariance_xy)[0], 0.02194176968914906, 1e-12);
  EXPECT_NEAR((*ped.radar->point_covariance_xy)[1], -0.001157771167155055, 1e-12);
  EXPECT_NEAR((*ped.radar->point_covariance_xy)[2], 0.0021855883792990683, 1e-12);
  EXPECT_NEAR((*f0[6].radar->point_covariance_xy)[2], 0.11580399897313783, 1e-12);
  EXPECT_EQ(f0[0].radar->num_points, 0);  // the first car has no radar point inside
  EXPECT_FALSE(f0[0].radar->point_covariance_xy.has_value());
  EXPECT_FALSE(f0[0].radar->mean_relative_radial_velocity.has_value());
  EXPECT_DOUBLE_EQ(f0[0].score, 0.2786);
  // time_stamp_info: microseconds, 0.1 s apart.
  EXPECT_NEAR(s.timestamps[1], 0.1, 1e-6);
  EXPECT_NEAR(s.timestamps[34], 3.4, 1e-6);
}

TEST(Ab3dmotDetectionFile, RowByHandAndBadInputNamesLineAndField) {
  const std::string row = "3,1,10,20,30,40,0.75,1.7,0.6,0.8,2.0,1.5,12.0,0.1,-0.2\n";
  const auto frames = parse_ab3dmot_detections("d.csv", row, 5);
  ASSERT_EQ(frames[3].size(), 1u);
  const Detection& d = frames[3][0];
  EXPECT_EQ(d.category, Category::Pedestrian);  // type 1
  EXPECT_DOUBLE_EQ(d.score, 0.75);
  EXPECT_DOUBLE_EQ(d.box.x, 12.0);              // z_cam
  EXPECT_DOUBLE_EQ(d.box.y, -2.0);              // -x_cam
  EXPECT_NEAR(d.box.z, -1.5 + 1.7 / 2, 1e-12);  // -y_cam + h / 2
  EXPECT_NEAR(d.box.yaw, -0.1 - std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(d.box.l, 0.8);
  const auto fails = [](const std::string& content, const std::string& line,
                        const std::string& text) {
    try {
      parse_ab3dmot_detections("d.csv", content, 5);
      ADD_FAILURE() << "accepted: " << content;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "d.csv");
      EXPECT_EQ(e.where(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  fails("3,4,10,20,30,40,0.75,1.7,0.6,0.8,2.0,1.5,12.0,0.1,-0.2\n", "1", "unknown class code '4'");
  fails("3,1,10,20,30,40,0.75,1.7,0.6,0.8,2.0,1.5,12.0,0.1\n", "1", "15");
  fails(row + "2,1,10,20,30,40,0.75,1.7,0.6,0.8,2.0,1.5,12.0,0.1,-0.2\n", "2", "out of order");
  fails("7,1,10,20,30,40,0.75,1.7,0.6,0.8,2.0,1.5,12.0,0.1,-0.2\n", "1", "beyond");
  fails("3,1,10,20,30,40,0.75,1.7,0,0.8,2.0,1.5,12.0,0.1,-0.2\n", "1", "not positive");
  fails("3,1,10,20,30,40,nan,1.7,0.6,0.8,2.0,1.5,12.0,0.1,-0.2\n", "1", "score");
}

TEST(SmurfDetectionFile, BadInputNamesJsonPathAndField) {
  const std::string ok = R"({"ordered_frame_info": ["07"], "time_stamp_info": [0],
      "ground_truth_bboxes_hwlxyza": {"07": {"car": [[1.5, 1.8, 4, 10, 0, 0, 0]]}},
      "bboxes_score": {"07": {"car": [0.5]}}})";
  EXPECT_EQ(parse_smurf_detections("s.json", ok, 1).detections[0].size(), 1u);
  std::string six = ok;
  six.replace(six.find("[1.5, 1.8, 4, 10, 0, 0, 0]"), 26, "[1.5, 1.8, 4, 10, 0, 0]");
  test::expect_input_error([&] { parse_smurf_detections("s.json", six, 1); },
                           "/ground_truth_bboxes_hwlxyza/07/car/0", "box", "has 6 numbers");
  std::string bus = ok;
  bus.replace(bus.find("\"car\": [[1.5"), 5, "\"bus\"");
  test::expect_input_error([&] { parse_smurf_detections("s.json", bus, 1); },
                           "/ground_truth_bboxes_hwlxyza/07/bus", "class", "unknown class 'bus'");
  test::expect_input_error([&] { parse_smurf_detections("s.json", ok, 2); }, "/ordered_frame_info",
                           "ordered_frame_info", "lists 1 frames, the sequence has 2");
}

TEST(LabelsAsDetections, DropClassesAndFramesCountedByHand) {
  MOTBENCH_REQUIRE_DIR(test::kitti_dir());
  // label_02/0000.txt frame 0: DontCare x2, Van, Cyclist, Pedestrian.
  const KittiLayoutDataset ds = kitti();
  const std::string source = "labels:drop=cyclist+van:keep-every=2:drop-frames=4-6+10";
  const Sequence s = ds.load("0000", {"labels", source});
  const auto& all = s.detections.at("labels");
  const auto& thin = s.detections.at(source);
  ASSERT_EQ(all[0].size(), 3u);  // DontCare regions are never detections
  EXPECT_EQ(all[0][0].category, Category::Van);
  EXPECT_EQ(all[0][0].score, 1.0);
  ASSERT_EQ(thin[0].size(), 1u);
  EXPECT_EQ(thin[0][0].category, Category::Pedestrian);
  EXPECT_TRUE(thin[1].empty());  // odd frames dropped by keep-every=2
  EXPECT_TRUE(thin[4].empty() && thin[6].empty() && thin[10].empty());
  EXPECT_FALSE(thin[2].empty());
  EXPECT_EQ(
      thin[8].size(), all[8].size() - [&] {
        std::size_t n = 0;
        for (const auto& d : all[8])
          n += d.category == Category::Cyclist || d.category == Category::Van;
        return n;
      }());
  test::expect_input_error([] { parse_labels_source("labels:drop=bus"); }, "", "detections",
                           "unknown class 'bus'");
  test::expect_input_error([] { parse_labels_source("labels:keep-every=0"); }, "", "detections",
                           "at least 1");
}

TEST(TrackingResultsFile, WrittenInEachConventionAndReadBackAsDetections) {
  PerFrame<TrackedObject> frames(3);
  TrackedObject o;
  o.track_id = 5;
  o.category = Category::Car;
  o.box = Box{10, 2, 0.8, 4, 1.8, 1.6, 0.3};
  o.score = 0.9;
  o.alpha = -1.5;
  frames[0].push_back(o);
  o.image_box = ImageBox{1, 2, 30, 40};
  o.category = Category::Pedestrian;
  frames[2].push_back(o);
  // KITTI camera: h w l, x = -y, y = -(z - h / 2) (bottom centre), z = x, rotation_y = -yaw - pi/2.
  const std::string kitti = format_tracking_results(frames, FileConvention::KittiCamera);
  std::stringstream lines(kitti);
  std::string first;
  std::getline(lines, first);
  KittiTrackingReadOptions results;
  results.require_score = true;
  const auto rows = parse_kitti_tracking("r", kitti, results);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].frame, 0);
  EXPECT_EQ(rows[0].track_id, 5);
  EXPECT_EQ(rows[0].type, "Car");
  EXPECT_EQ(rows[0].image_box.x1, -1);  // no matched detection's 2D box
  EXPECT_DOUBLE_EQ(rows[0].x, -2.0);
  EXPECT_NEAR(rows[0].y, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(rows[0].z, 10.0);
  EXPECT_NEAR(rows[0].rot, -0.3 - std::numbers::pi / 2, 1e-6);
  EXPECT_EQ(*rows[0].score, 0.9);
  EXPECT_EQ(rows[1].type, "Pedestrian");
  EXPECT_EQ(rows[1].image_box.x2, 30);
  EXPECT_EQ(first.substr(first.rfind(' ') + 1), "0.900000");  // score last

  const std::string vod = format_tracking_results(frames, FileConvention::VodRadar);
  EXPECT_EQ(vod.substr(vod.find(' ', 2) + 1, 3), "car");
  for (FileConvention c : {FileConvention::KittiCamera, FileConvention::VodRadar}) {
    const auto text = format_tracking_results(frames, c);
    const PerFrame<Detection> back = parse_tracking_results_as_detections("r", text, 3, c);
    ASSERT_EQ(back[0].size(), 1u);
    EXPECT_TRUE(back[1].empty());
    EXPECT_NEAR(back[2][0].box.x, 10, 1e-6);
    EXPECT_NEAR(back[2][0].box.z, 0.8, 1e-6);
    EXPECT_NEAR(back[2][0].box.yaw, 0.3, 1e-6);
    EXPECT_EQ(back[2][0].category, Category::Pedestrian);
    EXPECT_FALSE(back[0][0].image_box.has_value());
    EXPECT_EQ(back[2][0].image_box->y2, 40);
  }
  try {  // 17 columns: no score
    parse_tracking_results_as_detections("r", "0 1 Car 0 0 -1 1 2 3 4 1 1 1 1 1 1 0\n", 3,
                                         FileConvention::KittiCamera);
    ADD_FAILURE() << "a results row without score was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "r");
    EXPECT_EQ(e.where(), "1");
    // A detections file may add radar columns after the score.
    EXPECT_NE(std::string(e.what()).find("expected 18 to 22 columns, found 17"), std::string::npos)
        << e.what();
  }
}

TEST(TrackingResultsFile, DetectionsCarryRadarColumnsAfterTheScore) {
  const std::string rows =
      "0 -1 Car 0 0 -1 1 2 3 4 1.5 1.6 3.9 2 1 10 0 0.9 7 -1.25 -12.5\n"
      "0 -1 Car 0 0 -1 1 2 3 4 1.5 1.6 3.9 2 1 20 0 0.8 3 0.5 -4 -2.75\n"
      "1 -1 Car 0 0 -1 1 2 3 4 1.5 1.6 3.9 2 1 10 0 0.7\n";
  const auto d = parse_tracking_results_as_detections("r", rows, 2, FileConvention::KittiCamera);
  ASSERT_EQ(d[0].size(), 2u);
  ASSERT_TRUE(d[0][0].radar.has_value());
  EXPECT_EQ(d[0][0].radar->num_points, 7);
  EXPECT_EQ(d[0][0].radar->mean_radial_velocity, -1.25);
  EXPECT_EQ(d[0][0].radar->mean_rcs, -12.5);
  EXPECT_FALSE(d[0][0].radar->mean_relative_radial_velocity.has_value());
  EXPECT_EQ(d[0][1].radar->mean_relative_radial_velocity, std::optional<double>(-2.75));
  EXPECT_FALSE(d[1][0].radar.has_value());
  // Written back as read.
  KittiTrackingRow r;
  r.type = "Car";
  r.h = r.w = r.l = 1;
  r.score = 0.5;
  r.radar = RadarSummary{3, 0.5, -4, -2.75, std::nullopt};
  EXPECT_EQ(format_kitti_tracking_row(r, NumberFormat::Shortest),
            "0 -1 Car 0 0 -10 0 0 0 0 1 1 1 0 0 0 0 0.5 3 0.5 -4 -2.75\n");
  // A box without points (written so by simulate for a box the radar did not reflect from).
  const auto empty = parse_tracking_results_as_detections(
      "r", "0 -1 Car 0 0 -1 1 2 3 4 1.5 1.6 3.9 2 1 10 0 0.9 0 0 0\n", 1,
      FileConvention::KittiCamera);
  ASSERT_TRUE(empty[0][0].radar.has_value());
  EXPECT_EQ(empty[0][0].radar->num_points, 0);
  r.radar = RadarSummary{};
  EXPECT_EQ(format_kitti_tracking_row(r, NumberFormat::Shortest),
            "0 -1 Car 0 0 -10 0 0 0 0 1 1 1 0 0 0 0 0.5 0 0 0\n");
  // Tracks carry none; a detection's point count is a count; three or four columns.
  const test::TempFolder dir("radar_columns");
  const std::string tracks = (dir.path() / "tracks.txt").string();
  std::ofstream(tracks) << "0 1 Car 0 0 -1 1 2 3 4 1.5 1.6 3.9 2 1 10 0 0.9 7 -1.25 -12.5\n";
  EXPECT_THROW(read_tracking_results(tracks, 1, FileConvention::KittiCamera), InputError);
  for (const auto& [row, field] :
       {std::pair{"0 -1 Car 0 0 -1 1 2 3 4 1 1 1 2 1 10 0 0.9 -1 1 1\n", "radar_points"},
        std::pair{"0 -1 Car 0 0 -1 1 2 3 4 1 1 1 2 1 10 0 0.9 2.5 1 1\n", "radar_points"},
        std::pair{"0 -1 Car 0 0 -1 1 2 3 4 1 1 1 2 1 10 0 0.9 2 1\n", "column 19"},
        std::pair{"0 -1 Car 0 0 -1 1 2 3 4 1 1 1 2 1 10 0 0.9 2 1 nan\n", "rcs"}}) {
    try {
      parse_tracking_results_as_detections("r", row, 1, FileConvention::KittiCamera);
      ADD_FAILURE() << "accepted: " << row;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  }
}

TEST(KittiLayoutDataset, ResultsOfAnyTrackerAreADetectionSource) {
  MOTBENCH_REQUIRE_DIR(test::kitti_dir());
  const KittiLayoutDataset ds = kitti();
  const Sequence s = ds.load("0000", {"labels"});
  PerFrame<TrackedObject> tracks(s.num_frames());
  std::size_t n = 0;
  for (std::size_t f = 0; f < s.num_frames(); ++f)
    for (const Detection& d : s.detections.at("labels")[f]) {
      tracks[f].push_back(
          TrackedObject{static_cast<int>(n++), d.category, d.box, 0.5, d.image_box, d.alpha});
    }
  const test::TempFolder dir("results_source");
  write_tracking_results_file((dir / "0000.txt").string(), tracks, FileConvention::KittiCamera);
  const std::string source = "results:" + dir.string();
  EXPECT_TRUE(ds.has_detections("0000", source));
  EXPECT_FALSE(ds.has_detections("0001", source));
  const auto back = ds.load("0000", {source}).detections.at(source);
  for (std::size_t f = 0; f < s.num_frames(); ++f) {
    ASSERT_EQ(back[f].size(), tracks[f].size());
    for (std::size_t i = 0; i < back[f].size(); ++i) {
      EXPECT_NEAR(back[f][i].box.x, tracks[f][i].box.x, 1e-6);
      EXPECT_EQ(back[f][i].score, 0.5);
    }
  }
}

TEST(KittiLayoutDataset, LoadsLazilyOneSequenceAtATime) {
  // Sequence 0001's label file is broken: listing and loading 0000 never read it.
  const test::TempFolder dir("lazy_dataset");
  write_file_atomically((dir / "evaluate_tracking.seqmap").string(),
                        "0000 empty 000000 000003\n0001 empty 000000 000004\n");
  write_file_atomically((dir / "label_02/0000.txt").string(),
                        "0 0 Car 0 0 -1 1 2 3 4 1.5 1.6 4 1 1 10 0\n");
  write_file_atomically((dir / "label_02/0001.txt").string(), "0 0 Car 0 0 -1 1 2 3 4 1.5\n");
  write_file_atomically((dir / "detections/mydet/0000.txt").string(),
                        "2 -1 Car 0 0 -1 -1 -1 -1 -1 1.5 1.6 4 1 1 10 0 0.7\n");
  const KittiLayoutDataset ds(detect_kitti_layout(dir.string(), "tiny"));
  EXPECT_EQ(ds.sequences("all"), (std::vector<std::string>{"0000", "0001"}));
  EXPECT_EQ(ds.num_frames("0001"), 4u);
  EXPECT_EQ(ds.detection_sources(), (std::vector<std::string>{"mydet", "labels"}));
  const Sequence s = ds.load("0000", {"mydet"});
  EXPECT_EQ(s.ground_truth[0].size(), 1u);
  EXPECT_EQ(s.detections.at("mydet")[2].size(), 1u);
  EXPECT_DOUBLE_EQ(s.detections.at("mydet")[2][0].score, 0.7);
  EXPECT_FALSE(ds.has_detections("0001", "mydet"));
  try {
    ds.load("0001", {});
    ADD_FAILURE() << "the broken label file was not noticed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "label_02/0001.txt").string());
    EXPECT_EQ(e.where(), "1");
  }
}

}  // namespace
}  // namespace motbench
