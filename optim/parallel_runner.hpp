#pragma once
// ParallelRunner: runs independent work units on a oneTBB task arena of a chosen size, with a
// cooperative stop flag (Ctrl-C) and a progress callback. Each unit writes only its own result
// slot, and callers combine slots in index order, so results never depend on the thread count.

#include <atomic>
#include <cstddef>
#include <functional>

namespace motbench {

struct RunControl {
  int threads = 0;                          // 0: all cores
  const std::atomic<bool>* stop = nullptr;  // set to stop; running units finish
  std::function<void(std::size_t done, std::size_t total)> progress;  // called from workers
};

// Calls work(i) for i in [0, n), in parallel. Returns false when stopped before all ran.
// When units throw, the units after the lowest failing one are skipped (those running finish)
// and its exception is rethrown once the others have ended: the same one for any thread count.
bool run_parallel(std::size_t n, const std::function<void(std::size_t)>& work,
                  const RunControl& control);

// Calls job(i) for i in [0, n) as parallel oneTBB tasks in an arena of `threads` threads (0: all
// cores), each isolated so that its own nested parallel work never runs another job's (a study
// waiting on its units must not pick up a second study); run_parallel inside a job with the same
// thread count joins that arena, so the whole call uses `threads` threads. Each job fills its own
// slot, so results do not depend on the scheduling. Failures as in run_parallel: jobs after the
// lowest failing one that have not started are skipped, and its exception is rethrown.
void run_isolated_jobs(std::size_t n, int threads, const std::function<void(std::size_t)>& job);

// The number of threads `threads` stands for (0 -> the cores this process may run on).
int resolve_threads(int threads);

}  // namespace motbench
