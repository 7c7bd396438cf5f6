// `motbench show` end to end: one page per call, the same bytes each time, a preset or a
// folder of results, and one clear line (exit 2) for bad input.
#include <gtest/gtest.h>

#include "cli/run_motbench.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::run_motbench;

const std::string kSynthetic = "show --dataset synthetic --detections radar --sequence 0008 ";

TEST(ShowCommand, WritesOnePageTheSameEachTime) {
  const test::TempFolder dir("show_twice");
  const std::string args = kSynthetic + "--preset ab3dmot --params vod-smurf --compare-preset " +
                           "castrack --compare-params vod-smurf --class car,pedestrian --out ";
  const auto a = run_motbench(args + (dir / "a.html").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_TRUE(contains(a.out, "wrote " + (dir / "a.html").string())) << a.out;
  const auto b = run_motbench(args + (dir / "b.html").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string page = test::read_whole_file(dir / "a.html");
  EXPECT_EQ(page, test::read_whole_file(dir / "b.html"));
  EXPECT_TRUE(contains(page, "\"trackers\":[\"ab3dmot\",\"castrack\"]"));
  EXPECT_TRUE(contains(page, "\"classes\":[\"car\",\"pedestrian\"]"));
  EXPECT_TRUE(contains(page, "--compare-preset castrack --compare-params vod-smurf"));
}

TEST(ShowCommand, ShowsAFolderOfResults) {
  const test::TempFolder dir("show_folder");
  const auto track = run_motbench(
      "track --dataset synthetic --detections radar --sequences 0008 --preset centerpoint "
      "--params vod-smurf --out " +
      (dir / "cp").string());
  ASSERT_EQ(track.exit_code, 0) << track.err;
  const auto r = run_motbench(kSynthetic + "--tracker " + (dir / "cp").string() + " --out " +
                              (dir / "v.html").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(test::read_whole_file(dir / "v.html"), "\"trackers\":[\"cp\"]"));
}

TEST(ShowCommand, BadInputIsOneLineAndExitTwo) {
  const test::TempFolder dir("show_bad");
  const std::string out = " --out " + (dir / "v.html").string();
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {kSynthetic + out, "give one of --tracker DIR or --preset NAME"},
           {kSynthetic + "--preset ab3dmot --tracker " + dir.string() + out, "give one of"},
           {kSynthetic + "--tracker " + (dir / "none").string() + out, "not a folder"},
           {kSynthetic + "--tracker " + dir.string() + out, "no results for the sequence"},
           {kSynthetic + "--preset nope" + out, "nope"},
           {kSynthetic + "--preset ab3dmot --class bus" + out, "unknown class 'bus'"},
           {"show --dataset synthetic --sequence 9999 --preset ab3dmot" + out, "9999"}}) {
    const auto r = run_motbench(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, says)) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "v.html"));
  }
}

}  // namespace
}  // namespace motbench
