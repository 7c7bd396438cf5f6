// The Cluster calls on MPI (the C API), compiled when motbench is built with MOTBENCH_MPI; the
// only file that includes mpi.h. cluster_single.cpp is the same calls for one process.
#ifdef MOTBENCH_WITH_MPI

#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/io/text_file.hpp"
#include "optim/distributed/cluster.hpp"

namespace motbench {

namespace {

Cluster the_world;
bool mpi_started = false;
// Cluster::communicator_ indexes this: 0 is the whole job, the others are groups made by split.
std::vector<MPI_Comm> communicators{MPI_COMM_WORLD};
// split's groups, by (communicator, groups), kept for the job: a batch of tasks asks for the
// same split every time, and making one is a collective call.
std::map<std::pair<int, int>, std::deque<Cluster>::size_type> splits;
std::deque<Cluster> groups;  // a deque: the Clusters handed out keep their addresses
int saved_stderr = -1;       // ranks other than 0: the real standard error, for abort_job

// MOTBENCH_MPI_STATS=1: rank 0 prints what its collective calls cost when the job ends (the
// README's scaling numbers come from it).
struct Traffic {
  std::size_t calls = 0, sent = 0, received = 0;
  double seconds = 0;
};
Traffic traffic;

class Timed {
 public:
  Timed() { ++traffic.calls; }
  void bytes(std::size_t sent, std::size_t received) const {
    traffic.sent += sent;
    traffic.received += received;
  }
  ~Timed() {
    traffic.seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  Timed(const Timed&) = delete;
  Timed& operator=(const Timed&) = delete;

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void print_traffic() {
  const char* wanted = std::getenv("MOTBENCH_MPI_STATS");
  if (!wanted || std::string(wanted) != "1" || the_world.rank() != 0) return;
  std::fprintf(stderr,
               "motbench: rank 0 of %d: %zu collective calls, %zu bytes sent, %zu received, "
               "%.6f s in them\n",
               the_world.size(), traffic.calls, traffic.sent, traffic.received, traffic.seconds);
}

// Set by Open MPI's mpirun, by PMIx (srun --mpi=pmix, Open MPI 4 and 5) and by PMI-1/2 (srun,
// MPICH's launchers). A process started otherwise stays single and never touches MPI, so the
// plain command starts as fast as before and needs no launcher.
bool started_by_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

// MPI counts are int: a message of 2 GiB or more would need splitting, which no result here needs.
int count_of(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("a message between the job's processes exceeds 2 GiB");
  return static_cast<int>(bytes);
}

}  // namespace

const Cluster& Cluster::world() {
  return the_world;
}

std::vector<std::string> Cluster::all_gather(std::string_view mine) const {
  if (size_ == 1) return {std::string(mine)};
  const int count = count_of(mine.size());
  const Timed timed;
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(counts.size());
  const MPI_Comm comm = communicators[static_cast<std::size_t>(communicator_)];
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    offsets[r] = count_of(total);
    total += static_cast<std::size_t>(counts[r]);
  }
  std::string all(total, '\0');
  count_of(total);  // the whole must fit an int count too
  timed.bytes(mine.size(), total);
  MPI_Allgatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE,
                 comm);
  std::vector<std::string> out;
  for (std::size_t r = 0; r < counts.size(); ++r)
    out.push_back(
        all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(counts[r])));
  return out;
}

std::string Cluster::broadcast(std::string text) const {
  if (size_ == 1) return text;
  std::uint64_t size = text.size();
  const Timed timed;
  const MPI_Comm comm = communicators[static_cast<std::size_t>(communicator_)];
  MPI_Bcast(&size, 1, MPI_UINT64_T, 0, comm);
  timed.bytes(rank_ == 0 ? size : 0, rank_ == 0 ? 0 : size);
  text.resize(size);
  MPI_Bcast(text.data(), count_of(size), MPI_BYTE, 0, comm);
  return text;
}

double Cluster::broadcast(double value) const {
  if (size_ == 1) return value;
  const Timed timed;
  timed.bytes(rank_ == 0 ? sizeof value : 0, rank_ == 0 ? 0 : sizeof value);
  MPI_Bcast(&value, 1, MPI_DOUBLE, 0, communicators[static_cast<std::size_t>(communicator_)]);
  return value;
}

const Cluster& Cluster::split(int groups_wanted) const {
  if (groups_wanted <= 1) return *this;
  const auto key = std::make_pair(communicator_, groups_wanted);
  if (const auto it = splits.find(key); it != splits.end()) return groups[it->second];
  const Timed timed;
  MPI_Comm comm = MPI_COMM_NULL;
  MPI_Comm_split(communicators[static_cast<std::size_t>(communicator_)], rank_ % groups_wanted,
                 rank_, &comm);
  Cluster group;
  group.communicator_ = static_cast<int>(communicators.size());
  communicators.push_back(comm);
  MPI_Comm_rank(comm, &group.rank_);
  MPI_Comm_size(comm, &group.size_);
  groups.push_back(group);
  splits.emplace(key, groups.size() - 1);
  return groups.back();
}

ClusterSession::ClusterSession(int& argc, char**& argv) {
  if (!started_by_launcher()) return;
  // Serialized: the runner calls MPI from one thread at a time, not always the main thread.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  mpi_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &the_world.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &the_world.size_);
  if (the_world.rank_ == 0) return;
  std::fflush(stdout);
  std::fflush(stderr);
  saved_stderr = ::dup(STDERR_FILENO);
  const int null = ::open("/dev/null", O_WRONLY);
  ::dup2(null, STDOUT_FILENO);
  ::dup2(null, STDERR_FILENO);
  ::close(null);
  discard_file_writes();
}

ClusterSession::~ClusterSession() {
  if (!mpi_started) return;
  print_traffic();
  for (std::size_t c = 1; c < communicators.size(); ++c) MPI_Comm_free(&communicators[c]);
  MPI_Finalize();
}

void ClusterSession::abort_job(int code, const std::string& line) const {
  std::string text = line + "\n";
  if (saved_stderr >= 0) {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    text = "(rank " + std::to_string(the_world.rank_) + " of " + std::to_string(the_world.size_) +
           ") " + text;
    [[maybe_unused]] const auto written = ::write(saved_stderr, text.data(), text.size());
  } else {
    std::fputs(text.c_str(), stderr);
    std::fflush(stderr);
  }
  if (mpi_started) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace motbench

#endif
