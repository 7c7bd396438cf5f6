#include "optim/parallel_runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <exception>
#include <mutex>

#include "optim/distributed/cluster.hpp"

namespace motbench {

void run_isolated_jobs(std::size_t n, const std::function<void(std::size_t)>& job) {
  // In an MPI job every rank must make its collective calls in the same order: the jobs run one
  // after another (each still spreads its units over every rank and thread).
  if (Cluster::current().size() > 1) {
    for (std::size_t i = 0; i < n; ++i) job(i);
    return;
  }
  tbb::task_group group;
  for (std::size_t i = 0; i < n; ++i)
    group.run([&, i] { tbb::this_task_arena::isolate([&] { job(i); }); });
  group.wait();
}

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  // The cores this process may run on: a rank that mpirun or srun binds to some cores gets
  // those, not the machine's.
  return std::max(1, tbb::info::default_concurrency());
}

bool run_parallel(std::size_t n, const std::function<void(std::size_t)>& work,
                  const RunControl& control) {
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stopped{false};
  // After a unit throws, only the units before it still run, and the lowest failing unit's
  // error is the one rethrown: which error a user reads does not depend on the threads.
  std::atomic<std::size_t> failed_at{n};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto body = [&] {
    // Grain size 1: units are coarse (a whole tracked sequence), and their costs differ a lot.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) {
                          if (control.stop && control.stop->load()) {
                            stopped = true;
                            return;
                          }
                          if (i > failed_at.load()) return;
                          try {
                            work(i);
                          } catch (...) {
                            std::lock_guard lock(error_mutex);
                            if (i < failed_at.load()) {
                              error = std::current_exception();
                              failed_at = i;
                            }
                            return;
                          }
                          const std::size_t d = ++done;
                          if (control.progress) control.progress(d, n);
                        }
                      });
  };
  // Inside an arena of the size asked for (the jobs of run_isolated_jobs, a batch run here),
  // the units join it: a thread of it that waits for other work, such as the thread that has
  // finished its own job and waits for the last one, can then run them. In an arena of their
  // own it could not, and the last job would run on one thread.
  const int threads = resolve_threads(control.threads);
  if (tbb::this_task_arena::max_concurrency() == threads) {
    body();
  } else {
    tbb::task_arena arena(threads);
    arena.execute(body);
  }
  if (error) std::rethrow_exception(error);
  return !stopped.load();
}

}  // namespace motbench
