// Error catalogue: every reader, fed each kind of bad input (truncated line, missing or extra
// columns, text where a number belongs, NaN/Inf, sizes <= 0, frames out of order or range,
// duplicate ids, unknown classes or components, wrong JSON types, empty files, a folder, an
// unreadable file), throws one InputError whose one-line message names the file, the line (or
// JSON path) and the field — never a crash, never a silent acceptance.
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "bad_input_cases.hpp"
#include "core/data/ab3dmot_detection_file.hpp"
#include "core/data/ego_pose_file.hpp"
#include "core/data/ground_truth_file.hpp"
#include "core/data/kitti_calibration_file.hpp"
#include "core/data/seqmap_file.hpp"
#include "core/data/smurf_detection_file.hpp"
#include "core/data/tracking_results_file.hpp"
#include "core/io/text_file.hpp"
#include "core/sim/sensor_model.hpp"
#include "optim/journal.hpp"
#include "optim/space.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {
namespace {

using test::BadInput;
using test::byte_at;
using test::kLabelRow;
using test::Reader;
using test::replaced;
using test::TempFolder;
using test::tracking_format_cases;
using test::with_column;

const std::string kVodRow = "0 1 cyclist 0 0 -1.5 100 150 200 250 1.5 0.6 1.8 10.0 2.0 -1.0 -1.57";
const std::string kCsvRow = "0,2,100,150,200,250,0.9,1.5,1.6,3.9,2.0,1.7,20.0,-1.57,-1.5";
const std::string kSmurf = R"({"ordered_frame_info": ["00100", "00101"],
  "time_stamp_info": [1000000, 1100000],
  "ground_truth_bboxes_hwlxyza": {"00100": {"car": [[1.5, 1.6, 3.9, 10.0, 2.0, -1.0, 0.1]]}},
  "bboxes_score": {"00100": {"car": [0.9]}}})";
const std::string kCalib =
    "P2: 7 0 6 4 0 7 1 0 0 0 1 0\nR_rect 1 0 0 0 1 0 0 0 1\nTr_velo_cam 0 -1 0 0 0 0 -1 0 1 0 0 "
    "0\n";
const std::string kPose = "1 0 0 0 0 1 0 0 0 0 1 0";
const nlohmann::json kJournalIdentity = {{"class", "car"}};
const std::string kJournalHeader = R"({"motbench_study_journal": 1, "identity": {"class": "car"}})"
                                   "\n";
const std::string kJournalEntry =
    R"({"stage": "train", "point": [0.5, 3], "scores": {"HOTA": 0.5, "DetA": 0.4, "AssA": 0.6,)"
    R"( "MOTA": 0.3, "IDF1": 0.55}, "seconds": 0.01})"
    "\n";

const std::vector<Reader>& readers() {
  static const std::vector<Reader> all = {
      {"KittiLabels", "label.txt",
       [](const std::string& p) {
         (void)read_ground_truth_file(p, 5, FileConvention::KittiCamera);
       },
       kLabelRow + "\n"},
      {"KittiResults", "results.txt",
       [](const std::string& p) {
         (void)read_tracking_results_as_detections(p, 5, FileConvention::KittiCamera);
       },
       kLabelRow + " 0.9\n"},
      {"Ab3dmotCsv", "detections.csv",
       [](const std::string& p) { (void)read_ab3dmot_detection_file(p, 5); }, kCsvRow + "\n"},
      {"VodLabels", "vod_label.txt",
       [](const std::string& p) { (void)read_ground_truth_file(p, 5, FileConvention::VodRadar); },
       kVodRow + "\n"},
      {"SmurfJson", "smurf.json",
       [](const std::string& p) { (void)read_smurf_detection_file(p, 2); }, kSmurf},
      {"Seqmap", "evaluate_tracking.seqmap",
       [](const std::string& p) { (void)read_seqmap_file(p); }, "0000 empty 000000 10\n"},
      {"Calibration", "calib.txt",
       [](const std::string& p) { (void)read_kitti_calibration_file(p); }, kCalib},
      {"EgoPoses", "poses.txt", [](const std::string& p) { (void)read_ego_pose_file(p, 2); },
       kPose + "\n" + kPose + "\n"},
      {"TrackerConfig", "config.json",
       [](const std::string& p) { (void)build_tracker("ab3dmot", "", p); },
       R"({"pipeline": {"life": {"min_hits": 2}}})"},
      {"ParameterSpace", "space.json", [](const std::string& p) { (void)ParameterSpace::load(p); },
       R"({"parameters": [{"path": "/classes/{class}/life/min_hits", "type": "integer",
                            "bounds": [1, 5]}]})"},
      {"Journal", "journal.jsonl",
       [](const std::string& p) { (void)Journal::resume(p, kJournalIdentity); },
       kJournalHeader + kJournalEntry},
      {"SensorModel", "sensor.json",
       [](const std::string& p) { (void)sim::read_sensor_model_file(p); },
       R"({"name": "s", "classes": {"car": {"position_sigma": [0.1, 0.1, 0.05]}}})"},
  };
  return all;
}

