// Side-by-side batches in one process: a detached cache copy reads through its original and
// records only what it learns; absorbing another rank's evaluations journals the new ones in
// order and counts them fresh; in one process run_side_by_side hands each task's bytes on in
// turn and evaluate_side_by_side leaves the work to the sequential code, unless it is given
// threads.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/io/input_error.hpp"
#include "optim/distributed/cluster.hpp"
#include "optim/evaluation_cache.hpp"
#include "optim/journal.hpp"
#include "optim/side_by_side.hpp"
#include "support/temp_folder.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

Scores scores(double hota) {
  return Scores{{hota, 0.4, 0.6, 0.3, 0.55}, {}};
}

const std::vector<double> kP{1, 0.25}, kQ{2, 0.5}, kR{3, 0.75};

// A journal to resume, in a fresh folder.
class SideBySide : public ::testing::Test {
 protected:
  const test::TempFolder dir_{"side_by_side"};
  const std::string path_ = (dir_ / "journal.jsonl").string();
  const nlohmann::json identity_ = {{"class", "car"}};
};

// The resumed journal's entries as stage + p, q or r.
std::vector<std::string> entries_of(const Journal& journal) {
  std::vector<std::string> out;
  for (const JournalEntry& e : journal.entries())
    out.push_back(e.stage + (e.point == kQ ? "q" : e.point == kR ? "r" : "p"));
  return out;
}

TEST_F(SideBySide, ADetachedCopyKnowsTheOriginalAndRecordsOnlyWhatItLearns) {
  EvaluationCache original;
  int calls = 0;
  original.get("train", kP, [&] { return ++calls, scores(0.1); });
  EvaluationCache copy = original.detached();
  EXPECT_EQ(copy.get("train", kP, [&] { return ++calls, scores(0.9); }).scores, scores(0.1));
  EXPECT_EQ(copy.get("train", kQ, [&] { return ++calls, scores(0.2); }).scores, scores(0.2));
  EXPECT_EQ(calls, 2);
  ASSERT_EQ(copy.recorded().size(), 1u);
  EXPECT_EQ(copy.recorded()[0].point, kQ);
  EXPECT_EQ(copy.recorded()[0].scores, scores(0.2));
  EXPECT_EQ(original.size(), 1u);  // the original is left alone
  EXPECT_TRUE(original.recorded().empty());
}

TEST_F(SideBySide, AbsorbedEvaluationsAreJournaledInOrderOnceAndCountedFresh) {
  {
    auto journal = Journal::create(path_, identity_);
    EvaluationCache cache(&journal);
    cache.get("train", kP, [] { return scores(0.1); });
    // Another rank evaluated q, p (already known here) and r.
    cache.absorb({{"train", kQ, scores(0.2), 0.5},
                  {"train", kP, scores(0.7), 0.5},
                  {"train", kR, scores(0.3), 0.25}});
    EXPECT_EQ(cache.fresh_evaluations(), 3u);
    EXPECT_EQ(cache.size(), 3u);
    int calls = 0;
    const auto r = cache.get("train", kR, [&] { return ++calls, scores(0.9); });
    EXPECT_EQ(calls, 0);
    EXPECT_EQ(r.scores, scores(0.3));
    EXPECT_EQ(r.seconds, 0.25);
    EXPECT_FALSE(r.fresh);
    EXPECT_EQ(cache.get("train", kP, [] { return scores(0.9); }).scores, scores(0.1));
  }
  const auto resumed = Journal::resume(path_, identity_);
  ASSERT_EQ(resumed.entries().size(), 3u);
  EXPECT_EQ(resumed.entries()[0].point, kP);
  EXPECT_EQ(resumed.entries()[1].point, kQ);
  EXPECT_EQ(resumed.entries()[2].point, kR);
  EXPECT_EQ(resumed.entries()[2].scores, scores(0.3));
}

TEST_F(SideBySide, OneProcessRunsEachTaskThenTakesItsBytesInTurn) {
  ASSERT_EQ(Cluster::current().size(), 1);
  std::string order;
  run_side_by_side(
      3,
      [&](std::size_t i) {
        order += "run" + std::to_string(i) + " ";
        return std::string(i + 1, 'x');
      },
      [&](std::size_t i, std::string bytes) {
        order += "take" + std::to_string(i) + ":" + bytes + " ";
      });
  EXPECT_EQ(order, "run0 take0:x run1 take1:xx run2 take2:xxx ");
}

