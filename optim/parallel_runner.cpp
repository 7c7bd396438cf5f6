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

namespace {

// The error of the lowest failing unit, whichever failed first in time: after a unit throws,
// only the units before it still start, so which error a user reads does not depend on the
// threads.
class LowestFailure {
 public:
  explicit LowestFailure(std::size_t n) : failed_at_(n) {}

  bool skips(std::size_t i) const { return i > failed_at_.load(); }

  // Runs unit(); false when it threw (its error kept when it is the lowest so far).
  template <class Unit>
  bool run(std::size_t i, Unit&& unit) {
    try {
      unit();
      return true;
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (i < failed_at_.load()) {
        error_ = std::current_exception();
        failed_at_ = i;
      }
      return false;
    }
  }

  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::atomic<std::size_t> failed_at_;
  std::exception_ptr error_;
  std::mutex mutex_;
};

// Runs body in an arena of `threads` threads. Inside an arena of that size already (the jobs
// of run_isolated_jobs, a batch run here) it joins it: a thread of it that waits for other
// work, such as the thread that has finished its own job and waits for the last one, can then
// run its units. In an arena of their own it could not, and the last job would run on one
// thread.
template <class Body>
void in_arena(int threads, Body&& body) {
  if (tbb::this_task_arena::max_concurrency() == threads) {
    body();
  } else {
    tbb::task_arena arena(threads);
    arena.execute(body);
  }
}

}  // namespace

void run_isolated_jobs(std::size_t n, int threads, const std::function<void(std::size_t)>& job) {
  // In an MPI job every rank must make its collective calls in the same order: the jobs run one
  // after another (each still spreads its units over every rank and thread).
  if (Cluster::current().size() > 1) {
    for (std::size_t i = 0; i < n; ++i) job(i);
    return;
  }
  LowestFailure failure(n);
  in_arena(resolve_threads(threads), [&] {
    tbb::task_group group;
    for (std::size_t i = 0; i < n; ++i)
      group.run([&, i] {
        if (failure.skips(i)) return;
        tbb::this_task_arena::isolate([&] { failure.run(i, [&] { job(i); }); });
      });
    group.wait();
  });
  failure.rethrow();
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
  LowestFailure failure(n);
  in_arena(resolve_threads(control.threads), [&] {
    // Grain size 1: units are coarse (a whole tracked sequence), and their costs differ a lot.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) {
                          if (control.stop && control.stop->load()) {
                            stopped = true;
                            return;
                          }
                          if (failure.skips(i)) return;
                          if (!failure.run(i, [&] { work(i); })) return;
                          const std::size_t d = ++done;
                          if (control.progress) control.progress(d, n);
                        }
                      });
  });
  failure.rethrow();
  return !stopped.load();
}

}  // namespace motbench