const Reader& reader(const std::string& name) {
  for (const Reader& r : readers())
    if (r.name == name) return r;
  throw std::logic_error("no reader " + name);
}

std::vector<BadInput> csv_cases() {
  const std::string n = "Ab3dmotCsv";
  const auto col = [](std::size_t i, const std::string& v) {
    std::vector<std::string> cols;
    std::stringstream in(kCsvRow);
    for (std::string c; std::getline(in, c, ',');) cols.push_back(c);
    cols.at(i) = v;
    std::string out;
    for (const auto& c : cols) out += (out.empty() ? "" : ",") + c;
    return out + "\n";
  };
  return {
      {n, "TruncatedLine", kCsvRow + "\n" + kCsvRow.substr(0, 14), "2", "y2", "missing"},
      {n, "MissingColumn", replaced(kCsvRow, ",-1.5", "") + "\n", "1", "alpha", "missing"},
      {n, "ExtraColumn", kCsvRow + ",7\n", "1", "column 16", "unexpected extra column"},
      {n, "EmptyField", col(2, ""), "1", "x1", "'' is not a number"},
      {n, "NonNumeric", col(6, "high"), "1", "score", "'high' is not a number"},
      {n, "NaN", col(10, "NaN"), "1", "x", "not finite"},
      {n, "Inf", col(12, "inf"), "1", "z", "not finite"},
      {n, "NegativeSize", col(7, "-1.5"), "1", "h", "box size -1.5 is not positive"},
      {n, "ZeroSize", col(8, "0"), "1", "w", "box size 0 is not positive"},
      {n, "FramesOutOfOrder", col(0, "2") + col(0, "1"), "2", "frame", "out of order"},
      {n, "FrameBeyondSequence", col(0, "7"), "1", "frame", "beyond the sequence's 5 frames"},
      {n, "UnknownClass", col(1, "4"), "1", "type", "unknown class code '4'"},
  };
}

