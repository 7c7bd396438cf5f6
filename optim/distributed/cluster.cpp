#include "optim/distributed/cluster.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "core/io/input_error.hpp"
#include "optim/distributed/bytes.hpp"

namespace motbench {

namespace {

// The exit code main gives an error of this kind: bad input 2, anything else 1.
int exit_code_of(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError&) {
    return 2;
  } catch (...) {
    return 1;
  }
}

std::string message_of(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown error";
  }
}

// The group a run_side_by_side task runs on, while it runs; nothing outside tasks. One for the
// process, not per thread: MPI is called from one thread at a time, and a group of one rank,
// where TBB may run the task's work on other threads, makes no MPI call.
const Cluster* task_group = nullptr;

// Makes `group` the current cluster for the scope (nested tasks restore the enclosing one).
class CurrentGroup {
 public:
  explicit CurrentGroup(const Cluster& group) : enclosing_(task_group) { task_group = &group; }
  ~CurrentGroup() { task_group = enclosing_; }
  CurrentGroup(const CurrentGroup&) = delete;
  CurrentGroup& operator=(const CurrentGroup&) = delete;

 private:
  const Cluster* enclosing_;
};

}  // namespace

const Cluster& Cluster::current() {
  return task_group ? *task_group : world();
}

void run_side_by_side(std::size_t n, const std::function<std::string(std::size_t)>& task,
                      const std::function<void(std::size_t, std::string)>& take) {
  const Cluster& cluster = Cluster::current();
  if (cluster.size() == 1 || n == 0) {
    for (std::size_t i = 0; i < n; ++i) take(i, task(i));
    return;
  }
  const std::size_t groups = std::min(n, static_cast<std::size_t>(cluster.size()));
  const Cluster& group = cluster.split(static_cast<int>(groups));
  const auto mine = static_cast<std::size_t>(cluster.rank()) % groups;
  for (std::size_t first = 0; first < n; first += groups) {
    // The group's first rank (rank `mine` of `cluster`) sends its task's bytes; the others
    // of the group, and groups without a task in the last round, send nothing.
    std::string result;
    if (first + mine < n) {
      const CurrentGroup scope(group);
      result = task(first + mine);
    }
    if (!group.is_root()) result.clear();
    std::vector<std::string> all = cluster.all_gather(result);
    for (std::size_t i = first; i < std::min(n, first + groups); ++i)
      take(i, std::move(all[i - first]));
  }
}

void run_agreed(const std::function<void()>& step) {
  const Cluster& cluster = Cluster::current();
  if (cluster.size() == 1) return step();  // alone, the error is already everyone's
  ByteWriter mine;
  try {
    step();
    mine.put<int>(0);
  } catch (...) {
    mine.put<int>(exit_code_of(std::current_exception()));
    mine.put_string(message_of(std::current_exception()));
  }
  const std::vector<std::string> all = cluster.all_gather(mine.take());
  for (int r = 0; r < cluster.size(); ++r) {
    ByteReader in(all[static_cast<std::size_t>(r)]);
    if (const int code = in.get<int>(); code != 0)
      throw AgreedFailure(code,
                          fmt::format("rank {} of {}: {}", r, cluster.size(), in.get_string()));
  }
}

std::vector<int> assign_ranks(std::span<const double> costs, int ranks) {
  // Longest first, each to the least loaded rank (the first of equals): a long unit placed last
  // would leave every other rank waiting for it. Results go back in unit order regardless.
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(static_cast<std::size_t>(std::max(ranks, 1)), 0.0);
  std::vector<int> owner(costs.size(), 0);
  for (const std::size_t i : order) {
    const auto least = std::min_element(load.begin(), load.end());
    *least += costs[i];
    owner[i] = static_cast<int>(least - load.begin());
  }
  return owner;
}

SpreadResult run_spread(std::span<const int> owner,
                        const std::function<std::string(std::size_t)>& work,
                        const RunControl& control, const std::string& fingerprint) {
  const Cluster& cluster = Cluster::current();
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < owner.size(); ++i)
    if (owner[i] == cluster.rank()) mine.push_back(i);
  std::vector<std::string> local(mine.size());
  SpreadResult out;
  out.complete = run_parallel(
      mine.size(), [&](std::size_t k) { local[k] = work(mine[k]); }, control);
  out.results.resize(owner.size());
  if (cluster.size() == 1) {
    for (std::size_t k = 0; k < mine.size(); ++k) out.results[mine[k]] = std::move(local[k]);
    return out;
  }
  ByteWriter message;
  message.put_string(fingerprint);
  message.put<char>(out.complete ? 1 : 0);
  for (const std::string& r : local) message.put_string(r);
  const std::vector<std::string> all = cluster.all_gather(message.take());
  std::vector<ByteReader> from(all.begin(), all.end());
  for (std::size_t r = 0; r < from.size(); ++r) {
    if (from[r].get_string() != fingerprint)
      throw AgreedFailure(2, fmt::format("rank {} of {} ran other work than rank {}: do all ranks "
                                         "run the same command on the same data?",
                                         r, cluster.size(), cluster.rank()));
    if (!from[r].get<char>()) out.complete = false;
  }
  for (std::size_t i = 0; i < owner.size(); ++i)
    out.results[i] = from[static_cast<std::size_t>(owner[i])].get_string();
  return out;
}

}  // namespace motbench
