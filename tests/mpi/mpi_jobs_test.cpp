// MPI jobs end to end (built and registered only when motbench is built with MPI): leaderboards,
// study.json and journals of `mpirun -n 2` and `-n 3` are byte for byte those of one process
// (wall times aside); a rank killed mid-study ends the job with an error, and --resume completes
// it exactly as an uninterrupted run; data missing on a rank stops the job with one message.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/run_motbench.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using test::read_whole_file;
using test::run_motbench;

std::string mpirun(int ranks) {
  return std::string(MOTBENCH_MPIEXEC) + " --oversubscribe -n " + std::to_string(ranks);
}

class MpiJobs : public ::testing::Test {
 protected:
  // Open MPI refuses to start as root without these (CI containers run as root).
  static void SetUpTestSuite() {
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  }
};

// Wall times differ between any two runs, of one process too: they are left out of comparisons.
ordered_json without_times(ordered_json j) {
  if (j.is_object()) {
    ordered_json out = ordered_json::object();
    for (auto& [key, value] : j.items())
      if (key.find("seconds") == std::string::npos) out[key] = without_times(value);
    return out;
  }
  if (j.is_array())
    for (auto& v : j) v = without_times(v);
  return j;
}

// A study.json or journal, line by line, without its times.
std::string timeless(const fs::path& file) {
  std::istringstream in(read_whole_file(file));
  std::string out, line;
  while (std::getline(in, line)) out += without_times(ordered_json::parse(line)).dump() + "\n";
  return out;
}

std::string timeless_json(const fs::path& file) {
  return without_times(ordered_json::parse(read_whole_file(file))).dump(1);
}

// Presets and an external tracker (the test suite's program) that writes every class in one
// run, whose rows the class units share: on the rank that ran it.
std::string leaderboard(const fs::path& dir, const fs::path& out, int threads) {
  return "leaderboard --datasets synthetic --presets ab3dmot,castrack,simpletrack," +
         (dir / "external.json").string() + " --split val --threads " + std::to_string(threads) +
         " --out " + out.string();
}

void write_external_tracker(const fs::path& file) {
  const nlohmann::json definition = {
      {"name", "fixture"},
      {"command",
       {test::external_tracker_exe(), "--config", "{config}", "--detections", "{detections}",
        "--output", "{output}", "--frames", "{frames}", "--convention", "{convention}"}},
      {"config",
       {{"preset", "ab3dmot"}, {"params", "vod-smurf"}, {"layer", nlohmann::json::object()}}}};
  std::ofstream(file) << definition.dump(2);
}

// Every class of synthetic radar, each a study with its SOBOL baseline: about 60 evaluations.
std::string study(const fs::path& out, int threads, int budget = 8) {
  return "tune --preset ab3dmot --params vod-smurf --dataset synthetic --detections radar "
         "--all-classes --train 0000,0001 --holdout 0008 --algo LN_SBPLX --budget " +
         std::to_string(budget) + " --seed 3 --threads " + std::to_string(threads) + " --out " +
         out.string();
}

const char* const kClasses[] = {"car", "pedestrian", "cyclist"};

void expect_same_study(const fs::path& reference, const fs::path& other) {
  EXPECT_EQ(timeless_json(reference / "study.json"), timeless_json(other / "study.json")) << other;
  for (const char* cls : kClasses) {
    const std::string journal = std::string("journal-") + cls + ".jsonl";
    EXPECT_EQ(timeless(reference / journal), timeless(other / journal)) << other << " " << journal;
  }
  EXPECT_EQ(read_whole_file(reference / "params.json"), read_whole_file(other / "params.json"));
}

TEST_F(MpiJobs, LeaderboardFilesAreTheSameOnOneTwoAndThreeRanks) {
  const fs::path dir = test::fresh_dir("mpi_leaderboard");
  write_external_tracker(dir / "external.json");
  const auto single = run_motbench(leaderboard(dir, dir / "single", 2));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  for (int ranks : {2, 3}) {
    const fs::path out = dir / ("ranks" + std::to_string(ranks));
    const auto r = run_motbench(leaderboard(dir, out, 1), mpirun(ranks));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* file : {"leaderboard.json", "leaderboard.csv", "leaderboard.md"})
      EXPECT_EQ(read_whole_file(dir / "single" / file), read_whole_file(out / file))
          << ranks << " ranks: " << file;
    // Rank 0 alone reports: the tables once.
    EXPECT_EQ(r.out, single.out.substr(0, single.out.rfind("\nwrote")) +
                         r.out.substr(r.out.rfind("\nwrote")));
  }
}

TEST_F(MpiJobs, StudyAndJournalsAreTheSameOnOneTwoAndThreeRanks) {
  const fs::path dir = test::fresh_dir("mpi_study");
  const auto single = run_motbench(study(dir / "single", 2));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  for (int ranks : {2, 3}) {
    const fs::path out = dir / ("ranks" + std::to_string(ranks));
    const auto r = run_motbench(study(out, 1), mpirun(ranks));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_same_study(dir / "single", out);
  }
}

