// Error catalogue of the evaluator's own file reader (tracker results for `motbench eval`):
// the KITTI tracking-format cases, with the score column optional and frames in any order, as
// TrackEval reads them.
#include "bad_input_cases.hpp"
#include "core/eval/protocol.hpp"
#include "core/eval/tracking_file_evaluation.hpp"

namespace motbench {
namespace {

const test::Reader& eval_results_reader() {
  static const test::Reader r{"EvalResults", "tracks.txt",
                              [](const std::string& p) {
                                static const Protocol protocol = kitti_protocol();
                                (void)read_tracker_file(p, protocol, 5);
                              },
                              test::kLabelRow + " 0.9\n"};
  return r;
}

class EvalBadInputTest : public ::testing::TestWithParam<test::BadInput> {};

TEST_P(EvalBadInputTest, NamesFileLineAndField) {
  test::check_bad_input(eval_results_reader(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Readers, EvalBadInputTest,
    ::testing::ValuesIn(test::tracking_format_cases("EvalResults", test::kLabelRow, false, false)),
    [](const auto& info) { return info.param.reader + "_" + info.param.kind; });

TEST(EvalResultsReader, ReadsItsValidSample) {
  test::TempFolder dir("valid");
  const std::string path = dir.write("tracks.txt", eval_results_reader().valid);
  EXPECT_NO_THROW(eval_results_reader().read(path));
}

// A tracker row of `type` with `id` in `frame` (score 0.9).
std::string tracker_row(int frame, int id, const std::string& type = "Car") {
  return std::to_string(frame) + " " + std::to_string(id) + " " + type +
         " 0 0 -1.5 100 150 200 250 1.5 1.6 3.9 2.0 1.7 20.0 -1.57 0.9\n";
}

void expect_duplicate(const std::string& content, const std::string& line,
                      const std::string& text) {
  test::TempFolder dir("duplicates");
  const std::string path = dir.write("tracks.txt", content);
  test::expect_named_error([&] { eval_results_reader().read(path); }, path, line, "id", text);
}

TEST(EvalResultsReader, NamesTheDuplicateWhoseSecondRowComesFirst) {
  // Ids 1 and 2 both repeat in frame 0; id 2's second row (line 3) comes first.
  expect_duplicate(tracker_row(0, 1) + tracker_row(0, 2) + tracker_row(0, 2) + tracker_row(0, 1),
                   "3", "id 2 occurs twice in frame 0 for class car (first on line 2)");
  // Three rows of one id: the first two are named.
  expect_duplicate(tracker_row(1, 4) + tracker_row(1, 5) + tracker_row(1, 4) + tracker_row(1, 4),
                   "3", "id 4 occurs twice in frame 1 for class car (first on line 1)");
}

TEST(EvalResultsReader, FindsADuplicateInAFrameListedTwice) {
  // Frames in any order (TrackEval reads them so): frame 0 comes back after frame 2.
  expect_duplicate(tracker_row(0, 1) + tracker_row(2, 1) + tracker_row(1, 1) + tracker_row(0, 3) +
                       tracker_row(0, 1),
                   "5", "id 1 occurs twice in frame 0 for class car (first on line 1)");
}

TEST(EvalResultsReader, SameIdInOtherFramesOrClassesIsNoDuplicate) {
  test::TempFolder dir("duplicates");
  const std::string path = dir.write(
      "tracks.txt", tracker_row(0, 1) + tracker_row(0, 1, "Pedestrian") + tracker_row(1, 1) +
                        tracker_row(0, 2) + tracker_row(1, 2) + tracker_row(0, 1, "Cyclist"));
  const Protocol protocol = kitti_protocol();
  const PerFrame<TrackedObject> frames = read_tracker_file(path, protocol, 5);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(frames[0].size(), 4u);  // rows 1, 2, 4, 6: frame 0's rows in file order
  EXPECT_EQ(frames[0][2].track_id, 2);
  EXPECT_EQ(frames[0][3].category, Category::Cyclist);
  EXPECT_EQ(frames[1].size(), 2u);
}

TEST(EvalSeqmap, WithoutSequenceIsAnError) {
  test::TempFolder dir("empty");
  const std::string path = dir.write("evaluate_tracking.seqmap", "\n");
  test::expect_named_error([&] { (void)read_seqmap(path); }, path, "", "", "lists no sequence");
}

}  // namespace
}  // namespace motbench