std::vector<BadInput> smurf_cases() {
  const std::string n = "SmurfJson";
  const std::string box = "/ground_truth_bboxes_hwlxyza/00100/car/0";
  const std::string truncated = kSmurf.substr(0, kSmurf.size() / 2);
  // The root's closing brace, where the array opened by "[{" expects "]" or ",".
  const std::string wrong_type =
      replaced(kSmurf, R"("bboxes_score": {)", R"("bboxes_score": [{)") + "]";
  const std::string nan = replaced(kSmurf, "[[1.5,", "[[NaN,");
  return {
      {n, "Truncated", truncated, byte_at(truncated.size()), "", "not valid JSON"},
      {n, "WrongJsonType", wrong_type, byte_at(wrong_type.size() - 2), "", "not valid JSON"},
      {n, "WrongMemberType", replaced(kSmurf, R"({"00100": {"car": [0.9]}})", R"([0.9])"),
       "/bboxes_score", "bboxes_score", "is not an object"},
      {n, "MissingColumn", replaced(kSmurf, "10.0, 2.0, -1.0, 0.1", "10.0, 2.0, -1.0"), box, "box",
       "has 6 numbers, expected 7"},
      {n, "ExtraColumn", replaced(kSmurf, "-1.0, 0.1", "-1.0, 0.1, 5"), box, "box",
       "has 8 numbers, expected 7"},
      {n, "NonNumeric", replaced(kSmurf, "[[1.5,", R"([["1.5",)"), box + "/0", "h",
       "is not a number"},
      {n, "NaN", nan, byte_at(nan.find("NaN")), "", "not valid JSON"},
      {n, "Inf", replaced(kSmurf, "[[1.5,", "[[1e999,"), "", "", "number overflow"},
      {n, "NegativeSize", replaced(kSmurf, "1.6, 3.9", "-1.6, 3.9"), box + "/1", "w",
       "box size -1.6 is not positive"},
      {n, "ZeroSize", replaced(kSmurf, "1.6, 3.9", "1.6, 0"), box + "/2", "l",
       "box size 0 is not positive"},
      {n, "FramesOutOfOrder", replaced(kSmurf, "[1000000, 1100000]", "[1100000, 1000000]"),
       "/time_stamp_info/1", "time_stamp_info", "do not increase"},
      {n, "FramesBeyondSequence",
       replaced(kSmurf, R"(["00100", "00101"])", R"(["00100", "00101", "00102"])"),
       "/ordered_frame_info", "ordered_frame_info", "lists 3 frames, the sequence has 2"},
      {n, "DuplicateFrame", replaced(kSmurf, R"(["00100", "00101"])", R"(["00100", "00100"])"),
       "/ordered_frame_info/1", "ordered_frame_info", "'00100' is listed twice"},
      {n, "UnknownClass", replaced(kSmurf, R"({"car": [[)", R"({"truck": [[)"),
       "/ground_truth_bboxes_hwlxyza/00100/truck", "class", "unknown class 'truck'"},
      {n, "ScoresDoNotMatchBoxes", replaced(kSmurf, "[0.9]", "[0.9, 0.8]"),
       "/bboxes_score/00100/car", "scores", "has 2 scores for 1 boxes"},
      {n, "MissingKey", replaced(kSmurf, R"("time_stamp_info": [1000000, 1100000],)", ""),
       "/time_stamp_info", "time_stamp_info", "is missing"},
  };
}

std::vector<BadInput> seqmap_cases() {
  const std::string n = "Seqmap", ok = "0000 empty 000000 10\n";
  return {
      {n, "TruncatedLine", ok + "0001 empty 0000", "2", "frames", "missing"},
      {n, "ExtraColumn", "0000 empty 000000 10 11\n", "1", "column 5", "unexpected extra column"},
      {n, "NonNumeric", "0000 empty 000000 ten\n", "1", "frames", "'ten' is not an integer"},
      {n, "ZeroFrames", "0000 empty 000000 0\n", "1", "frames", "must be positive"},
      {n, "NegativeFrames", "0000 empty 000000 -3\n", "1", "frames", "must be positive"},
      {n, "FirstFrameNotZero", "0000 empty 000004 10\n", "1", "first frame", "must be 0"},
      {n, "DuplicateSequence", ok + ok, "2", "sequence", "'0000' is listed twice"},
  };
}

std::vector<BadInput> calibration_cases() {
  const std::string n = "Calibration";
  return {
      {n, "MissingKey", replaced(kCalib, "P2:", "P3:"), "", "P2", "is missing"},
      {n, "MissingColumn", replaced(kCalib, "1 0 0 0 1 0 0 0 1", "1 0 0 0 1 0 0 0"), "2", "R_rect",
       "expected 9 numbers, found 8"},
      {n, "ExtraColumn", replaced(kCalib, "0 1 0 0 0\n", "0 1 0 0 0 0\n"), "3", "Tr_velo_cam",
       "expected 12 numbers, found 13"},
      {n, "NonNumeric", replaced(kCalib, "P2: 7", "P2: seven"), "1", "P2",
       "'seven' is not a number"},
      {n, "NaN", replaced(kCalib, "R_rect 1", "R_rect nan"), "2", "R_rect", "not finite"},
      {n, "Inf", replaced(kCalib, "Tr_velo_cam 0", "Tr_velo_cam inf"), "3", "Tr_velo_cam",
       "not finite"},
      {n, "DuplicateKey", kCalib + "P2: 7 0 6 4 0 7 1 0 0 0 1 0\n", "4", "P2", "given twice"},
      {n, "Empty", "", "", "P2", "is missing"},
  };
}

