#pragma once
// Side by side: the evaluations of work that does not depend on each other's scores — the
// candidates of a pipeline-search rung, the points of a SOBOL or RANDOM batch, the classes of
// --all-classes, the folds — made on different ranks of an MPI job, ahead of the ordinary
// sequential code, which then finds every score in its EvaluationCache.

#include <cstddef>
#include <functional>
#include <vector>

#include "optim/evaluation_cache.hpp"

namespace motbench {

// Runs task(i, copy) for i in [0, n) through run_side_by_side (optim/distributed/cluster.hpp):
// each task on its own rank or group of ranks, on a detached copy of cache_of(i); every rank
// absorbs every task's evaluations into cache_of(i) in task order as each round of tasks ends
// (rank 0 journals them then). The caller's sequential code that follows takes the same
// decisions from the same scores as one process and evaluates nothing again. In one process,
// in a group of one rank, or for a single task, it does nothing: the sequential code does the
// work as before (a single task spreads each evaluation's units over the ranks).
// An error every rank meets alike (bad input, an external tracker's failure, a stop) is dropped
// in a task: the sequential code meets it again, on every rank. Any other error ends the job.
void evaluate_side_by_side(std::size_t n,
                           const std::function<EvaluationCache&(std::size_t)>& cache_of,
                           const std::function<void(std::size_t, EvaluationCache&)>& task);

// The same, every task on one cache.
void evaluate_side_by_side(std::size_t n, EvaluationCache& cache,
                           const std::function<void(std::size_t, EvaluationCache&)>& task);

// The same, and outside an MPI job with threads > 1 the tasks run side by side on that many
// threads of this process instead, each on a detached copy of `cache`, absorbed in task order
// once all have ended: the journal gets the entries the sequential code would have written, in
// its order, and the sequential code that follows finds them. For work whose single evaluations
// cannot keep the threads busy (a rung of small pipeline studies). Meanwhile each evaluation
// goes to the journal's side file as it is made, so a kill loses only those in progress (the
// next resume takes the side file in); a stop keeps each task's evaluations until then.
void evaluate_side_by_side(std::size_t n, EvaluationCache& cache, int threads,
                           const std::function<void(std::size_t, EvaluationCache&)>& task);

// Jobs that each own a cache — the classes of --all-classes, each with its journal — on the
// ranks of a job: opened in turn on every rank (`open(i)`, a value whose `cache` points to the
// job's EvaluationCache), their cached work (`warm(i, opened, copy)`) side by side, then each
// job's ordinary code in turn (`run(i, opened)`), which finds its scores. Outcomes in job order.
template <class Open, class Warm, class Run>
auto run_jobs_side_by_side(std::size_t n, const Open& open, const Warm& warm, const Run& run) {
  std::vector<decltype(open(std::size_t{0}))> opened;
  for (std::size_t i = 0; i < n; ++i) opened.push_back(open(i));
  evaluate_side_by_side(
      n, [&](std::size_t i) -> EvaluationCache& { return *opened[i].cache; },
      [&](std::size_t i, EvaluationCache& copy) { warm(i, opened[i], copy); });
  std::vector<decltype(run(std::size_t{0}, opened.front()))> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(run(i, opened[i]));
  return out;
}

}  // namespace motbench
