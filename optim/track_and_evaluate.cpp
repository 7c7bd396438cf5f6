#include "optim/track_and_evaluate.hpp"

#include <exception>
#include <map>
#include <tuple>

#include "optim/distributed/cluster.hpp"
#include "optim/distributed/metrics_bytes.hpp"
#include "optim/journal.hpp"
#include "trackers/sequence_tracking.hpp"

namespace motbench {

nlohmann::json to_json(const WorkUnit& unit) {
  return {{"configuration", unit.configuration},
          {"sequence", unit.sequence},
          {"class", std::string(category_name(unit.cls))}};
}

std::vector<ClassMetrics> evaluate_class(const Sequence& sequence,
                                         const PerFrame<TrackedObject>& tracks, Category cls,
                                         std::span<const EvalSettings> evaluations) {
  const SequenceView view{sequence.name, sequence.ground_truth, tracks};
  std::vector<ClassMetrics> out;
  for (const EvalSettings& settings : evaluations)
    out.push_back(evaluate_sequence_class(view, cls, settings));
  return out;
}

std::vector<ClassMetrics> track_and_evaluate(const TrackerConfig& config, const Sequence& sequence,
                                             const std::string& source, Category cls,
                                             std::span<const EvalSettings> evaluations,
                                             FileConvention convention) {
  return evaluate_class(sequence, track_sequence(config, sequence, source, convention, cls), cls,
                        evaluations);
}

std::optional<std::vector<Sequence>> load_dataset_sequences(const Dataset& dataset,
                                                            const std::vector<std::string>& names,
                                                            const std::vector<std::string>& sources,
                                                            const RunControl& control) {
  std::vector<Sequence> loaded(names.size());
  bool complete = false;
  // Each rank reads the data itself: one that cannot stops every rank with its message.
  run_agreed([&] {
    complete = run_parallel(
        names.size(),
        [&](std::size_t i) {
          std::vector<std::string> present;
          for (const std::string& s : sources)
            if (dataset.has_detections(names[i], s)) present.push_back(s);
          loaded[i] = dataset.load(names[i], present);
        },
        control);
  });
  if (!complete) return std::nullopt;
  return loaded;
}

std::vector<WorkUnit> work_units(const RunRequest& request) {
  std::vector<WorkUnit> units;
  units.reserve(request.configurations.size() * request.sequences.size() * request.classes.size());
  for (std::size_t c = 0; c < request.configurations.size(); ++c)
    for (std::size_t s = 0; s < request.sequences.size(); ++s)
      for (Category cls : request.classes) units.push_back({c, s, cls});
  return units;
}

namespace {

// The evaluations of a request, restricted to its classes.
std::vector<EvalSettings> request_evaluations(const RunRequest& request) {
  std::vector<EvalSettings> evaluations = request.evaluations;
  for (EvalSettings& e : evaluations) e.classes = request.classes;
  return evaluations;
}

// Units are ordered configuration, sequence, class: walk them in that order.
RunResult combine_request(const RunRequest& request, const std::vector<EvalSettings>& evaluations,
                          std::span<std::vector<ClassMetrics>> results) {
  const std::size_t num_classes = request.classes.size();
  RunResult out(request.configurations.size());
  for (std::size_t c = 0; c < request.configurations.size(); ++c)
    for (std::size_t e = 0; e < evaluations.size(); ++e) {
      std::vector<SequenceMetrics> sequences;
      for (std::size_t s = 0; s < request.sequences.size(); ++s) {
        const Sequence& seq = request.sequences[s];
        SequenceMetrics m{seq.name, seq.num_frames(), {}};
        const std::size_t first = (c * request.sequences.size() + s) * num_classes;
        for (std::size_t k = 0; k < num_classes; ++k) m.classes.push_back(results[first + k][e]);
        sequences.push_back(std::move(m));
      }
      out[c].push_back(combine_sequences(evaluations[e], std::move(sequences)));
    }
  return out;
}

// An external tracker that writes every class in one run is run once per (request,
// configuration, sequence) before the units, which then share its rows.
struct SharedRun {
  std::size_t request, configuration, sequence;
};
using SharedRunKey = std::tuple<std::size_t, std::size_t, std::size_t>;

bool runs_all_classes_at_once(const TrackerConfig& config, const RunRequest& request) {
  return config.external() && !config.external()->per_class && request.classes.size() > 1;
}

std::vector<SharedRun> shared_runs(std::span<const RunRequest> requests) {
  std::vector<SharedRun> out;
  for (std::size_t r = 0; r < requests.size(); ++r)
    for (std::size_t c = 0; c < requests[r].configurations.size(); ++c)
      if (runs_all_classes_at_once(requests[r].configurations[c], requests[r]))
        for (std::size_t s = 0; s < requests[r].sequences.size(); ++s) out.push_back({r, c, s});
  return out;
}

// A unit's (or a shared run's) outcome as the bytes that travel between ranks: its metrics, or
// the external tracker's failure, which is thrown only once all ran (the first in unit order),
// so the message does not depend on the scheduling or on the number of ranks.
constexpr char kDone = 0, kFailed = 1;

std::string failure_bytes(const ExternalTrackerFailure& e) {
  ByteWriter out;
  out.put(kFailed);
  out.put_string(e.what());
  return out.take();
}

void throw_first_failure(const std::vector<std::string>& outcomes) {
  for (const std::string& o : outcomes) {
    if (o.empty()) continue;  // not run: stopped
    ByteReader in(o);
    if (in.get<char>() == kFailed) throw ExternalTrackerFailure(in.get_string());
  }
}

// What every rank must agree on before sharing the units of `requests` out: the same
// configurations, sequences (by name and length), source and classes.
std::string work_fingerprint(std::span<const RunRequest> requests) {
  std::string text;
  for (const RunRequest& r : requests) {
    text += r.source + '|' + std::to_string(r.evaluations.size()) + '|' +
            std::to_string(static_cast<int>(r.convention));
    for (Category c : r.classes) text += '|' + std::string(category_name(c));
    for (const TrackerConfig& c : r.configurations) text += '|' + c.name();
    for (const Sequence& s : r.sequences)
      text += '|' + s.name + ':' + std::to_string(s.num_frames());
    text += '\n';
  }
  return text_fingerprint(text);
}

struct Job {
  std::size_t request;
  WorkUnit unit;
};

// Every unit of several requests as one batch, and the external trackers' shared runs.
struct Batch {
  std::span<const RunRequest> requests;
  std::vector<std::vector<EvalSettings>> evaluations;  // of each request
  std::vector<Job> jobs;
  std::vector<std::size_t> first_job;  // of each request
  std::vector<SharedRun> shared;
  std::map<SharedRunKey, std::size_t> shared_of;