std::vector<BadInput> ego_pose_cases() {
  const std::string n = "EgoPoses", ok = kPose + "\n";
  return {
      {n, "TruncatedLine", ok + kPose.substr(0, 9), "2", "pose",
       "expected 12 or 16 numbers, found 5"},
      {n, "ExtraColumn", ok + kPose + " 1\n", "2", "pose", "found 13"},
      {n, "NonNumeric", ok + replaced(kPose, "1 0 0 0", "1 0 0 x"), "2", "pose[0][3]",
       "'x' is not a number"},
      {n, "NaN", ok + replaced(kPose, "1 0 0 0", "1 nan 0 0"), "2", "pose[0][1]", "not finite"},
      {n, "FramesBeyondSequence", ok + ok + ok, "", "frames", "has 3 poses for a sequence of 2"},
      {n, "Empty", "", "", "frames", "has 0 poses"},
  };
}

std::vector<BadInput> tracker_config_cases() {
  const std::string n = "TrackerConfig";
  return {
      {n, "WrongJsonType", R"({"classes": {"car": {"life": {"min_hits": "three"}}}})",
       "/classes/car/life/min_hits", "min_hits", "must be an integer"},
      {n, "WrongTopLevelType", R"([1, 2])", "/", "", "must be a JSON object"},
      {n, "WrongStageType", R"({"pipeline": {"life": 3}})", "/classes/car/life", "life",
       "must be a JSON object"},
      {n, "UnknownComponent", R"({"pipeline": {"association": {"type": "auction"}}})",
       "/classes/car/association/type", "type", "unknown association component \"auction\""},
      {n, "UnknownParameter", R"({"pipeline": {"life": {"min_hit": 3}}})",
       "/classes/car/life/min_hit", "min_hit", "unknown parameter"},
      {n, "OutOfRange", R"({"classes": {"pedestrian": {"life": {"max_age": -1}}}})",
       "/classes/pedestrian/life/max_age", "max_age", "must be in"},
      {n, "NegativeVariance", R"({"pipeline": {"prediction": {"measurement_variance": -1}}})",
       "/classes/car/prediction/measurement_variance", "measurement_variance", "must be positive"},
      {n, "ZeroInitialVariance", R"({"pipeline": {"prediction": {"initial_variance": 0}}})",
       "/classes/car/prediction/initial_variance", "initial_variance", "must be positive"},
      {n, "UnknownClass", R"({"classes": {"truck": {}}})", "/classes/truck", "truck",
       "unknown class"},
      {n, "NaN", R"({"pipeline": {"similarity": {"threshold": NaN}}})", "byte 43", "",
       "not valid JSON"},
      {n, "Inf", R"({"pipeline": {"similarity": {"threshold": 1e999}}})", "", "",
       "number overflow"},
      {n, "Truncated", R"({"pipeline": {"life": )", "byte 23", "", "not valid JSON"},
      {n, "Empty", "", "byte 1", "", "not valid JSON"},
  };
}

std::vector<BadInput> space_cases() {
  const std::string n = "ParameterSpace";
  const auto space = [](const std::string& parameter) {
    return R"({"parameters": [)" + parameter + "]}";
  };
  const std::string ok =
      R"({"path": "/classes/{class}/life/min_hits", "type": "integer", "bounds": [1, 5]})";
  const std::string nan = space(replaced(ok, "[1, 5]", "[NaN, 5]"));
  return {
      {n, "WrongJsonType", R"({"parameters": {}})", "/parameters", "parameters",
       "not a non-empty array"},
      {n, "WrongBoundsType", space(replaced(ok, "[1, 5]", R"("1 to 5")")), "/parameters/0/bounds",
       "bounds", "two numbers"},
      {n, "MissingColumn", space(replaced(ok, "[1, 5]", "[1]")), "/parameters/0/bounds", "bounds",
       "two numbers"},
      {n, "EmptyBounds", space(replaced(ok, "[1, 5]", "[5, 1]")), "/parameters/0/bounds", "bounds",
       "lower must be below upper"},
      {n, "NonPositiveLogBounds", space(R"({"path": "/a", "type": "log-real", "bounds": [0, 5]})"),
       "/parameters/0/bounds", "bounds", "needs positive bounds"},
      {n, "UnknownType", space(replaced(ok, R"("integer")", R"("float")")), "/parameters/0/type",
       "type", "\"float\""},
      {n, "UnknownKey", space(replaced(ok, "5]}", R"(5], "step": 1})")), "/parameters/0/step",
       "step", "unknown key"},
      {n, "UnknownClass", space(replaced(ok, "5]}", R"(5], "classes": ["truck"]})")),
       "/parameters/0/classes/0", "classes", "unknown class \"truck\""},
      {n, "DuplicateName", space(ok + ", " + ok), "/parameters/1", "name", "already used"},
      {n, "BadPointer", space(replaced(ok, "/classes/{class}/life/min_hits", "classes")),
       "/parameters/0/path", "path", "not a JSON pointer"},
      {n, "NaN", nan, byte_at(nan.find("NaN")), "", "not valid JSON"},
      {n, "Inf", space(replaced(ok, "[1, 5]", "[1, 1e999]")), "", "", "number overflow"},
      {n, "Empty", "", byte_at(0), "", "not valid JSON"},
  };
}