// The number of lines of `file` (0 while it does not exist).
std::size_t lines_of(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return 0;
  const std::string text = read_whole_file(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Starts `command` in the background (the shell replaced by it); its pid.
pid_t launch(const std::string& command) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// The pids of the processes whose parent is `parent` (the ranks mpirun started on this host).
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(read_whole_file(entry.path() / "stat"));
    std::string pid, comm, state;
    pid_t ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid == parent) out.push_back(std::stoi(pid));
  }
  return out;
}

TEST_F(MpiJobs, ARankKilledMidStudyEndsTheJobAndResumeCompletesItIdentically) {
  const fs::path dir = test::fresh_dir("mpi_kill");
  const auto single = run_motbench(study(dir / "single", 2, 30));
  ASSERT_EQ(single.exit_code, 0) << single.err;

  const fs::path out = dir / "killed";
  const pid_t job =
      launch(mpirun(3) + " '" + test::motbench_exe() + "' " + study(out, 1, 30) + " >" +
             (dir / "killed.out").string() + " 2>" + (dir / "killed.err").string());
  ASSERT_GT(job, 0);
  // Classes are studied one after another: kill once the second has begun.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (lines_of(out / "journal-pedestrian.jsonl") < 3 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::vector<pid_t> ranks = children_of(job);
  ASSERT_EQ(ranks.size(), 3u);
  ::kill(ranks[1], SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(job, &status, 0), job);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(test::contains(read_whole_file(dir / "killed.err"), "signal 9"))
      << read_whole_file(dir / "killed.err");
  EXPECT_FALSE(fs::exists(out / "study.json"));

  const auto resumed = run_motbench(study(out, 1, 30) + " --resume", mpirun(2));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  ordered_json a = ordered_json::parse(read_whole_file(dir / "single" / "study.json"));
  ordered_json b = ordered_json::parse(read_whole_file(out / "study.json"));
  // What this session evaluated differs by construction; what the study found may not.
  for (auto* j : {&a, &b})
    for (auto& c : (*j)["classes"]) c.erase("fresh_evaluations");
  EXPECT_EQ(without_times(a).dump(1), without_times(b).dump(1));
  for (const char* cls : kClasses) {
    const std::string journal = std::string("journal-") + cls + ".jsonl";
    EXPECT_EQ(timeless(dir / "single" / journal), timeless(out / journal)) << journal;
  }
}

TEST_F(MpiJobs, AMissingDataFolderStopsTheJobWithOneMessage) {
  const fs::path dir = test::fresh_dir("mpi_missing");
  const fs::path missing = dir / "no-such-data";
  const auto r =
      run_motbench("tune --preset ab3dmot --dataset " + missing.string() +
                       " --class car --train 0000 --holdout 0001 --out " + (dir / "study").string(),
                   mpirun(2));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(test::contains(r.err, "motbench: ")) << r.err;
  EXPECT_TRUE(test::contains(r.err, missing.string())) << r.err;
  // Every rank met the error; rank 0 alone reported it.
  EXPECT_EQ(r.err.find("motbench: "), r.err.rfind("motbench: ")) << r.err;
}

TEST_F(MpiJobs, DataUnreadableOnOneRankStopsEveryRankWithItsMessage) {
  const fs::path dir = test::fresh_dir("mpi_one_rank");
  const auto sim = run_motbench("simulate --sequences 2 --val-sequences 1 --frames 30 --out " +
                                (dir / "good").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  // Rank 1 sees the same folder with one sequence's labels damaged (its file system fails).
  fs::copy(dir / "good", dir / "bad", fs::copy_options::recursive);
  std::ofstream(dir / "bad" / "label_02" / "0000.txt") << "damaged\n";
  const std::string tail =
      " --detections radar --class car --train 0000 --holdout 0001 --budget 4 --no-baseline "
      "--out " +
      (dir / "study").string();
  const auto r =
      run_motbench("tune --preset ab3dmot --dataset " + (dir / "good").string() + tail +
                       " : -n 1 '" + test::motbench_exe() + "' tune --preset ab3dmot --dataset " +
                       (dir / "bad").string() + tail,
                   std::string(MOTBENCH_MPIEXEC) + " --oversubscribe -n 1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // Rank 0 reports for both ranks, once: which rank, which file.
  EXPECT_TRUE(test::contains(r.err, "motbench: rank 1 of 2: ")) << r.err;
  EXPECT_TRUE(test::contains(r.err, "label_02/0000.txt")) << r.err;
  EXPECT_EQ(r.err.find("motbench: "), r.err.rfind("motbench: ")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "study" / "study.json"));
}

}  // namespace
}  // namespace motbench
