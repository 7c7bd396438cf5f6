// Crash safety: a tuning job (study, holdout and SOBOL baseline, journaled) runs in a child
// process that is SIGKILLed at seeded random moments — after a random number of journal lines
// plus a random delay, so some kills land while a line is being written — and resumed each
// time. The final outcome equals an uninterrupted run, the journal holds every evaluation
// exactly once, and no more evaluations were made than one in flight per kill.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include "core/io/text_file.hpp"
#include "optim/synthetic_objective.hpp"
#include "optim/tuning.hpp"
#include "robustness_support.hpp"

extern char** environ;

namespace motbench {
namespace {

constexpr const char* kJournalVar = "MOTBENCH_CRASH_TEST_JOURNAL";
constexpr const char* kResultVar = "MOTBENCH_CRASH_TEST_RESULT";
constexpr const char* kCallsVar = "MOTBENCH_CRASH_TEST_CALLS";

TuningTask synthetic_task(const std::string& journal) {
  TuningTask t;
  t.preset = "synthetic";
  t.cls = "car";
  t.config = test::synthetic_config();
  t.space = test::synthetic_space();
  t.train = {"s1", "s2"};
  t.holdout = {"s3"};
  t.settings.algorithm = "GN_DIRECT_L";
  t.settings.max_evaluations = 40;
  t.settings.restarts = 2;
  t.settings.seed = 11;
  t.baseline = true;
  t.data = {{"objective", "synthetic"}};
  t.journal_path = journal;
  t.resume = !journal.empty();
  return t;
}

// The synthetic objective of the car's parameters, a little different per sequence set so that
// train and holdout scores differ. Each call is appended to `calls_log` (when given) before it
// returns, and takes 2 ms, so that kills land in the middle of the job.
Objective synthetic_objective(const std::string& calls_log) {
  return [calls_log](const nlohmann::json& config, const std::vector<std::string>& sequences) {
    const auto& car = config.at("classes").at("car");
    Scores s = test::synthetic_scores(car.at("a").get<double>(), car.at("b").get<double>(),
                                      car.at("n").get<double>());
    *s.values.at(0) -= 0.01 * static_cast<double>(sequences.size());  // HOTA
    if (!calls_log.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      std::ofstream(calls_log, std::ios::app) << "call\n";
    }
    return s;
  };
}

// What must not depend on interruptions: every evaluated point and its scores, the choices.
nlohmann::json summary(const TuningOutcome& o) {
  const auto study = [](const StudyResult& r) {
    nlohmann::json evaluations = nlohmann::json::array();
    for (const StudyEvaluation& e : r.evaluations)
      evaluations.push_back(
          {{"values", e.values}, {"scores", to_json(e.scores)}, {"restart", e.restart}});
    return nlohmann::json{{"evaluations", evaluations},
                          {"best", r.best},
                          {"calls", r.calls},
                          {"runs", r.runs},
                          {"stop", r.stop_reason}};
  };
  nlohmann::json j = {{"study", study(o.study)},
                      {"tuned_values", o.tuned_values},
                      {"tuned_config", o.tuned_config},
                      {"train_default", to_json(o.train_default)},
                      {"train_tuned", to_json(o.train_tuned)}};
  if (o.holdout_tuned) j["holdout_tuned"] = to_json(*o.holdout_tuned);
  if (o.holdout_default) j["holdout_default"] = to_json(*o.holdout_default);
  if (o.baseline) j["baseline"] = study(o.baseline->study);
  return j;
}

std::size_t count_lines(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Not a test on its own: the child process of KilledAndResumedTuningEndsAsUninterrupted.
TEST(CrashSafetyChild, RunsTheTuningJob) {
  const char* journal = std::getenv(kJournalVar);
  if (!journal) GTEST_SKIP() << "run by CrashSafety.KilledAndResumedTuningEndsAsUninterrupted";
  const TuningOutcome o =
      run_tuning(synthetic_task(journal), synthetic_objective(std::getenv(kCallsVar)));
  write_file_atomically(std::getenv(kResultVar), summary(o).dump());
}

// Starts this test executable as the child; returns its pid.
pid_t start_child(const std::string& journal, const std::string& result, const std::string& calls) {
  std::vector<std::string> env_strings = {std::string(kJournalVar) + "=" + journal,
                                          std::string(kResultVar) + "=" + result,
                                          std::string(kCallsVar) + "=" + calls};
  for (char** e = environ; *e; ++e) env_strings.emplace_back(*e);
  std::vector<char*> env;
  for (auto& s : env_strings) env.push_back(s.data());
  env.push_back(nullptr);
  std::string exe = "/proc/self/exe", filter = "--gtest_filter=CrashSafetyChild.RunsTheTuningJob";
  char* argv[] = {exe.data(), filter.data(), nullptr};
  // The child's own gtest report goes to a file beside the journal, not into this test's.
  const std::string log = journal + ".child.log";
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = 0;
  EXPECT_EQ(::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv, env.data()), 0);
  ::posix_spawn_file_actions_destroy(&actions);
  return pid;
}

TEST(CrashSafety, KilledAndResumedTuningEndsAsUninterrupted) {
  test::TempFolder dir("crash");
  const TuningOutcome reference = run_tuning(synthetic_task(""), synthetic_objective(""));
  const nlohmann::json expected = summary(reference);
  const std::size_t evaluations = reference.fresh_evaluations;
  ASSERT_GT(evaluations, 60u);

  const std::string journal = dir.file("journal.jsonl"), result = dir.file("result.json"),
                    calls = dir.file("calls.log");
  std::mt19937_64 rng(20261212);
  int kills = 0;
  for (int round = 0; round < 6; ++round) {
    // Kill once the journal has `lines` lines (header included), then after up to 2 ms more.
    const std::size_t lines = std::uniform_int_distribution<std::size_t>(2, evaluations / 2)(rng);
    const auto delay = std::chrono::microseconds(std::uniform_int_distribution<int>(0, 2000)(rng));
    const pid_t pid = start_child(journal, result, calls);
    ASSERT_GT(pid, 0);
    int status = 0;
    bool exited = false;
    while (count_lines(journal) < lines) {
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (!exited) {
      std::this_thread::sleep_for(delay);
      ::kill(pid, SIGKILL);
      ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    }
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ++kills;
    ASSERT_FALSE(std::filesystem::exists(result)) << "the job finished before round " << round;
  }
  // Each kill point leaves > 60 ms of work (half the evaluations, 2 ms each), so kills land
  // even on a loaded machine.
  EXPECT_GE(kills, 5);

  // The last run resumes and completes.
  const pid_t pid = start_child(journal, result, calls);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;

  EXPECT_EQ(nlohmann::json::parse(read_text_file(result)), expected);
  // The journal: its header and every evaluation exactly once.
  std::set<std::string> seen;
  std::size_t entries = 0;
  std::ifstream in(journal);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    ++entries;
    EXPECT_TRUE(seen.insert(j.at("stage").dump() + j.at("point").dump()).second)
        << "evaluated twice: " << line;
  }
  EXPECT_EQ(entries, evaluations);
  // Nothing lost: at most the evaluation in flight at each kill is made again.
  const std::size_t made = count_lines(calls);
  EXPECT_GE(made, evaluations);
  EXPECT_LE(made, evaluations + static_cast<std::size_t>(kills));
}

}  // namespace
}  // namespace motbench