std::vector<BadInput> sensor_model_cases() {
  const std::string n = "SensorModel";
  return {
      {n, "WrongJsonType", R"({"max_range": "far"})", "/max_range", "max_range",
       "must be a number"},
      {n, "WrongClassType", R"({"classes": {"car": 3}})", "/classes/car", "car",
       "must be a JSON object"},
      {n, "UnknownClass", R"({"classes": {"truck": {}}})", "/classes/truck", "truck",
       "unknown key"},
      {n, "UnknownKey", R"({"classes": {"car": {"position_noise": 1}}})",
       "/classes/car/position_noise", "position_noise", "unknown key"},
      {n, "MissingColumn", R"({"classes": {"car": {"size_sigma": [0.1, 0.1]}}})",
       "/classes/car/size_sigma", "size_sigma", "array of 3 numbers"},
      {n, "NegativeSigma", R"({"classes": {"car": {"position_sigma": [0.1, -1, 0]}}})",
       "/classes/car/position_sigma", "position_sigma", "element 1 must be in"},
      {n, "ZeroFalseBoxSize",
       R"({"classes": {"car": {"false_positives": {"box_size": [4, 0, 1.5]}}}})",
       "/classes/car/false_positives/box_size", "box_size", "element 1 must be in"},
      {n, "ProbabilityOutOfRange", R"({"classes": {"car": {"detection_probability": [[0, 1.5]]}}})",
       "/classes/car/detection_probability/0", "detection_probability/0", "in [0, 1]"},
      {n, "RangesOutOfOrder",
       R"({"classes": {"car": {"detection_probability": [[20, 0.9], [10, 0.8]]}}})",
       "/classes/car/detection_probability/1", "detection_probability/1", "increasing"},
      {n, "NaN", R"({"max_range": NaN})", "byte 15", "", "not valid JSON"},
      {n, "Inf", R"({"max_range": 1e999})", "", "", "number overflow"},
      {n, "Empty", "", "byte 1", "", "not valid JSON"},
  };
}

std::vector<BadInput> journal_cases() {
  const std::string n = "Journal";
  return {
      {n, "WrongHeaderType",
       R"({"motbench_study_journal": "1", "identity": {"class": "car"}})"
       "\n",
       "1", "motbench_study_journal", "not a motbench study journal"},
      {n, "OtherStudy", replaced(kJournalHeader, "car", "cyclist") + kJournalEntry, "1", "class",
       "different study"},
      {n, "DamagedLine", kJournalHeader + "{\"stage\": \n" + kJournalEntry, "2", "", "damaged"},
      {n, "WrongPointType", kJournalHeader + replaced(kJournalEntry, "[0.5, 3]", "\"0.5\""), "2",
       "point", "not an array"},
      {n, "NonNumericPoint", kJournalHeader + replaced(kJournalEntry, "[0.5, 3]", "[0.5, \"3\"]"),
       "2", "point", "non-number"},
      {n, "MissingScore", kJournalHeader + replaced(kJournalEntry, R"("HOTA": 0.5, )", ""), "2",
       "HOTA", "missing"},
  };
}

