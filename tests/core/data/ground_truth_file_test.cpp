// Ground truth files: every real KITTI and View-of-Delft label file reads, writes and reads
// back to the same rows; bad input names file, line and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "core/data/ground_truth_file.hpp"
#include "core/data/kitti_layout_dataset.hpp"
#include "core/data/seqmap_file.hpp"
#include "core/io/text_file.hpp"
#include "data_test_support.hpp"

namespace motbench {
namespace {

double angle_gap(double a, double b) {
  return std::abs(wrap_angle(a - b));
}

bool near(double a, double b, double tol) {
  return a == b || std::abs(a - b) <= tol;
}

// Rows equal field by field; box numbers within `tol` (0: bit for bit), angles modulo 2 pi.
bool same_row(const KittiTrackingRow& a, const KittiTrackingRow& b, double tol) {
  return a.frame == b.frame && a.track_id == b.track_id && a.type == b.type &&
         a.truncation == b.truncation && a.occlusion == b.occlusion && a.alpha == b.alpha &&
         a.image_box.x1 == b.image_box.x1 && a.image_box.y1 == b.image_box.y1 &&
         a.image_box.x2 == b.image_box.x2 && a.image_box.y2 == b.image_box.y2 &&
         near(a.h, b.h, tol) && near(a.w, b.w, tol) && near(a.l, b.l, tol) && near(a.x, b.x, tol) &&
         near(a.y, b.y, tol) && near(a.z, b.z, tol) &&
         angle_gap(a.rot, b.rot) <= std::max(tol, 1e-15) && a.score == b.score;
}

void expect_same_rows(const std::vector<KittiTrackingRow>& a,
                      const std::vector<KittiTrackingRow>& b, double tol, const std::string& file) {
  ASSERT_EQ(a.size(), b.size()) << file;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_row(a[i], b[i], tol))
      ADD_FAILURE() << file << " row " << i << ": "
                    << format_kitti_tracking_row(a[i], NumberFormat::Shortest) << " became "
                    << format_kitti_tracking_row(b[i], NumberFormat::Shortest);
}

struct RoundTrip {
  std::size_t files = 0, rows = 0;
};

// Every labelled sequence of the folder: the dataset's `all` split, the union of its seqmaps
// (KITTI's plain `evaluate_tracking.seqmap` lists only the 11 validation sequences).
RoundTrip round_trip_all(const std::string& dir, FileConvention convention, NumberFormat format,
                         double tol) {
  RoundTrip n;
  const KittiLayoutDataset dataset(detect_kitti_layout(dir, "dataset"));
  EXPECT_EQ(dataset.convention(), convention);
  for (const std::string& sequence : dataset.sequences("all")) {
    const SeqmapEntry e{sequence, dataset.num_frames(sequence)};
    const std::string path = dir + "/label_02/" + e.sequence + ".txt";
    KittiTrackingReadOptions options;
    options.require_sorted_frames = true;
    options.allow_nonpositive_size = true;
    const auto original = read_kitti_tracking_file(path, options);
    const auto gt = read_ground_truth_file(path, e.num_frames, convention);
    const std::string written = format_ground_truth(gt, convention, format);
    const auto again = parse_kitti_tracking(path, written, options);
    expect_same_rows(original, again, tol, path);
    const auto gt_again = parse_ground_truth(path, written, e.num_frames, convention);
    EXPECT_EQ(format_ground_truth(gt_again, convention, format), written) << path;
    ++n.files;
    n.rows += original.size();
  }
  return n;
}

TEST(GroundTruthFile, EveryKittiLabelFileRoundTripsExactly) {
  MOTBENCH_REQUIRE_DIR(test::kitti_dir());
  // KITTI writes six decimals, so the conversion to the tracking frame and back must
  // reproduce every number bit for bit after six-decimal formatting.
  const auto n =
      round_trip_all(test::kitti_dir(), FileConvention::KittiCamera, NumberFormat::Fixed6, 0.0);
  EXPECT_EQ(n.files, 21u);
  EXPECT_GT(n.rows, 30000u);
}

TEST(GroundTruthFile, KittiLabelFileIsRewrittenByteForByte) {
  MOTBENCH_REQUIRE_DIR(test::kitti_dir());
  const std::string path = test::kitti_dir() + "/label_02/0000.txt";
  const auto gt = read_ground_truth_file(path, 154, FileConvention::KittiCamera);
  EXPECT_EQ(format_ground_truth(gt, FileConvention::KittiCamera), read_text_file(path));
}

TEST(GroundTruthFile, EveryVodLabelFileRoundTrips) {
  MOTBENCH_REQUIRE_DIR(test::vod_dir());
  // Full-precision numbers: exact except the box, which passes through the tracking frame.
  const auto n =
      round_trip_all(test::vod_dir(), FileConvention::VodRadar, NumberFormat::Shortest, 1e-9);
  EXPECT_EQ(n.files, 17u);
  EXPECT_GT(n.rows, 90000u);
}

TEST(GroundTruthFile, KittiObjectInTheTrackingFrame) {
  MOTBENCH_REQUIRE_DIR(test::kitti_dir());
  // label_02/0000.txt line 4: "0 1 Cyclist 0 0 -1.936993 737.619499 161.531951 931.112229
  // 374.000000 1.739063 0.824591 1.785241 1.640400 1.675660 5.776261 -1.675458".
  const auto gt = read_ground_truth_file(test::kitti_dir() + "/label_02/0000.txt", 154,
                                         FileConvention::KittiCamera);
  ASSERT_EQ(gt.size(), 154u);
  const GroundTruthObject& c = gt[0][3];
  EXPECT_EQ(c.category, Category::Cyclist);
  EXPECT_EQ(c.track_id, 1);
  EXPECT_NEAR(c.box.x, 5.776261, 1e-12);
  EXPECT_NEAR(c.box.y, -1.640400, 1e-12);
  EXPECT_NEAR(c.box.z, -1.675660 + 1.739063 / 2, 1e-12);
  EXPECT_NEAR(c.box.yaw, 1.675458 - std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(c.box.l, 1.785241);
  ASSERT_TRUE(c.image_box.has_value());
  EXPECT_EQ(c.image_box->y2, 374.0);
  EXPECT_EQ(gt[0][0].category, Category::DontCare);
  EXPECT_EQ(gt[0][2].category, Category::Van);
}

TEST(GroundTruthFile, VodClassMapping) {
  MOTBENCH_REQUIRE_DIR(test::vod_dir());
  const auto gt =
      read_ground_truth_file(test::vod_dir() + "/label_02/0008.txt", 35, FileConvention::VodRadar);
  // Frame 0: car 7, six parked bicycles (not cyclists), cars 8, 9, pedestrians 0, 10, 11, 13.
  ASSERT_EQ(gt[0].size(), 13u);
  EXPECT_EQ(gt[0][0].category, Category::Car);
  EXPECT_EQ(gt[0][1].type, "bicycle");
  EXPECT_EQ(gt[0][1].category, Category::Other);
  EXPECT_EQ(gt[0][9].category, Category::Pedestrian);
  EXPECT_EQ(gt[0][9].track_id, 0);
  EXPECT_NEAR(gt[0][0].box.z, -0.4555357045186039, 1e-15);  // the radar frame is the tracking frame
}

const std::string kRow = "0 3 Car 0 0 -1.5 10 20 30 40 1.5 1.6 4.0 1.0 1.5 10.0 0.1";

TEST(GroundTruthFile, BadInputNamesLineAndField) {
  const auto parse = [](const std::string& content, std::size_t frames = 10) {
    return parse_ground_truth("gt.txt", content, frames, FileConvention::KittiCamera);
  };
  EXPECT_EQ(parse(kRow + "\n")[0].size(), 1u);
  test::expect_input_error([&] { parse("0 3 Car 0 0 -1.5 10 20 30 40 1.5 1.6 4.0\n"); }, "1", "x",
                           "expected 17 to 18 columns, found 13");
  test::expect_input_error([&] { parse(kRow + "\n0 4 Car 0 0 x 10 20 30 40 1.5 1.6 4 1 1 1 0\n"); },
                           "2", "alpha", "'x' is not a number");
  test::expect_input_error([&] { parse("0 3 Car 0 0 -1.5 10 20 30 40 1.5 0 4.0 1 1 1 0\n"); }, "1",
                           "w", "not positive");
  test::expect_input_error([&] { parse("0 3 Car 0 0 -1.5 10 20 30 40 -2 1 4.0 1 1 1 0\n"); }, "1",
                           "h", "not positive");
  test::expect_input_error([&] { parse("0 3 Car 0 0 -1.5 10 20 30 40 1.5 1 4.0 nan 1 1 0\n"); },
                           "1", "x", "not finite");
  test::expect_input_error([&] { parse("5 3 Car 0 0 -1 1 2 3 4 1 1 1 1 1 1 0\n" + kRow + "\n"); },
                           "2", "frame", "out of order");
  test::expect_input_error([&] { parse("12 3 Car 0 0 -1 1 2 3 4 1 1 1 1 1 1 0\n"); }, "1", "frame",
                           "beyond the sequence's 10 frames");
  test::expect_input_error([&] { parse("0 3 Bus 0 0 -1 1 2 3 4 1 1 1 1 1 1 0\n"); }, "1", "type",
                           "unknown class 'Bus'");
  test::expect_input_error([&] { parse(kRow + "\n" + kRow + "\n"); }, "2", "id",
                           "id 3 occurs twice in frame 0 for class car (first on line 1)");
  test::expect_input_error([&] { parse("0 -1 Car 0 0 -1 1 2 3 4 1 1 1 1 1 1 0\n"); }, "1", "id",
                           "negative");
  try {
    parse("0 3 Bus 0 0 -1 1 2 3 4 1 1 1 1 1 1 0\n");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "gt.txt");
  }
}

TEST(SeqmapFile, ReadsAndRejects) {
  const auto entries = parse_seqmap("s", "0001 empty 000000 000447\n0006 empty 000000 000270\n");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].sequence, "0006");
  EXPECT_EQ(entries[1].num_frames, 270u);
  test::expect_input_error([] { parse_seqmap("s", "0001 empty 000000\n"); }, "1", "frames",
                           "expected 4 columns");
  test::expect_input_error([] { parse_seqmap("s", "0001 empty 0 4\n0001 empty 0 5\n"); }, "2",
                           "sequence", "listed twice");
  test::expect_input_error([] { parse_seqmap("s", "0001 empty 0 zero\n"); }, "1", "frames",
                           "not an integer");
}

}  // namespace
}  // namespace motbench