TEST_F(SideBySide, OneProcessLeavesTheWorkToTheSequentialCode) {
  EvaluationCache cache;
  int tasks = 0;
  evaluate_side_by_side(4, cache, [&](std::size_t, EvaluationCache&) { ++tasks; });
  EXPECT_EQ(tasks, 0);
  EXPECT_EQ(cache.size(), 0u);
}

// On threads: every task runs, on its own copy, and the evaluations reach the cache (and its
// journal) in task order whatever order the threads finished in; an error the sequential code
// meets again keeps what its task evaluated before it, any other error is rethrown.
TEST_F(SideBySide, OnThreadsTheTasksResultsAreAbsorbedInTaskOrder) {
  {
    auto journal = Journal::create(path_, identity_);
    EvaluationCache cache(&journal);
    cache.get("a", kP, [] { return scores(0.1); });
    std::atomic<int> calls{0};
    evaluate_side_by_side(4, cache, 2, [&](std::size_t i, EvaluationCache& copy) {
      const std::string stage = "s" + std::to_string(i);
      // Task 0 waits, so that the later tasks end first.
      if (i == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      copy.get("a", kP, [&] { return ++calls, scores(0.9); });  // known: not evaluated
      copy.get(stage, kQ, [&] { return ++calls, scores(static_cast<double>(i) / 4); });
      if (i == 2) throw InputError("f.json", "", "x", "bad");  // met again by sequential code
      copy.get(stage, kR, [&] { return ++calls, scores(0.5); });
    });
    EXPECT_EQ(calls.load(), 7);  // q of every task, r of all but task 2
    EXPECT_EQ(cache.fresh_evaluations(), 8u);
    EXPECT_FALSE(fs::exists(Journal::in_flight_path(path_)));  // the batch is journaled
    EXPECT_EQ(cache.get("s3", kQ, [] { return scores(0.9); }).scores, scores(0.75));
    EXPECT_THROW(evaluate_side_by_side(3, cache, 2,
                                       [](std::size_t i, EvaluationCache&) {
                                         if (i == 1) throw std::logic_error("a bug");
                                       }),
                 std::logic_error);
  }
  const auto resumed = Journal::resume(path_, identity_);
  EXPECT_EQ(entries_of(resumed),
            (std::vector<std::string>{"ap", "s0q", "s0r", "s1q", "s1r", "s2q", "s3q", "s3r"}));
}

// A batch that never ends (task 1 fails with a bug after one evaluation, as if the process were
// killed): its journal holds none of the batch, but resuming takes in what its tasks evaluated.
TEST_F(SideBySide, OnThreadsAKilledBatchLosesOnlyTheEvaluationsInProgress) {
  {
    auto journal = Journal::create(path_, identity_);
    EvaluationCache cache(&journal);
    cache.get("a", kP, [] { return scores(0.1); });
    EXPECT_THROW(evaluate_side_by_side(2, cache, 2,
                                       [&](std::size_t i, EvaluationCache& copy) {
                                         const std::string stage = "s" + std::to_string(i);
                                         copy.get(stage, kQ, [] { return scores(0.3); });
                                         if (i == 1) throw std::logic_error("killed");
                                         copy.get(stage, kR, [] { return scores(0.5); });
                                       }),
                 std::logic_error);
    EXPECT_TRUE(fs::exists(Journal::in_flight_path(path_)));
  }
  const auto resumed = Journal::resume(path_, identity_);
  const std::vector<std::string> found = entries_of(resumed);
  EXPECT_EQ(std::multiset<std::string>(found.begin(), found.end()),
            (std::multiset<std::string>{"ap", "s0q", "s0r", "s1q"}));
  EXPECT_EQ(resumed.entries().front().stage, "a");  // the journal's own entries first
}

TEST_F(SideBySide, OneThreadLeavesTheWorkToTheSequentialCode) {
  EvaluationCache cache;
  int tasks = 0;
  evaluate_side_by_side(4, cache, 1, [&](std::size_t, EvaluationCache&) { ++tasks; });
  EXPECT_EQ(tasks, 0);
}

}  // namespace
}  // namespace motbench
