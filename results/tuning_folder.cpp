#include "results/tuning_folder.hpp"

#include <fmt/format.h>

#include "core/io/text_file.hpp"
#include "optim/pipeline_report.hpp"
#include "optim/tuning_report.hpp"
#include "results/leaderboard.hpp"
#include "results/study_report.hpp"

namespace motbench {

nlohmann::json StudyOrigin::tuned_on() const {
  return to_json(TunedOn{dataset, detections, train, simulation_of});
}

namespace {

void write_json(const std::string& path, const nlohmann::ordered_json& j) {
  write_file_atomically(path, j.dump(2) + "\n");
}

// The description of tracker.json and params.json: what was tuned, how and on what.
std::string tuning_description(const std::vector<TuningOutcome>& outcomes,
                               const std::string& params, const StudyOrigin& origin) {
  std::string class_list;
  for (const auto& t : outcomes) class_list += (class_list.empty() ? "" : ", ") + t.cls;
  const TuningOutcome& first = outcomes.front();
  return fmt::format(
      "Tuned by motbench tune: preset {}{}, {} / {}, classes {}, {} ({} evaluations), {} on {}.",
      first.preset, params.empty() ? "" : " with params " + params, origin.dataset,
      origin.detections, class_list, first.settings.algorithm, first.settings.max_evaluations,
      metric_name(first.settings.metric), origin.train_split);
}

}  // namespace

std::vector<std::string> write_tuning_folder(const std::string& folder,
                                             const std::vector<TuningOutcome>& outcomes,
                                             const TrackerConfig& preset, const std::string& params,
                                             const StudyOrigin& origin) {
  if (outcomes.empty()) return {};
  std::vector<std::string> conflicts;
  const nlohmann::json tuned = merge_tuned_configs(preset.resolved(), outcomes, &conflicts);
  const std::string description = tuning_description(outcomes, params, origin);
  nlohmann::ordered_json study = study_json(outcomes, conflicts, origin.wall_seconds);
  study["tuned_on"] = origin.tuned_on();
  study["offline"] = uses_offline_filter(tuned);
  write_json(folder + "/study.json", study);
  write_json(folder + "/params.json", tuned_params_json(tuned, description));
  nlohmann::ordered_json tracker = tuned;
  tracker["name"] = preset.name() + "-tuned";
  tracker["description"] = description;
  write_json(folder + "/tracker.json", tracker);
  write_file_atomically(folder + "/summary.md", tuning_summary_markdown(outcomes));
  write_file_atomically(folder + "/convergence.svg", convergence_svg(outcomes));
  write_file_atomically(folder + "/report.html", tuning_report_html(outcomes));
  return conflicts;
}

void write_pipeline_tuning_folder(const std::string& folder,
                                  const std::vector<PipelineTuningOutcome>& outcomes,
                                  const StudyOrigin& origin) {
  if (outcomes.empty()) return;
  const std::string description = fmt::format(
      "Tuned by motbench tune --search pipeline on {} / {} ({} sequences of {}), {} per class.",
      origin.dataset, origin.detections, origin.train.size(), origin.train_split,
      metric_name(outcomes.front().settings.study.metric));
  nlohmann::ordered_json study =
      pipeline_study_json(outcomes, origin.tuned_on(), origin.wall_seconds);
  if (!origin.given.empty()) study["given"] = origin.given;
  write_json(folder + "/study.json", study);
  write_file_atomically(folder + "/report.html", pipeline_report_html(study));
  write_json(folder + "/tracker.json", pipeline_tracker_json(outcomes, description));
  write_file_atomically(folder + "/summary.md", pipeline_summary_markdown(outcomes));
}

}  // namespace motbench
