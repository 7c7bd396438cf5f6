#pragma once
// Tuning on a dataset's sequences: preset and pipeline tuning jobs of several classes run over
// the TrackingObjective of each job's class, with a callback after every fresh evaluation (what
// a progress line counts; journaled evaluations cost nothing and are not reported).

#include <functional>
#include <memory>
#include <vector>

#include "optim/pipeline_tuning.hpp"
#include "optim/tracking_objective.hpp"
#include "optim/tuning.hpp"

namespace motbench {

// Called from worker threads after each evaluation of a training or held-out split.
using EvaluationDone = std::function<void()>;

// run_tunings with each task's class tracked on `data`. Throws TrackingStopped when stopped.
std::vector<TuningOutcome> run_tracking_tunings(const std::vector<TuningTask>& tasks,
                                                const std::shared_ptr<const TrackingData>& data,
                                                const RunControl& control,
                                                const EvaluationDone& on_evaluation);

// run_pipeline_tunings with each task's class tracked on `data`.
std::vector<PipelineTuningOutcome> run_tracking_pipeline_tunings(
    const std::vector<PipelineTuningTask>& tasks, const std::shared_ptr<const TrackingData>& data,
    const RunControl& control, const EvaluationDone& on_evaluation);

}  // namespace motbench
