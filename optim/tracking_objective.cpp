#include "optim/tracking_objective.hpp"

#include <algorithm>
#include <map>
#include <mutex>

#include "core/eval/results_json.hpp"
#include "core/io/input_error.hpp"
#include "optim/track_and_evaluate.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench {

std::optional<std::shared_ptr<const TrackingData>> load_tracking_data(
    const Dataset& dataset, std::vector<std::string> names, const std::string& source,
    const EvalSettings& evaluation, const RunControl& control) {
  auto loaded = load_dataset_sequences(dataset, names, {source}, control);
  if (!loaded) return std::nullopt;
  return std::make_shared<const TrackingData>(
      TrackingData{std::move(*loaded), source, evaluation, dataset.convention()});
}

// run_configurations takes a contiguous span of sequences: each list of names asked for (the
// training split, a fold, ...) gets its own copy, made on first use. Studies ask for a handful.
struct TrackingObjective::Subsets {
  std::mutex mutex;
  std::map<std::vector<std::string>, std::shared_ptr<const std::vector<Sequence>>> lists;

  std::shared_ptr<const std::vector<Sequence>> get(const TrackingData& data,
                                                   const std::vector<std::string>& names) {
    std::lock_guard lock(mutex);
    auto& slot = lists[names];
    if (slot) return slot;
    std::vector<Sequence> subset;
    for (const std::string& name : names) {
      const auto it = std::find_if(data.sequences.begin(), data.sequences.end(),
                                   [&](const Sequence& s) { return s.name == name; });
      if (it == data.sequences.end())
        throw InputError("", "", "sequence", "sequence " + name + " was not loaded for the study");
      subset.push_back(*it);
    }
    slot = std::make_shared<const std::vector<Sequence>>(std::move(subset));
    return slot;
  }
};

TrackingObjective::TrackingObjective(std::shared_ptr<const TrackingData> data, Category cls,
                                     RunControl control)
    : data_(std::move(data)),
      subsets_(std::make_shared<Subsets>()),
      cls_(cls),
      control_(std::move(control)) {}

Scores TrackingObjective::operator()(const nlohmann::json& config,
                                     const std::vector<std::string>& sequences) const {
  try {
    return scores_of(evaluation(config, sequences).combined.at(0));
  } catch (const ExternalTrackerFailure& e) {
    Scores failed;
    failed.failure = e.what();
    return failed;
  }
}

std::vector<ClassMetrics> TrackingObjective::per_sequence(
    const nlohmann::json& config, const std::vector<std::string>& sequences) const {
  std::vector<ClassMetrics> out;
  for (auto& s : evaluation(config, sequences).sequences) out.push_back(std::move(s.classes.at(0)));
  return out;
}

Evaluation TrackingObjective::evaluation(const nlohmann::json& config,
                                         const std::vector<std::string>& sequences) const {
  const auto subset = subsets_->get(*data_, sequences);
  const TrackerConfig tracker({ConfigLayer{"tuned configuration", config}});
  const RunRequest request{std::span<const TrackerConfig>(&tracker, 1),
                           *subset,
                           data_->source,
                           {cls_},
                           {data_->evaluation},
                           data_->convention};
  RunControl control = control_;
  control.progress = nullptr;  // studies report evaluations, not units
  const auto result = run_configurations(request, control);
  if (!result) throw TrackingStopped();
  return std::move(result->at(0).at(0));
}

}  // namespace motbench
