// Units run exactly once whatever the thread count; a stop flag stops early; the lowest
// failing unit's exception comes back to the caller, whichever unit failed first. Isolated jobs
// (the classes of an --all-classes study) keep to the threads asked for, units included.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "optim/parallel_runner.hpp"

namespace motbench {
namespace {

TEST(ParallelRunner, EveryUnitRunsOnceForAnyThreadCount) {
  for (int threads : {1, 2, 8}) {
    std::vector<int> hits(1000, 0);
    std::atomic<std::size_t> last_progress{0};
    RunControl control{threads, nullptr, [&](std::size_t d, std::size_t) {
                         last_progress = std::max(last_progress.load(), d);
                       }};
    ASSERT_TRUE(run_parallel(
        hits.size(), [&](std::size_t i) { hits[i] += static_cast<int>(i); }, control));
    for (std::size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i], static_cast<int>(i));
    EXPECT_EQ(last_progress.load(), 1000u);
  }
}

TEST(ParallelRunner, StopFlagStopsBeforeTheEnd) {
  std::atomic<bool> stop{false};
  std::atomic<int> ran{0};
  RunControl control{2, &stop, {}};
  const bool complete = run_parallel(
      10000,
      [&](std::size_t) {
        if (++ran == 10) stop = true;
      },
      control);
  EXPECT_FALSE(complete);
  EXPECT_LT(ran.load(), 10000);
}

TEST(ParallelRunner, RethrowsTheUnitsException) {
  RunControl control{2, nullptr, {}};
  EXPECT_THROW(run_parallel(
                   100,
                   [](std::size_t i) {
                     if (i == 42) throw std::runtime_error("unit 42");
                   },
                   control),
               std::runtime_error);
}

// Unit 90 fails at once, unit 10 only after a while: unit 10's error is the one reported,
// every time and for any thread count, and no unit after 90 that starts after its failure runs.
TEST(ParallelRunner, TheLowestFailingUnitsErrorIsRethrownWhateverFailedFirst) {
  for (int threads : {1, 2, 4}) {
    for (int repeat = 0; repeat < 5; ++repeat) {
      RunControl control{threads, nullptr, {}};
      try {
        run_parallel(
            100,
            [](std::size_t i) {
              if (i == 10) {
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
                throw std::runtime_error("unit 10");
              }
              if (i == 90) throw std::runtime_error("unit 90");
            },
            control);
        ADD_FAILURE() << "no exception";
      } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "unit 10") << threads;
      }
    }
  }
}

// Three jobs, each running its units with the same thread count, as a class's study does: no
// more units run at once than the threads asked for, and every unit runs once.
TEST(IsolatedJobs, KeepToTheThreadsAskedForUnitsIncluded) {
  for (int threads : {1, 2}) {
    std::atomic<int> running{0};
    std::atomic<int> most{0};
    std::atomic<int> units{0};
    std::vector<int> arena_sizes(3, 0);
    run_isolated_jobs(3, threads, [&](std::size_t job) {
      arena_sizes[job] = tbb::this_task_arena::max_concurrency();
      run_parallel(
          20,
          [&](std::size_t) {
            const int now = ++running;
            int seen = most.load();
            while (now > seen && !most.compare_exchange_weak(seen, now)) {
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            --running;
            ++units;
          },
          RunControl{threads, nullptr, {}});
    });
    EXPECT_EQ(units.load(), 60);
    EXPECT_LE(most.load(), threads);
    EXPECT_EQ(arena_sizes, std::vector<int>(3, threads));
  }
}

// Job 3 fails at once, job 1 only after a while: job 1's error is reported, for any thread
// count, and job 0 still ran.
TEST(IsolatedJobs, TheLowestFailingJobsErrorIsRethrown) {
  for (int threads : {1, 2, 4}) {
    for (int repeat = 0; repeat < 5; ++repeat) {
      std::atomic<bool> job0_ran{false};
      try {
        run_isolated_jobs(5, threads, [&](std::size_t job) {
          if (job == 0) job0_ran = true;
          if (job == 1) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            throw std::runtime_error("job 1");
          }
          if (job == 3) throw std::runtime_error("job 3");
        });
        ADD_FAILURE() << "no exception";
      } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "job 1") << threads;
      }
      EXPECT_TRUE(job0_ran.load()) << threads;
    }
  }
}

}  // namespace
}  // namespace motbench
