#pragma once
// Cluster: the processes of one job — the ranks of an MPI job started by mpirun or srun, or a
// single process — as the runner sees them. Every rank runs the same command on the same data
// and takes the same decisions; the runner's units are spread over the ranks and their results
// gathered back in the fixed unit order, so every rank combines exactly what a single process
// would, and independent tasks run side by side on groups of ranks. Only rank 0 writes files. The
// MPI code is in cluster_mpi.cpp alone (built with MOTBENCH_MPI); without it a single-process
// implementation of the same calls is compiled.

#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "optim/parallel_runner.hpp"

namespace motbench {

class Cluster {
 public:
  // This process's job (a single process until a ClusterSession started an MPI job).
  static const Cluster& world();
  // The ranks the running code shares its work with: the job, or inside a task of
  // run_side_by_side the group of ranks that runs the task (often this rank alone).
  static const Cluster& current();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  // Collective calls: every rank makes the same ones in the same order.
  // Every rank's `mine`, in rank order, on every rank.
  std::vector<std::string> all_gather(std::string_view mine) const;
  // Rank 0's `text` on every rank (the others' argument is ignored).
  std::string broadcast(std::string text) const;
  // Rank 0's value on every rank, bit for bit.
  double broadcast(double value) const;
  // The ranks split into `groups` groups, rank r in group r mod `groups` (ordered by rank): this
  // rank's group. Collective; made once per `groups` and kept for the job.
  const Cluster& split(int groups) const;

 private:
  friend class ClusterSession;
  int rank_ = 0, size_ = 1;
  int communicator_ = 0;  // which of cluster_mpi.cpp's communicators (0: the whole job)
};

// Starts the MPI job when motbench was started by an MPI launcher (mpirun, srun), else does
// nothing; ends it when destroyed. One, first thing in main. On ranks other than 0, standard
// output and error are silenced (rank 0 reports for the job) and file writes are discarded.
class ClusterSession {
 public:
  ClusterSession(int& argc, char**& argv);
  ~ClusterSession();
  ClusterSession(const ClusterSession&) = delete;
  ClusterSession& operator=(const ClusterSession&) = delete;

  // Reports `line` (an error that only this rank may have met) and ends the whole job with
  // `code`. A rank other than 0 waits a moment first: when every rank met the same error, rank
  // 0's report ends the job and the user reads one line, not one per rank.
  [[noreturn]] void abort_job(int code, const std::string& line) const;
};

// An error every rank throws at the same point, after the ranks agreed on it: rank 0 reports it,
// and every rank exits with `exit_code` without tearing the job down.
struct AgreedFailure : std::runtime_error {
  AgreedFailure(int code, const std::string& what) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

// Runs `step` on every rank; when it throws on any rank, every rank throws AgreedFailure with
// the lowest failing rank's message (exit code 2 for bad input, else 1). For the steps a rank
// may fail alone: reading the data from its own file system.
void run_agreed(const std::function<void()>& step);

// Which rank runs each unit, given its estimated cost: the longest first, each to the rank with
// the least cost so far (the first of equals), so that ranks end at about the same time.
std::vector<int> assign_ranks(std::span<const double> costs, int ranks);

struct SpreadResult {
  bool complete = true;              // false: stopped (on some rank) before every unit ran
  std::vector<std::string> results;  // every unit's bytes, in unit order, on every rank
};

// Runs work(i) for the units `owner` gives this rank, on the local runner (`control`: its
// threads, stop flag and progress), and gathers every unit's result on every rank, in one
// collective call. `fingerprint` names the work (its units and their data): unless every rank
// had the same, every rank throws AgreedFailure (exit 2) instead of combining parts of
// different work. An exception from `work` is this rank's alone: it ends the job (main's
// abort_job); errors the job must go on with belong in the result bytes.
SpreadResult run_spread(std::span<const int> owner,
                        const std::function<std::string(std::size_t)>& work,
                        const RunControl& control, const std::string& fingerprint);

// Runs tasks 0..n-1 that do not depend on each other side by side and hands every task's bytes
// to `take`, on every rank, in task order. Task i runs on group i mod G of G = min(n, size)
// groups (split), in round i / G; inside it Cluster::current() is that group, so the task's own
// collective calls stay in it. After each round one all-gather brings the round's results to
// every rank, and `take` sees them before the next round starts (rank 0 journals as rounds
// end). On one rank: take(i, task(i)) for each i in turn. An exception from a task is this
// rank's alone (main's abort_job ends the job): tasks carry the errors the job must go on with
// in their bytes.
void run_side_by_side(std::size_t n, const std::function<std::string(std::size_t)>& task,
                      const std::function<void(std::size_t, std::string)>& take);

}  // namespace motbench
