#pragma once
// Side by side: the evaluations of work that does not depend on each other's scores — the
// candidates of a pipeline-search rung, the points of a SOBOL or RANDOM batch, the classes of
// --all-classes, the folds — made on different ranks of an MPI job, ahead of the ordinary
// sequential code, which then finds every score in its EvaluationCache.

#include <cstddef>
#include <functional>

#include "optim/evaluation_cache.hpp"

namespace motbench {

// Runs task(i, copy) for i in [0, n) through run_side_by_side (optim/distributed/cluster.hpp):
// each task on its own rank or group of ranks, on a detached copy of cache_of(i); every rank
// absorbs every task's evaluations into cache_of(i) in task order as each round of tasks ends
// (rank 0 journals them then). The caller's sequential code that follows takes the same
// decisions from the same scores as one process and evaluates nothing again. In one process,
// in a group of one rank, or for a single task, it does nothing: the sequential code does the
// work as before (a single task spreads each evaluation's units over the ranks).
// An error in a task is dropped: the sequential code meets it again, on every rank alike.
void evaluate_side_by_side(std::size_t n,
                           const std::function<EvaluationCache&(std::size_t)>& cache_of,
                           const std::function<void(std::size_t, EvaluationCache&)>& task);

// The same, every task on one cache.
void evaluate_side_by_side(std::size_t n, EvaluationCache& cache,
                           const std::function<void(std::size_t, EvaluationCache&)>& task);

}  // namespace motbench
