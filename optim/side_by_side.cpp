#include "optim/side_by_side.hpp"

#include <tbb/task_arena.h>

#include <string>
#include <vector>

#include "core/io/input_error.hpp"
#include "optim/distributed/bytes.hpp"
#include "optim/distributed/cluster.hpp"
#include "optim/parallel_runner.hpp"
#include "optim/tracking_objective.hpp"
#include "trackers/external/external_tracker.hpp"

namespace motbench {

namespace {

// A task's evaluations as bytes: scores and times as their bits, so that every rank's cache
// holds exactly what the evaluating rank computed.
std::string entries_bytes(const std::vector<JournalEntry>& entries) {
  ByteWriter out;
  out.put<std::uint64_t>(entries.size());
  for (const JournalEntry& e : entries) {
    out.put_string(e.stage);
    out.put<char>(e.point ? 1 : 0);
    if (e.point) out.put_vector(*e.point);
    out.put<std::uint64_t>(e.scores.values.size());
    for (const std::optional<double>& v : e.scores.values) {
      out.put<char>(v ? 1 : 0);
      out.put(v.value_or(0.0));
    }
    out.put_string(e.scores.failure);
    out.put(e.seconds);
  }
  return out.take();
}

std::vector<JournalEntry> entries_from(std::string_view bytes) {
  ByteReader in(bytes);
  std::vector<JournalEntry> entries(in.get<std::uint64_t>());
  for (JournalEntry& e : entries) {
    e.stage = in.get_string();
    if (in.get<char>()) e.point = in.get_vector<double>();
    e.scores.values.resize(in.get<std::uint64_t>());
    for (std::optional<double>& v : e.scores.values) {
      const bool present = in.get<char>() != 0;
      const auto value = in.get<double>();
      if (present) v = value;
    }
    e.scores.failure = in.get_string();
    e.seconds = in.get<double>();
  }
  return entries;
}

// Runs task(i) on a detached copy of `cache` and returns what it evaluated. Errors the
// sequential code meets again alike (bad input, a failing external tracker, a stop, an agreed
// failure) are dropped: what the task evaluated before still counts.
std::vector<JournalEntry> recorded_by(
    std::size_t i, const EvaluationCache& cache,
    const std::function<void(std::size_t, EvaluationCache&)>& task, bool in_flight = false) {
  EvaluationCache copy = cache.detached(in_flight);
  try {
    task(i, copy);
  } catch (const InputError&) {
  } catch (const ExternalTrackerFailure&) {
  } catch (const TrackingStopped&) {
  } catch (const AgreedFailure&) {
  }
  return copy.recorded();
}

}  // namespace

void evaluate_side_by_side(std::size_t n,
                           const std::function<EvaluationCache&(std::size_t)>& cache_of,
                           const std::function<void(std::size_t, EvaluationCache&)>& task) {
  // One task would run on every rank, on a copy whose evaluations reach the journal only when
  // it ends: the sequential code does it better, journaling each evaluation as it is made.
  if (Cluster::current().size() == 1 || n <= 1) return;
  run_side_by_side(
      n,
      [&](std::size_t i) {
        // Any error but those every rank of the group meets alike is this rank's alone and
        // ends the job (main's abort_job), as outside batches.
        return entries_bytes(recorded_by(i, cache_of(i), task));
      },
      [&](std::size_t i, const std::string& bytes) { cache_of(i).absorb(entries_from(bytes)); });
}

void evaluate_side_by_side(std::size_t n, EvaluationCache& cache,
                           const std::function<void(std::size_t, EvaluationCache&)>& task) {
  evaluate_side_by_side(
      n, [&](std::size_t) -> EvaluationCache& { return cache; }, task);
}

void evaluate_side_by_side(std::size_t n, EvaluationCache& cache, int threads,
                           const std::function<void(std::size_t, EvaluationCache&)>& task) {
  if (Cluster::world().size() > 1 || threads <= 1 || n <= 1)
    return evaluate_side_by_side(n, cache, task);
  // The copies read `cache` through while the tasks run; it changes only after all have ended.
  // Each task is isolated: a thread waiting for its task's units must not start another task
  // (the stack would grow by a task each time).
  std::vector<std::vector<JournalEntry>> recorded(n);
  run_parallel(
      n,
      [&](std::size_t i) {
        tbb::this_task_arena::isolate(
            [&] { recorded[i] = recorded_by(i, cache, task, /*in_flight=*/true); });
      },
      RunControl{threads, nullptr, {}});
  for (const std::vector<JournalEntry>& entries : recorded) cache.absorb(entries);
  cache.settle_in_flight();
}

}  // namespace motbench