  explicit Batch(std::span<const RunRequest> r) : requests(r), shared(shared_runs(r)) {
    for (std::size_t i = 0; i < shared.size(); ++i)
      shared_of[{shared[i].request, shared[i].configuration, shared[i].sequence}] = i;
    for (std::size_t q = 0; q < requests.size(); ++q) {
      evaluations.push_back(request_evaluations(requests[q]));
      first_job.push_back(jobs.size());
      for (const WorkUnit& u : work_units(requests[q])) jobs.push_back({q, u});
    }
  }
  // The shared run whose rows job `i` evaluates, if any.
  std::optional<std::size_t> shared_run_of(std::size_t i) const {
    const auto it =
        shared_of.find({jobs[i].request, jobs[i].unit.configuration, jobs[i].unit.sequence});
    if (it == shared_of.end()) return std::nullopt;
    return it->second;
  }
  std::size_t frames_of(std::size_t request, std::size_t sequence) const {
    return requests[request].sequences[sequence].num_frames();
  }
};

struct Placement {
  std::vector<int> shared, jobs;  // the rank of each
};

// A job using a shared run's rows runs where they are; the others go where the load is least,
// a unit costing its sequence's frames.
Placement place(const Batch& b) {
  std::vector<double> costs;
  std::vector<std::size_t> free_jobs;
  for (const SharedRun& r : b.shared)
    costs.push_back(static_cast<double>(b.frames_of(r.request, r.sequence) *
                                        b.requests[r.request].classes.size()));
  for (std::size_t i = 0; i < b.jobs.size(); ++i)
    if (!b.shared_run_of(i)) {
      free_jobs.push_back(i);
      costs.push_back(static_cast<double>(b.frames_of(b.jobs[i].request, b.jobs[i].unit.sequence)));
    }
  const std::vector<int> rank = assign_ranks(costs, Cluster::current().size());
  Placement out{{rank.begin(), rank.begin() + static_cast<std::ptrdiff_t>(b.shared.size())},
                std::vector<int>(b.jobs.size())};
  for (std::size_t k = 0; k < free_jobs.size(); ++k)
    out.jobs[free_jobs[k]] = rank[b.shared.size() + k];
  for (std::size_t i = 0; i < b.jobs.size(); ++i)
    if (const auto s = b.shared_run_of(i)) out.jobs[i] = out.shared[*s];
  return out;
}

// The shared runs, each on its rank: their rows stay there, beside the units using them.
std::optional<std::vector<PerFrame<TrackedObject>>> run_shared(const Batch& b,
                                                               const Placement& placement,
                                                               const RunControl& control,
                                                               const std::string& fingerprint) {
  std::vector<PerFrame<TrackedObject>> rows(b.shared.size());
  if (b.shared.empty()) return rows;
  const SpreadResult outcomes = run_spread(
      placement.shared,
      [&](std::size_t i) {
        const RunRequest& request = b.requests[b.shared[i].request];
        try {
          rows[i] = track_sequence(request.configurations[b.shared[i].configuration],
                                   request.sequences[b.shared[i].sequence], request.source,
                                   request.convention);
        } catch (const ExternalTrackerFailure& e) {
          return failure_bytes(e);
        }
        return std::string(1, kDone);
      },
      control, fingerprint);
  throw_first_failure(outcomes.results);
  if (!outcomes.complete) return std::nullopt;
  return rows;
}

// Job `i` tracked (or its shared run's rows taken) and evaluated, as the bytes of its outcome.
std::string run_job(const Batch& b, std::size_t i,
                    const std::vector<PerFrame<TrackedObject>>& shared_rows) {
  const RunRequest& request = b.requests[b.jobs[i].request];
  const WorkUnit& u = b.jobs[i].unit;
  const Sequence& sequence = request.sequences[u.sequence];
  const std::vector<EvalSettings>& evaluations = b.evaluations[b.jobs[i].request];
  ByteWriter out;
  try {
    const auto s = b.shared_run_of(i);
    const std::vector<ClassMetrics> metrics =
        s ? evaluate_class(sequence, shared_rows[*s], u.cls, evaluations)
          : track_and_evaluate(request.configurations[u.configuration], sequence, request.source,
                               u.cls, evaluations, request.convention);
    out.put(kDone);
    put_metrics(out, metrics);
  } catch (const ExternalTrackerFailure& e) {
    return failure_bytes(e);
  }
  return out.take();
}

// Every job's metrics, in job order, on every rank; nothing when stopped.
std::optional<std::vector<std::vector<ClassMetrics>>> run_jobs(
    const Batch& b, const Placement& placement,
    const std::vector<PerFrame<TrackedObject>>& shared_rows, const RunControl& control,
    const std::string& fingerprint) {
  const SpreadResult outcomes = run_spread(
      placement.jobs, [&](std::size_t i) { return run_job(b, i, shared_rows); }, control,
      fingerprint);
  throw_first_failure(outcomes.results);
  if (!outcomes.complete) return std::nullopt;
  std::vector<std::vector<ClassMetrics>> results;
  results.reserve(outcomes.results.size());
  for (const std::string& o : outcomes.results) {
    ByteReader in(o);
    in.get<char>();  // kDone: failures were thrown above
    results.push_back(get_metrics(in));
  }
  return results;
}

}  // namespace

std::optional<std::vector<RunResult>> run_requests(std::span<const RunRequest> requests,
                                                   const RunControl& control) {
  const Batch batch(requests);
  const Placement placement = place(batch);
  // Only ranks of a job compare fingerprints: a single process does not build one.
  const std::string fingerprint =
      Cluster::current().size() > 1 ? work_fingerprint(requests) : std::string();
  RunControl quiet = control;
  quiet.progress = nullptr;
  const auto shared_rows = run_shared(batch, placement, quiet, fingerprint);
  if (!shared_rows) return std::nullopt;
  auto results = run_jobs(batch, placement, *shared_rows, control, fingerprint);
  if (!results) return std::nullopt;
  std::vector<RunResult> out;
  for (std::size_t r = 0; r < requests.size(); ++r) {
    const std::size_t end = r + 1 < requests.size() ? batch.first_job[r + 1] : batch.jobs.size();
    out.push_back(
        combine_request(requests[r], batch.evaluations[r],
                        std::span(*results).subspan(batch.first_job[r], end - batch.first_job[r])));
  }
  return out;
}

std::optional<RunResult> run_configurations(const RunRequest& request, const RunControl& control) {
  auto results = run_requests(std::span(&request, 1), control);
  if (!results) return std::nullopt;
  return std::move(results->front());
}

}  // namespace motbench
