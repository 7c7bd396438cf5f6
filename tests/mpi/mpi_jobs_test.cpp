// MPI jobs end to end (built and registered only when motbench is built with MPI): leaderboards,
// study.json, summary.md and journals of `mpirun -n 2` and `-n 3` are byte for byte those of one
// process (wall times aside) — for studies whose classes, SOBOL points and pipeline-search
// candidates run side by side on the ranks too; a rank killed mid-study ends the job with an
// error, and --resume completes it exactly as an uninterrupted run; data missing on a rank stops
// the job with one message.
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
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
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

// The number of lines of `file` (0 while it does not exist).
std::size_t lines_of(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return 0;
  const std::string text = read_whole_file(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A summary.md with its tables' "wall s" cells emptied.
std::string timeless_summary(const fs::path& file) {
  std::istringstream in(read_whole_file(file));
  std::string out, line;
  std::size_t wall_cell = 0;  // 0: not in a table with a wall-time column
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    if (line.empty() || line[0] != '|') wall_cell = 0;
    const auto wall = std::find(cells.begin(), cells.end(), " wall s ");
    if (wall != cells.end()) wall_cell = static_cast<std::size_t>(wall - cells.begin());
    if (wall_cell && wall_cell < cells.size()) cells[wall_cell] = "";
    for (const std::string& cell : cells) out += cell + "|";
    out += "\n";
  }
  return out;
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

const std::vector<std::string> kClasses = {"car", "pedestrian", "cyclist"};

// study.json, summary.md, params.json and each class's journal, times aside.
void expect_same_study(const fs::path& reference, const fs::path& other,
                       const std::vector<std::string>& classes = kClasses) {
  EXPECT_EQ(timeless_json(reference / "study.json"), timeless_json(other / "study.json")) << other;
  EXPECT_EQ(timeless_summary(reference / "summary.md"), timeless_summary(other / "summary.md"))
      << other;
  for (const std::string& cls : classes) {
    const std::string journal = "journal-" + cls + ".jsonl";
    EXPECT_EQ(timeless(reference / journal), timeless(other / journal)) << other << " " << journal;
  }
  EXPECT_EQ(read_whole_file(reference / "params.json"), read_whole_file(other / "params.json"));
}

// `study(out, threads)` in one process of 2 threads, then on 2 and 3 ranks of 1 thread: the
// same files (expect_same_study). The runs go to dir/single, dir/ranks2 and dir/ranks3.
void expect_same_study_on_two_and_three_ranks(
    const fs::path& dir, const std::function<std::string(const fs::path&, int)>& study,
    const std::vector<std::string>& classes) {
  const auto single = run_motbench(study(dir / "single", 2));
  EXPECT_EQ(single.exit_code, 0) << single.err;
  for (int ranks : {2, 3}) {
    const fs::path out = dir / ("ranks" + std::to_string(ranks));
    const auto r = run_motbench(study(out, 1), mpirun(ranks));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    expect_same_study(dir / "single", out, classes);
  }
}

TEST_F(MpiJobs, LeaderboardFilesAreTheSameOnOneTwoAndThreeRanks) {
  const test::TempFolder dir("mpi_leaderboard");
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

// The shipped vod-smurf pipeline catalogue cut to 2 predictions x 3 similarities x 2
// assignments x 2 life cycles: with 2 presets, 26 candidates in rungs of 26, 9 and 3.
void write_small_pipeline_space(const fs::path& file) {
  nlohmann::json space = nlohmann::json::parse(
      read_whole_file(fs::path(MOTBENCH_SOURCE_DIR) / "optim/pipelines/vod-smurf.json"));
  const std::map<std::string, std::set<std::string>> kept = {
      {"preprocessing", {"threshold"}},
      {"prediction", {"cv", "ca"}},
      {"similarity", {"iou_3d", "giou_3d", "center_distance_bev"}},
      {"association", {"hungarian", "greedy"}},
      {"life", {"count", "confidence"}},
      {"report", {"every_row"}}};
  for (auto& [stage, components] : space["stages"].items()) {
    nlohmann::json chosen = nlohmann::json::array();
    for (auto c : components) {
      if (!kept.at(stage).contains(c["name"].get<std::string>())) continue;
      // A requirement names only the components left.
      if (c.contains("requires"))
        for (auto& [other, names] : c["requires"].items()) {
          nlohmann::json left = nlohmann::json::array();
          for (const auto& n : names)
            if (kept.at(other).contains(n.get<std::string>())) left.push_back(n);
          names = left;
        }
      chosen.push_back(c);
    }
    components = chosen;
  }
  std::ofstream(file) << space.dump(1);
}

std::string pipeline_search(const fs::path& space, const fs::path& out, int threads, int budget) {
  return "tune --search pipeline --pipeline-space " + space.string() +
         " --presets ab3dmot,castrack --dataset synthetic --detections radar --class car "
         "--train 0000,0001 --holdout 0008 --budget " +
         std::to_string(budget) + " --seed 3 --threads " + std::to_string(threads) + " --out " +
         out.string();
}

TEST_F(MpiJobs, APipelineSearchIsTheSameOnOneTwoAndThreeRanks) {
  const test::TempFolder dir("mpi_pipeline");
  write_small_pipeline_space(dir / "space.json");
  const auto single = run_motbench(pipeline_search(dir / "space.json", dir / "single", 2, 150));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  // Rungs of 26, 9 and 3 candidates: more candidates than ranks, then as many as 3 ranks.
  const ordered_json study = ordered_json::parse(read_whole_file(dir / "single" / "study.json"));
  const ordered_json& rungs = study["classes"]["car"]["rungs"];
  ASSERT_EQ(rungs.size(), 3u) << rungs.dump(1);
  EXPECT_EQ(rungs[0]["candidates"], 26);
  EXPECT_EQ(rungs[1]["candidates"], 9);
  EXPECT_EQ(rungs[2]["candidates"], 3);
  for (int ranks : {2, 3}) {
    const fs::path out = dir / ("ranks" + std::to_string(ranks));
    const auto r = run_motbench(pipeline_search(dir / "space.json", out, 1, 150), mpirun(ranks));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(timeless_json(dir / "single" / "study.json"), timeless_json(out / "study.json"));
    EXPECT_EQ(read_whole_file(dir / "single" / "summary.md"), read_whole_file(out / "summary.md"));
    EXPECT_EQ(read_whole_file(dir / "single" / "tracker.json"),
              read_whole_file(out / "tracker.json"));
    EXPECT_EQ(timeless(dir / "single" / "journal-car.jsonl"), timeless(out / "journal-car.jsonl"));
  }
}

// A study of class car on synthetic radar with `options`, as a command of its output folder
// and threads.
std::function<std::string(const fs::path&, int)> car_study(const std::string& options) {
  return [options](const fs::path& out, int threads) {
    return "tune --preset ab3dmot --params vod-smurf --dataset synthetic --detections radar "
           "--class car --train 0000,0001 --holdout 0008 --seed 3 " +
           options + " --threads " + std::to_string(threads) + " --out " + out.string();
  };
}

// One class's SOBOL study: its points, known in advance, are evaluated on different ranks.
TEST_F(MpiJobs, ASobolStudyIsTheSameOnOneTwoAndThreeRanks) {
  const test::TempFolder dir("mpi_sobol");
  expect_same_study_on_two_and_three_ranks(dir, car_study("--algo SOBOL --budget 40 --no-baseline"),
                                           {"car"});
  // The defaults, 40 points, and the defaults and the tuned point held out.
  EXPECT_EQ(lines_of(dir / "single" / "journal-car.jsonl"), 1u + 43u);
}

// One class's study beside its SOBOL baseline: on 3 ranks the study runs on a group of two
// (ranks 0 and 2, each evaluation spread over both) and the baseline on rank 1.
TEST_F(MpiJobs, AStudyBesideItsBaselineOnGroupsOfRanksIsTheSameAsOneProcess) {
  const test::TempFolder dir("mpi_groups");
  expect_same_study_on_two_and_three_ranks(dir, car_study("--algo LN_SBPLX --budget 20"), {"car"});
}

TEST_F(MpiJobs, StudyAndJournalsAreTheSameOnOneTwoAndThreeRanks) {
  const test::TempFolder dir("mpi_study");
  expect_same_study_on_two_and_three_ranks(
      dir, [](const fs::path& out, int threads) { return study(out, threads); }, kClasses);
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

// Starts `command` on `ranks` ranks and kills rank 1 with SIGKILL once `journal` has `lines`
// lines: the job must end with an error naming the signal, before writing `out`/study.json.
void kill_rank_one_mid_study(const fs::path& dir, int ranks, const std::string& command,
                             const fs::path& journal, std::size_t lines, const fs::path& out) {
  const pid_t job = launch(mpirun(ranks) + " '" + test::motbench_exe() + "' " + command + " >" +
                           (dir / "killed.out").string() + " 2>" + (dir / "killed.err").string());
  ASSERT_GT(job, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (lines_of(journal) < lines && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::vector<pid_t> pids = children_of(job);
  ASSERT_EQ(pids.size(), static_cast<std::size_t>(ranks));
  ::kill(pids[1], SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(job, &status, 0), job);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(test::contains(read_whole_file(dir / "killed.err"), "signal 9"))
      << read_whole_file(dir / "killed.err");
  EXPECT_FALSE(fs::exists(out / "study.json"));
}

// A resumed study's study.json and journals against an uninterrupted run's.
void expect_same_after_resume(const fs::path& uninterrupted, const fs::path& resumed,
                              const std::vector<std::string>& classes) {
  ordered_json a = ordered_json::parse(read_whole_file(uninterrupted / "study.json"));
  ordered_json b = ordered_json::parse(read_whole_file(resumed / "study.json"));
  // What this session evaluated differs by construction; what the study found may not.
  for (auto* j : {&a, &b})
    for (auto& c : (*j)["classes"]) c.erase("fresh_evaluations");
  EXPECT_EQ(without_times(a).dump(1), without_times(b).dump(1));
  for (const std::string& cls : classes) {
    const std::string journal = "journal-" + cls + ".jsonl";
    EXPECT_EQ(timeless(uninterrupted / journal), timeless(resumed / journal)) << journal;
  }
}

TEST_F(MpiJobs, ARankKilledMidStudyEndsTheJobAndResumeCompletesItIdentically) {
  const test::TempFolder dir("mpi_kill");
  const auto single = run_motbench(study(dir / "single", 2, 100));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  // On 2 ranks car and pedestrian are studied side by side, then cyclist: kill during it, once
  // pedestrian's journal is written.
  const fs::path out = dir / "killed";
  kill_rank_one_mid_study(dir, 2, study(out, 1, 100), out / "journal-pedestrian.jsonl", 3, out);
  if (HasFatalFailure()) return;
  const auto resumed = run_motbench(study(out, 1, 100) + " --resume", mpirun(3));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_after_resume(dir / "single", out, kClasses);
}

TEST_F(MpiJobs, ARankKilledMidPipelineSearchEndsTheJobAndResumeCompletesItIdentically) {
  const test::TempFolder dir("mpi_kill_pipeline");
  write_small_pipeline_space(dir / "space.json");
  const auto single = run_motbench(pipeline_search(dir / "space.json", dir / "single", 2, 1500));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  // Rung 0 gives each of 26 candidates 20 evaluations, 3 candidates at a time on 3 ranks: kill
  // in the middle of it, while rank 1 evaluates a candidate.
  const fs::path out = dir / "killed";
  kill_rank_one_mid_study(dir, 3, pipeline_search(dir / "space.json", out, 1, 1500),
                          out / "journal-car.jsonl", 300, out);
  if (HasFatalFailure()) return;
  const std::size_t kept = lines_of(out / "journal-car.jsonl");
  EXPECT_LT(kept, lines_of(dir / "single" / "journal-car.jsonl"));
  const auto resumed =
      run_motbench(pipeline_search(dir / "space.json", out, 1, 1500) + " --resume", mpirun(2));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_after_resume(dir / "single", out, {"car"});
  // Nothing the killed job journaled was evaluated again.
  const ordered_json study = ordered_json::parse(read_whole_file(out / "study.json"));
  EXPECT_EQ(study["classes"]["car"]["fresh_evaluations"].get<std::size_t>(),
            lines_of(out / "journal-car.jsonl") - kept);
}

TEST_F(MpiJobs, AMissingDataFolderStopsTheJobWithOneMessage) {
  const test::TempFolder dir("mpi_missing");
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
  const test::TempFolder dir("mpi_one_rank");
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
