#include "results/ego_motion_board.hpp"

#include <fmt/format.h>

#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/metric_registry.hpp"
#include "core/eval/protocol.hpp"
#include "core/sim/synthetic_dataset.hpp"
#include "optim/track_and_evaluate.hpp"
#include "results/leaderboard_run.hpp"
#include "trackers/config/tracker_config.hpp"

namespace motbench {

namespace {

constexpr const char* kSource = "labels";
struct ColumnField {
  const char* metric;
  const char* field;
};
constexpr ColumnField kColumns[] = {
    {"hota", "HOTA"}, {"hota", "DetA"}, {"hota", "AssA"}, {"clear", "MOTA"}, {"clear", "MOTP"}};

// The preset with its parameter set for the labels and "ego_motion" set.
TrackerConfig with_ego_motion(const std::string& preset, const std::string& params, bool on) {
  auto layers = tracker_config_layers(preset, params);
  layers.push_back({"ego-motion board", {{"pipeline", {{"ego_motion", on}}}}});
  return TrackerConfig(std::move(layers));
}

struct Variant {
  const char* label;
  bool noisy_poses;
  bool compensate;
};
constexpr Variant kVariants[] = {{"true ego motion", false, true},
                                 {"stationary ego", false, false},
                                 {"estimated ego motion", true, true}};

}  // namespace

std::optional<Table> run_ego_motion_board(const EgoMotionBoardOptions& o,
                                          const RunControl& control) {
  SyntheticOptions noisy;
  noisy.scenario.ego_translation_noise = o.translation_noise;
  noisy.scenario.ego_yaw_noise = o.yaw_noise;
  const std::unique_ptr<Dataset> datasets[] = {make_synthetic_dataset(),
                                               make_synthetic_dataset(noisy)};
  const SourceProfile source = synthetic_profile().source(kSource);
  std::vector<Sequence> sequences[2];
  for (int k = 0; k < 2; ++k) {
    auto loaded = load_dataset_sequences(*datasets[k], datasets[k]->sequences(o.split), {kSource},
                                         RunControl{control.threads, control.stop, {}});
    if (!loaded) return std::nullopt;
    sequences[k] = std::move(*loaded);
  }
  std::vector<TrackerConfig> configs[2];
  for (const std::string& preset : o.presets)
    for (const Variant& v : kVariants)
      configs[v.noisy_poses].push_back(
          with_ego_motion(preset, params_for(preset, source), v.compensate));
  const EvalSettings settings = default_settings(*find_protocol(datasets[0]->protocol()));
  std::vector<RunRequest> requests;
  for (int k = 0; k < 2; ++k)
    requests.push_back(RunRequest{configs[k],
                                  sequences[k],
                                  kSource,
                                  {std::begin(kTrackedCategories), std::end(kTrackedCategories)},
                                  {settings},
                                  datasets[k]->convention()});
  const auto results = run_requests(requests, control);
  if (!results) return std::nullopt;

  Table t;
  t.title = fmt::format(
      "Ego motion (seed paper, Table 3): synthetic {} / labels, class average, estimated poses "
      "with {} m and {} rad of noise per frame",
      o.split, o.translation_noise, o.yaw_noise);
  t.row_header = "tracker: ego motion";
  for (const ColumnField& c : kColumns) t.columns.push_back({c.field, true, true});
  std::size_t next[2] = {0, 0};
  for (const std::string& preset : o.presets)
    for (const Variant& v : kVariants) {
      const ClassMetrics& m = (*results)[v.noisy_poses][next[v.noisy_poses]++][0].class_averaged;
      t.rows.push_back(fmt::format("{}: {}", preset, v.label));
      std::vector<std::optional<double>> row;
      for (const ColumnField& c : kColumns)
        row.push_back(find_metric_field(c.metric, c.field)->value(m));
      t.values.push_back(std::move(row));
    }
  return t;
}

}  // namespace motbench
