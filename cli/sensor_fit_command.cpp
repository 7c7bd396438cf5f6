// `motbench sensor-fit`: estimates a sensor model from real detections against ground truth and
// writes it as a sensor-model JSON, with the check that the model reproduces what it was fitted
// on, beside the radar and lidar presets on the same ground truth.
#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/terminal.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "core/sim/sensor_fit.hpp"

namespace motbench::cli {

namespace {

struct SensorFitCommandOptions {
  std::string dataset = "vod";
  std::string detections = "smurf";
  std::string split = "all";
  std::string out = "sensor-fit.json";
  std::string name;
  double match_distance = 2.0;
  std::uint64_t seed = 1;
  std::size_t replicas = 50;
  std::string data;
};

void print_table(const sim::SensorFit& fit, const sim::DetectionStatistics& again,
                 const sim::DetectionStatistics& radar, const sim::DetectionStatistics& lidar,
                 const SensorFitCommandOptions& o) {
  fmt::print(
      "class       gt boxes  recall  FP/frame  miss burst  centre sd x/y (m)  yaw sd  flips  "
      "score true/false\n");
  for (Category c : kTrackedCategories) {
    const sim::ClassDetectionStatistics& m = fit.measured.for_category(c);
    const sim::ClassSensorModel& f = *fit.model.for_category(c);
    fmt::print(
        "{:<11}{:>9}{:>8.3f}{:>10.2f}{:>12.1f}{:>10.2f} / {:<6.2f}{:>8.2f}{:>7.2f}{:>8.2f} / "
        "{:.2f}\n",
        category_name(c), m.ground_truth, m.recall(), m.false_positives_per_frame(),
        m.mean_miss_burst, f.position_sigma[0], f.position_sigma[1], f.yaw_sigma,
        f.yaw_flip_probability, m.mean_true_score, m.mean_false_score);
  }
  fmt::print(
      "\nrecall / FP per frame on the same ground truth (simulations: mean of {}, seed {}):\n",
      o.replicas, o.seed);
  fmt::print("class         measured     fitted model   radar preset   lidar preset\n");
  for (Category c : kTrackedCategories) {
    const auto cell = [&](const sim::DetectionStatistics& s) {
      const auto& x = s.for_category(c);
      return fmt::format("{:.3f} / {:<5.2f}", x.recall(), x.false_positives_per_frame());
    };
    fmt::print("{:<11}{:>15}{:>15}{:>15}{:>15}\n", category_name(c), cell(fit.measured),
               cell(again), cell(radar), cell(lidar));
  }
}

void run(const SensorFitCommandOptions& o) {
  const std::unique_ptr<Dataset> dataset =
      open_dataset(o.dataset, o.data.empty() ? find_data_root() : o.data);
  std::vector<Sequence> sequences;
  const std::vector<std::string> names = dataset->sequences(o.split);
  Progress progress("reading " + dataset->name());
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (dataset->has_detections(names[i], o.detections))
      sequences.push_back(dataset->load(names[i], {o.detections}));
    progress.update(i + 1, names.size());
  }
  progress.finish();
  if (sequences.empty())
    throw InputError("", "", "detections",
                     fmt::format("source '{}' has no detections on split {} of dataset {}",
                                 o.detections, o.split, dataset->name()));
  sim::SensorFitOptions options;
  options.match_distance = o.match_distance;
  const std::string name =
      o.name.empty() ? fmt::format("{}-{}-fit", dataset->name(), o.detections) : o.name;
  sim::SensorFit fit = sim::fit_sensor_model(sequences, o.detections, name, options);
  // A simulation of the model then has the units of the fitted source (its parameter set).
  fit.model.score_units = dataset_profile(o.dataset, *dataset).source(o.detections).units;
  const auto simulate = [&](const sim::SensorModel& model) {
    return sim::measure_simulated(sequences, model, o.seed, options, o.replicas);
  };
  const auto again = simulate(fit.model);
  const auto radar = simulate(sim::sensor_model_preset("radar"));
  const auto lidar = simulate(sim::sensor_model_preset("lidar"));
  std::string list;
  for (const Sequence& s : sequences) list += (list.empty() ? "" : " ") + s.name;
  fmt::print("{} / {}: {} sequence(s) ({}), match within {} m (BEV centre)\n\n", dataset->name(),
             o.detections, sequences.size(), list, o.match_distance);
  print_table(fit, again, radar, lidar, o);
  write_file_atomically(o.out, sim::sensor_model_to_json(fit.model).dump(2) + "\n");
  fmt::print("\nwrote {} (use it as motbench simulate --sensor {})\n", o.out, o.out);
}

}  // namespace

void add_sensor_fit_command(CLI::App& app) {
  auto o = std::make_shared<SensorFitCommandOptions>();
  auto* cmd = app.add_subcommand(
      "sensor-fit",
      "Estimate a sensor model from real detections against ground truth, per class: detection "
      "probability by range (recall), miss-burst length (two-state Markov chain), centre / size "
      "/ yaw error spread (robust: 1.4826 x MAD) and heading flips, false-positive rate, "
      "persistence and placement, score distributions of true and false detections. A "
      "detection matches an object of its class within --match-distance (BEV centre, greedy "
      "nearest first). The model is written as sensor-model JSON; the command prints the "
      "measured figures (score means of matched / unmatched detections) and the recall / "
      "false-positive rate that the fitted model and the radar and lidar presets give on the "
      "same ground truth. The fitted rates are calibrated by simulation so that the model "
      "reproduces the measured ones.");
  cmd->add_option("--dataset", o->dataset, "kitti, vod, synthetic or a KITTI-layout folder")
      ->capture_default_str();
  cmd->add_option("--detections", o->detections,
                  "detection source to fit (smurf, pointrcnn, radar, ...)")
      ->capture_default_str();
  cmd->add_option("--split", o->split,
                  "split; its sequences without detections of the source are skipped")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "sensor-model JSON to write")->capture_default_str();
  cmd->add_option("--name", o->name, "model name (default DATASET-SOURCE-fit)");
  cmd->add_option("--match-distance", o->match_distance, "match gate, m")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the check simulations")->capture_default_str();
  cmd->add_option("--replicas", o->replicas,
                  "simulations pooled per check (their mean recall and FP rate)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--data", o->data,
                  "folder holding kitti/ and vod/ (default: $MOTBENCH_DATA or ../shared/data)");
  cmd->callback([o] { run(*o); });
}

}  // namespace motbench::cli
