// `motbench --help` lists every command with one line (the paragraphs stay in COMMAND --help);
// `motbench --version` names the version and the commit of the sources, which
// cmake/write_build_commit.cmake asks of git ("unknown" outside a checkout).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/version.hpp"
#include "run_motbench.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::run_motbench;

// The lines after "Commands:" up to the next empty line.
std::vector<std::string> command_lines(const std::string& help) {
  std::istringstream in(help);
  std::vector<std::string> lines;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "Commands:") {
      inside = true;
    } else if (inside) {
      if (line.empty()) break;
      lines.push_back(line);
    }
  }
  return lines;
}

// Standard output of a shell command, without the final newline.
std::string output_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  std::string out;
  char buffer[256];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

TEST(Help, ListsEveryCommandOnOneLine) {
  const auto r = run_motbench("--help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = command_lines(r.out);
  const std::vector<std::string> names = {"data",        "simulate", "sensor-fit", "track", "eval",
                                          "leaderboard", "show",     "tune",       "bench"};
  ASSERT_EQ(lines.size(), names.size()) << r.out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    // "  NAME   Summary...": two spaces, the name, blanks, the summary from column 16.
    ASSERT_GT(line.size(), 28u) << line;
    EXPECT_EQ(line.substr(0, 2 + names[i].size() + 1), "  " + names[i] + " ") << line;
    EXPECT_EQ(line.find_first_not_of(' ', 2 + names[i].size()), 16u)
        << "summaries start in one column: " << line;
    EXPECT_TRUE(std::isupper(static_cast<unsigned char>(line[16]))) << line;
    EXPECT_TRUE(std::islower(static_cast<unsigned char>(line.back()))) << line;
    EXPECT_LE(line.size(), 100u) << line;
  }
  EXPECT_TRUE(contains(r.out, "Usage: motbench [OPTIONS] COMMAND")) << r.out;
  EXPECT_TRUE(contains(r.out, "'motbench COMMAND --help' describes a command and its options."));
  // The paragraphs are not in the list.
  EXPECT_FALSE(contains(r.out, "Example:")) << r.out;
  EXPECT_FALSE(contains(r.out, "The configuration is layered")) << r.out;
}

TEST(Help, CommandHelpKeepsItsParagraph) {
  const auto track = run_motbench("track --help");
  ASSERT_EQ(track.exit_code, 0) << track.err;
  EXPECT_TRUE(contains(track.out, "The configuration is layered: the preset, then")) << track.out;
  EXPECT_TRUE(contains(track.out, "Example: motbench track --dataset kitti")) << track.out;
  EXPECT_TRUE(contains(track.out, "Usage: motbench track [OPTIONS]")) << track.out;
  const auto show = run_motbench("show --help");
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_TRUE(contains(show.out, "Example: motbench show --dataset kitti")) << show.out;
  EXPECT_TRUE(contains(show.out, "--compare-preset")) << show.out;
  const auto tune = run_motbench("tune --help");
  ASSERT_EQ(tune.exit_code, 0) << tune.err;
  EXPECT_TRUE(contains(tune.out, "held-out split")) << tune.out;
  EXPECT_TRUE(contains(tune.out, "--budget")) << tune.out;
}

TEST(Version, NamesTheVersionAndTheCommit) {
  const auto r = run_motbench("--version");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // "motbench VERSION (commit COMMIT)\n"
  const std::string prefix = "motbench ", middle = " (commit ", suffix = ")\n";
  ASSERT_TRUE(r.out.starts_with(prefix) && r.out.ends_with(suffix)) << r.out;
  const std::size_t at = r.out.find(middle);
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string version = r.out.substr(prefix.size(), at - prefix.size());
  const std::string commit =
      r.out.substr(at + middle.size(), r.out.size() - suffix.size() - at - middle.size());
  EXPECT_EQ(version, kVersion);
  // Three dot-separated numbers.
  int dots = 0;
  for (char c : version) {
    dots += c == '.';
    EXPECT_TRUE(c == '.' || std::isdigit(static_cast<unsigned char>(c))) << version;
  }
  EXPECT_EQ(dots, 2) << version;
  const std::string source = MOTBENCH_SOURCE_DIR;
  if (!fs::exists(source + "/.git")) {
    EXPECT_EQ(commit, "unknown");
    return;
  }
  // git's own answer, without --dirty: the working tree may have changed since the build.
  const std::string described = output_of("git -C '" + source + "' describe --always");
  ASSERT_FALSE(described.empty());
  EXPECT_EQ(commit.substr(0, described.size()), described) << r.out;
  const std::string rest = commit.substr(described.size());
  EXPECT_TRUE(rest.empty() || rest == "-dirty") << r.out;
}

// The commit script itself: outside a git checkout (a release tarball) the commit is "unknown".
TEST(Version, CommitOfSourcesWithoutGitIsUnknown) {
  const test::TempFolder dir("version_without_git");
  fs::create_directories(dir / "sources");
  const fs::path out = dir / "build_commit.cpp";
  const std::string command = "cmake -DSOURCE_DIR='" + (dir / "sources").string() + "' -DOUT='" +
                              out.string() + "' -P '" + MOTBENCH_SOURCE_DIR +
                              "/cmake/write_build_commit.cmake'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string generated = test::read_whole_file(out);
  EXPECT_TRUE(contains(generated, "build_commit() { return \"unknown\"; }")) << generated;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace motbench
