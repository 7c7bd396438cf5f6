#include "optim/track_and_evaluate.hpp"

#include <exception>
#include <map>
#include <tuple>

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
  const bool complete = run_parallel(
      names.size(),
      [&](std::size_t i) {
        std::vector<std::string> present;
        for (const std::string& s : sources)
          if (dataset.has_detections(names[i], s)) present.push_back(s);
        loaded[i] = dataset.load(names[i], present);
      },
      control);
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

// Runs `n` jobs; an external tracker's failure is kept per job and the first in job order is
// thrown once all ran, so the message does not depend on the scheduling.
bool run_keeping_failures(std::size_t n, const std::function<void(std::size_t)>& job,
                          const RunControl& control) {
  std::vector<std::exception_ptr> failures(n);
  const bool complete = run_parallel(
      n,
      [&](std::size_t i) {
        try {
          job(i);
        } catch (const ExternalTrackerFailure&) {
          failures[i] = std::current_exception();
        }
      },
      control);
  for (const std::exception_ptr& f : failures)
    if (f) std::rethrow_exception(f);
  return complete;
}

}  // namespace

std::optional<std::vector<RunResult>> run_requests(std::span<const RunRequest> requests,
                                                   const RunControl& control) {
  RunControl quiet = control;
  quiet.progress = nullptr;
  const std::vector<SharedRun> shared = shared_runs(requests);
  std::vector<PerFrame<TrackedObject>> shared_rows(shared.size());
  const bool shared_complete = run_keeping_failures(
      shared.size(),
      [&](std::size_t i) {
        const RunRequest& request = requests[shared[i].request];
        shared_rows[i] = track_sequence(request.configurations[shared[i].configuration],
                                        request.sequences[shared[i].sequence], request.source,
                                        request.convention);
      },
      quiet);
  if (!shared_complete) return std::nullopt;
  std::map<SharedRunKey, const PerFrame<TrackedObject>*> rows_of;
  for (std::size_t i = 0; i < shared.size(); ++i)
    rows_of[{shared[i].request, shared[i].configuration, shared[i].sequence}] = &shared_rows[i];

  struct Job {
    std::size_t request;
    WorkUnit unit;
  };
  std::vector<std::vector<EvalSettings>> evaluations;
  std::vector<Job> jobs;
  std::vector<std::size_t> first_job;  // of each request
  for (std::size_t r = 0; r < requests.size(); ++r) {
    evaluations.push_back(request_evaluations(requests[r]));
    first_job.push_back(jobs.size());
    for (const WorkUnit& u : work_units(requests[r])) jobs.push_back({r, u});
  }
  std::vector<std::vector<ClassMetrics>> results(jobs.size());
  const bool complete = run_keeping_failures(
      jobs.size(),
      [&](std::size_t i) {
        const RunRequest& request = requests[jobs[i].request];
        const WorkUnit& u = jobs[i].unit;
        const Sequence& sequence = request.sequences[u.sequence];
        const auto it = rows_of.find({jobs[i].request, u.configuration, u.sequence});
        results[i] =
            it != rows_of.end()
                ? evaluate_class(sequence, *it->second, u.cls, evaluations[jobs[i].request])
                : track_and_evaluate(request.configurations[u.configuration], sequence,
                                     request.source, u.cls, evaluations[jobs[i].request],
                                     request.convention);
      },
      control);
  if (!complete) return std::nullopt;
  std::vector<RunResult> out;
  for (std::size_t r = 0; r < requests.size(); ++r) {
    const std::size_t end = r + 1 < requests.size() ? first_job[r + 1] : jobs.size();
    out.push_back(combine_request(requests[r], evaluations[r],
                                  std::span(results).subspan(first_job[r], end - first_job[r])));
  }
  return out;
}

std::optional<RunResult> run_configurations(const RunRequest& request, const RunControl& control) {
  auto results = run_requests(std::span(&request, 1), control);
  if (!results) return std::nullopt;
  return std::move(results->front());
}

}  // namespace motbench
