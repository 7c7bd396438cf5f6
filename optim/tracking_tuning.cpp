#include "optim/tracking_tuning.hpp"

#include "core/io/input_error.hpp"

namespace motbench {

namespace {

TrackingObjective class_objective(const std::string& cls,
                                  const std::shared_ptr<const TrackingData>& data,
                                  const RunControl& control) {
  const auto category = parse_tracked_category(cls);
  if (!category) throw InputError("", "", "class", "unknown class " + cls);
  return TrackingObjective(data, *category, control);
}

}  // namespace

std::vector<TuningOutcome> run_tracking_tunings(const std::vector<TuningTask>& tasks,
                                                const std::shared_ptr<const TrackingData>& data,
                                                const RunControl& control,
                                                const EvaluationDone& on_evaluation) {
  std::vector<Objective> objectives;
  std::vector<SequenceObjective> per_sequence;
  for (const TuningTask& t : tasks) {
    const TrackingObjective objective = class_objective(t.cls, data, control);
    objectives.push_back([objective, on_evaluation](const nlohmann::json& cfg,
                                                    const std::vector<std::string>& seqs) {
      const Scores s = objective(cfg, seqs);
      if (on_evaluation) on_evaluation();
      return s;
    });
    per_sequence.push_back(
        [objective](const nlohmann::json& cfg, const std::vector<std::string>& seqs) {
          return objective.per_sequence(cfg, seqs);
        });
  }
  return run_tunings(tasks, objectives, control.threads, per_sequence);
}

std::vector<PipelineTuningOutcome> run_tracking_pipeline_tunings(
    const std::vector<PipelineTuningTask>& tasks, const std::shared_ptr<const TrackingData>& data,
    const RunControl& control, const EvaluationDone& on_evaluation) {
  std::vector<SequenceObjective> objectives;
  for (const PipelineTuningTask& t : tasks) {
    const TrackingObjective objective = class_objective(t.cls, data, control);
    objectives.push_back([objective, on_evaluation](const nlohmann::json& cfg,
                                                    const std::vector<std::string>& seqs) {
      auto s = objective.per_sequence(cfg, seqs);
      if (on_evaluation) on_evaluation();
      return s;
    });
  }
  return run_pipeline_tunings(tasks, objectives, control.threads);
}

}  // namespace motbench
