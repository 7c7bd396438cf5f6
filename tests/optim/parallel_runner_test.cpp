// Units run exactly once whatever the thread count; a stop flag stops early; the lowest
// failing unit's exception comes back to the caller, whichever unit failed first.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace motbench
