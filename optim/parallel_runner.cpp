#include "optim/parallel_runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <exception>
#include <mutex>
#include <thread>

namespace motbench {

void run_isolated_jobs(std::size_t n, const std::function<void(std::size_t)>& job) {
  tbb::task_group group;
  for (std::size_t i = 0; i < n; ++i)
    group.run([&, i] { tbb::this_task_arena::isolate([&] { job(i); }); });
  group.wait();
}

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

bool run_parallel(std::size_t n, const std::function<void(std::size_t)>& work,
                  const RunControl& control) {
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stopped{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  tbb::task_arena arena(resolve_threads(control.threads));
  arena.execute([&] {
    // Grain size 1: units are coarse (a whole tracked sequence), and their costs differ a lot.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) {
                          if ((control.stop && control.stop->load()) || stopped.load()) {
                            stopped = true;
                            return;
                          }
                          try {
                            work(i);
                          } catch (...) {
                            std::lock_guard lock(error_mutex);
                            if (!error) error = std::current_exception();
                            stopped = true;
                            return;
                          }
                          const std::size_t d = ++done;
                          if (control.progress) control.progress(d, n);
                        }
                      });
  });
  if (error) std::rethrow_exception(error);
  return !stopped.load();
}

}  // namespace motbench