std::vector<BadInput> all_cases() {
  std::vector<BadInput> all;
  const auto add = [&](std::vector<BadInput> c) { all.insert(all.end(), c.begin(), c.end()); };
  add(tracking_format_cases("KittiLabels", kLabelRow, false));
  add(tracking_format_cases("KittiResults", kLabelRow + " 0.9", true));
  add(tracking_format_cases("VodLabels", kVodRow, false));
  add(csv_cases());
  add(smurf_cases());
  add(seqmap_cases());
  add(calibration_cases());
  add(ego_pose_cases());
  add(tracker_config_cases());
  add(space_cases());
  add(sensor_model_cases());
  add(journal_cases());
  return all;
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, NamesFileLineAndField) {
  test::check_bad_input(reader(GetParam().reader), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Readers, BadInputTest, ::testing::ValuesIn(all_cases()),
                         [](const auto& info) {
                           return info.param.reader + "_" + info.param.kind;
                         });

// What every reader shares: its valid sample reads, a folder or a missing file in its place is
// an error naming the path, and so is a file it may not read.
class EveryReader : public ::testing::TestWithParam<Reader> {};

TEST_P(EveryReader, ReadsItsValidSample) {
  TempFolder dir("valid");
  const std::string path = dir.write(GetParam().file_name, GetParam().valid);
  EXPECT_NO_THROW(GetParam().read(path));
}

TEST_P(EveryReader, FolderInsteadOfFile) {
  TempFolder dir("folder");
  const std::string path = dir.file(GetParam().file_name);
  std::filesystem::create_directories(path);
  test::expect_named_error([&] { GetParam().read(path); }, path, "", "", "is a directory");
}

TEST_P(EveryReader, MissingFile) {
  TempFolder dir("missing");
  const std::string path = dir.file(GetParam().file_name);
  if (GetParam().name == "Journal") {  // --resume without a journal starts the study
    GetParam().read(path);
    EXPECT_EQ(nlohmann::json::parse(read_text_file(path)), nlohmann::json::parse(kJournalHeader));
    return;
  }
  test::expect_named_error([&] { GetParam().read(path); }, path, "", "", "cannot be opened");
}

TEST_P(EveryReader, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "skipped: running as root, chmod 000 does not stop reads";
  TempFolder dir("unreadable");
  const std::string path = dir.write(GetParam().file_name, GetParam().valid);
  std::filesystem::permissions(path, std::filesystem::perms::none);
  test::expect_named_error([&] { GetParam().read(path); }, path, "", "", "cannot be opened");
}

INSTANTIATE_TEST_SUITE_P(Readers, EveryReader, ::testing::ValuesIn(readers()),
                         [](const auto& info) { return info.param.name; });

// Empty text files are valid where "nothing" is meaningful: no object, no detection.
TEST(EmptyFile, MeansNoObjectsForPerFrameFiles) {
  TempFolder dir("empty");
  const std::string path = dir.write("empty.txt", "");
  const auto labels = read_ground_truth_file(path, 3, FileConvention::KittiCamera);
  ASSERT_EQ(labels.size(), 3u);
  for (const auto& f : labels) EXPECT_TRUE(f.empty());
  const auto results = read_tracking_results_as_detections(path, 3, FileConvention::VodRadar);
  ASSERT_EQ(results.size(), 3u);
  for (const auto& f : results) EXPECT_TRUE(f.empty());
  const auto csv = read_ab3dmot_detection_file(path, 3);
  ASSERT_EQ(csv.size(), 3u);
  for (const auto& f : csv) EXPECT_TRUE(f.empty());
}

// An empty seqmap is an empty split (KittiLayoutDataset leaves it out); the evaluator, which
// needs sequences to score, refuses it.
TEST(EmptyFile, SeqmapListsNothing) {
  TempFolder dir("empty");
  const std::string path = dir.write("evaluate_tracking.seqmap", "\n");
  EXPECT_TRUE(read_seqmap_file(path).empty());
}

TEST(EmptyFile, SmurfJsonIsAnError) {
  TempFolder dir("empty");
  const std::string path = dir.write("smurf.json", "");
  test::expect_named_error([&] { (void)read_smurf_detection_file(path, 2); }, path, byte_at(0), "",
                           "not valid JSON");
}

}  // namespace
}  // namespace motbench
