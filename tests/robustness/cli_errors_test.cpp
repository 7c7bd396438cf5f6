// The command line on bad input: exit code 2 and exactly one line on stderr, naming the file,
// the line (or JSON path) and the field — for `motbench eval` and `motbench track`.
#include "bad_input_cases.hpp"
#include "cli/run_motbench.hpp"

namespace motbench {
namespace {

// Exit 2, one line, naming `parts` (file:line, field, ...).
void expect_one_line_error(const test::CommandResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  for (const std::string& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
}

// A KITTI-layout folder with one sequence of 5 frames and a valid label file.
void write_dataset(const test::TempFolder& dir) {
  std::filesystem::create_directories(dir.file("data/label_02"));
  dir.write("data/label_02/0000.txt", test::kLabelRow + "\n");
  dir.write("data/evaluate_tracking.seqmap", "0000 empty 000000 5\n");
}

TEST(CliErrors, EvalOfATrackerFileWithNaN) {
  test::TempFolder dir("cli");
  write_dataset(dir);
  std::filesystem::create_directories(dir.file("tracks"));
  const std::string tracks =
      dir.write("tracks/0000.txt", test::with_column(test::kLabelRow + " 0.9", 10, "nan") + "\n");
  const test::CommandResult r = test::run_motbench(
      "eval --gt " + dir.file("data/label_02") + " --seqmap " +
      dir.file("data/evaluate_tracking.seqmap") + " --tracker " + dir.file("tracks"));
  expect_one_line_error(r, {tracks + ":1", "field 'h'", "not finite"});
}

TEST(CliErrors, EvalOfADuplicateTrackId) {
  test::TempFolder dir("cli");
  write_dataset(dir);
  std::filesystem::create_directories(dir.file("tracks"));
  const std::string row = test::kLabelRow + " 0.9\n";
  const std::string tracks = dir.write("tracks/0000.txt", row + row);
  const test::CommandResult r = test::run_motbench(
      "eval --gt " + dir.file("data/label_02") + " --seqmap " +
      dir.file("data/evaluate_tracking.seqmap") + " --tracker " + dir.file("tracks"));
  expect_one_line_error(r, {tracks + ":2", "field 'id'"});
}

TEST(CliErrors, EvalOfAGroundTruthFolderThatIsAFile) {
  test::TempFolder dir("cli");
  const std::string file = dir.write("not_a_folder", "");
  const test::CommandResult r = test::run_motbench("eval --gt " + file + " --tracker " + file);
  expect_one_line_error(r, {file});
}

TEST(CliErrors, TrackWithAConfigOfTheWrongType) {
  test::TempFolder dir("cli");
  write_dataset(dir);
  const std::string config =
      dir.write("config.json", R"({"classes": {"car": {"life": {"min_hits": "three"}}}})");
  const test::CommandResult r =
      test::run_motbench("track --dataset " + dir.file("data") +
                         " --detections labels --split all --preset ab3dmot "
                         "--config " +
                         config + " --out " + dir.file("out"));
  expect_one_line_error(r, {config + " at /classes/car/life/min_hits", "field 'min_hits'"});
}

TEST(CliErrors, TrackOfABadLabelFile) {
  test::TempFolder dir("cli");
  write_dataset(dir);
  const std::string labels =
      dir.write("data/label_02/0000.txt", test::with_column(test::kLabelRow, 11, "-1.6") + "\n");
  const test::CommandResult r = test::run_motbench(
      "track --dataset " + dir.file("data") +
      " --detections labels --split all --preset ab3dmot --out " + dir.file("out"));
  expect_one_line_error(r, {labels + ":1", "field 'w'", "not positive"});
}

}  // namespace
}  // namespace motbench
