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

}  // namespace

void run_agreed(const std::function<void()>& step) {
  const Cluster& cluster = Cluster::world();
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
  const Cluster& cluster = Cluster::world();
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
