// `motbench sensor-fit`: estimates a sensor model from real detections against ground truth and
// writes it as a sensor-model JSON, with the check that the model reproduces what it was fitted
// on, beside the radar and lidar presets on the same ground truth.
#include <fmt/core.h>
#include <algorithm>

#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/option_lists.hpp"
#include "cli/terminal.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/protocol.hpp"
#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "core/sim/sample_statistics.hpp"
#include "core/sim/sensor_fit.hpp"
#include "results/leaderboard_run.hpp"
#include "results/sensor_fidelity.hpp"
#include "trackers/config/preset_catalog.hpp"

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
  std::size_t fidelity_seeds = 5;
  std::string fidelity_out;
  double fidelity_tolerance = 3;  // HOTA points
  int threads = 0;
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

// What the radar saw inside the boxes, for the classes whose Doppler was fitted.
void print_reflections(const sim::SensorFit& fit) {
  if (std::none_of(std::begin(kTrackedCategories), std::end(kTrackedCategories),
                   [&](Category c) { return fit.model.for_category(c)->doppler.has_value(); }))
    return;
  fmt::print(
      "\nradar reflections: share of boxes with no point, mean points of the others, Doppler sd "
      "of the true ones, share of the false ones standing still (|v_r| <= {} m/s):\n",
      sim::kStaticRadialSpeed);
  fmt::print("class       true: empty  points  sd (m/s)   false: empty  points  still\n");
  for (Category c : kTrackedCategories) {
    const auto& d = fit.model.for_category(c)->doppler;
    if (!d) continue;
    fmt::print("{:<11}{:>12.3f}{:>8.1f}{:>10.2f}", category_name(c), d->empty_fraction,
               d->mean_points, d->sigma);
    if (const auto& f = d->false_boxes)
      fmt::print("{:>15.3f}{:>8.1f}{:>7.2f}", f->empty_fraction, f->mean_points,
                 1 - f->moving_fraction);
    fmt::print("\n");
  }
}

// "center-dist d0 4 m", "3d-iou".
std::string similarity_label(const EvalSimilarity& s) {
  if (s.kind != SimilarityKind::CenterDistance) return std::string(similarity_name(s.kind));
  return fmt::format("{} d0 {} m", similarity_name(s.kind), s.zero_distance);
}

// The lowest and highest percentile of a real value among its simulations: with few tracks a
// row's spread says more than its difference.
void print_percentile_range(const FidelityTable& table) {
  if (table.seeds < 2 || table.rows.empty()) return;
  const auto [low, high] = std::minmax_element(table.rows.begin(), table.rows.end(),
                                               [](const FidelityRow& a, const FidelityRow& b) {
                                                 return a.real_percentile() < b.real_percentile();
                                               });
  const auto label = [](const FidelityRow& r) {
    return fmt::format("{:.0f} ({} {})", 100 * r.real_percentile(), category_name(r.cls), r.preset);
  };
  fmt::print(
      "real HOTA's percentile among its {} simulations (ties count half): from {} to {}; each "
      "row's in --fidelity-out\n",
      table.seeds, label(*low), label(*high));
}

// How often a faithful model would have every preset within the tolerance, and how the real
// count of presets within it compares with a faithful model's (FaithfulReference). Its medians
// are upper medians (of 50 simulations, the 26th smallest).
void print_faithful_references(const FidelityTable& table, double tolerance) {
  const std::vector<FaithfulReference> refs = faithful_references(table, tolerance);
  if (refs.empty()) return;
  fmt::print(
      "\npresets within {:g} points of the simulations' mean, real and for a faithful model (each "
      "of the {} simulations in turn as the real run, against the mean of the others):\n",
      100 * tolerance, table.seeds);
  fmt::print(
      "class        real   faithful: median   all within   at most the real count   largest "
      "|diff|: real, faithful median\n");
  for (const FaithfulReference& f : refs)
    fmt::print("{:<11}{:>6}{:>18}{:>12.0f} %{:>23.0f} %{:>19.1f}{:>8.1f}\n", category_name(f.cls),
               fmt::format("{}/{}", f.real_within, f.presets), sim::upper_median(f.within),
               100 * f.share_all_within(), 100 * f.share_at_most_real(), 100 * f.real_largest,
               100 * sim::upper_median(f.largest));
}

// Preset rows, per class HOTA (points) on the real detections, on the simulations (mean ± sd)
// and their difference.
void print_fidelity(const FidelityTable& table, const EvalSettings& evaluation, double tolerance) {
  fmt::print(
      "\nHOTA (%) on the real detections and on the fitted model simulated from the same ground "
      "truth ({} protocol, {}; simulated: mean ± sd of {} seed(s) from seed {}; diff = "
      "simulated - real):\n",
      evaluation.protocol.name, similarity_label(evaluation.similarity), table.seeds, table.seed);
  std::size_t width = 12;
  for (const FidelityRow& r : table.rows) width = std::max(width, r.preset.size());
  std::string classes = fmt::format("{:<{}}", "", width);
  std::string columns = fmt::format("{:<{}}", "preset", width);
  for (Category c : kTrackedCategories) {
    classes += fmt::format(" | {:<26}", category_name(c));
    columns += fmt::format(" | {:>5} {:>13} {:>6}", "real", "simulated", "diff");
  }
  classes.erase(classes.find_last_not_of(' ') + 1);
  fmt::print("{}\n{}\n", classes, columns);
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if (i % std::size(kTrackedCategories) == 0) fmt::print("{:<{}}", table.rows[i].preset, width);
    const FidelityRow& r = table.rows[i];
    fmt::print(" | {:>5.1f} {:>6.1f} ± {:<4.1f} {:>+6.1f}", 100 * r.real, 100 * r.simulated_mean,
               100 * r.simulated_sd, 100 * r.difference());
    if ((i + 1) % std::size(kTrackedCategories) == 0) fmt::print("\n");
  }
  print_percentile_range(table);
  print_faithful_references(table, tolerance);
}

// Every preset on the real detections and on the model's simulations; printed, and written to
// --fidelity-out when given.
void run_fidelity(const SensorFitCommandOptions& o, const Dataset& dataset,
                  const DatasetProfile& profile, const std::vector<Sequence>& sequences,
                  const sim::SensorModel& model) {
  const std::optional<EvalSettings> evaluation = fidelity_evaluation(profile);
  if (!evaluation) {
    fmt::print(stderr,
               "motbench: note: no fidelity table: every evaluation of {} needs image boxes, "
               "which simulated detections lack\n",
               dataset.name());
    return;
  }
  const SourceProfile source = profile.source(o.detections);
  FidelityRequest request{sequences,
                          source,
                          model,
                          *evaluation,
                          dataset.convention(),
                          leaderboard_presets(preset_names()),
                          o.seed,
                          o.fidelity_seeds};
  if (source.params.empty())
    fmt::print(stderr,
               "motbench: note: source {} has scores of unknown units: the presets run with "
               "their own thresholds\n",
               source.name);
  install_stop_handler();
  std::optional<FidelityTable> table;
  {
    Progress progress("fidelity");
    table = measure_fidelity(
        request, RunControl{o.threads, &stop_flag(), [&](std::size_t done, std::size_t total) {
                              progress.update(done, total);
                            }});
    if (table) progress.finish();
  }
  if (!table) throw UsageError("interrupted");
  const double tolerance = o.fidelity_tolerance / 100;
  print_fidelity(*table, request.evaluation, tolerance);
  if (o.fidelity_out.empty()) return;
  std::vector<std::string> names;
  for (const Sequence& s : sequences) names.push_back(s.name);
  nlohmann::ordered_json j{{"dataset", dataset.name()},
                           {"detections", source.name},
                           {"params", source.params},
                           {"model", model.name},
                           {"sequences", names},
                           {"protocol", request.evaluation.protocol.name},
                           {"similarity", similarity_name(request.evaluation.similarity.kind)},
                           {"zero_distance", request.evaluation.similarity.zero_distance}};
  j.update(fidelity_to_json(*table, tolerance));
  write_file_atomically(o.fidelity_out, j.dump(2) + "\n");
  fmt::print("\nwrote {}\n", o.fidelity_out);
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
  const DatasetProfile profile = dataset_profile(o.dataset, *dataset);
  fit.model.score_units = profile.source(o.detections).units;
  fit.model.fitted_on = sim::FittedOn{dataset->name(), o.detections};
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
  print_reflections(fit);
  write_file_atomically(o.out, sim::sensor_model_to_json(fit.model).dump(2) + "\n");
  fmt::print("\nwrote {} (use it as motbench simulate --sensor {})\n", o.out, o.out);
  if (o.fidelity_seeds > 0) run_fidelity(o, *dataset, profile, sequences, fit.model);
}

}  // namespace

void add_sensor_fit_command(CLI::App& app) {
  auto o = std::make_shared<SensorFitCommandOptions>();
  auto* cmd = app.add_subcommand(
      "sensor-fit",
      "Estimate a sensor model from real detections against ground truth, per class: detection "
      "probability by range (recall), miss-burst length (two-state Markov chain), centre / size "
      "/ yaw error spread (robust: 1.4826 x MAD) and heading flips, false-positive rate, "
      "persistence and placement, score distributions of true and false detections (cut "
      "normals and their quantiles), and how one object's detections hang together: the spread "
      "of the tracks' detection probabilities, the frame-to-frame correlation of centre errors, "
      "the share of false boxes beside detected objects. A "
      "detection matches an object of its class within --match-distance (BEV centre, greedy "
      "nearest first). The model is written as sensor-model JSON; the command prints the "
      "measured figures (score means of matched / unmatched detections) and the recall / "
      "false-positive rate that the fitted model and the radar and lidar presets give on the "
      "same ground truth. The fitted rates are calibrated by simulation so that the model "
      "reproduces the measured ones. Then, with --fidelity-seeds N > 0, the fidelity table: every "
      "preset's HOTA per class (the first of the dataset's leaderboard evaluations that needs no "
      "image boxes: View-of-Delft centre distance as motbench eval, KITTI 3D IoU) on the real "
      "detections "
      "against its mean and sd over N simulations of the fitted model on the same ground truth, "
      "and their difference.");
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
  cmd->add_option("--seed", o->seed, "seed of the check simulations and of the fidelity table's")
      ->capture_default_str();
  cmd->add_option("--replicas", o->replicas,
                  "simulations pooled per check (their mean recall and FP rate)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fidelity-seeds", o->fidelity_seeds,
                  "simulations of the fitted model per sequence for the fidelity table (every "
                  "preset's HOTA per class on the real detections against the mean ± sd over "
                  "these seeds, from --seed, on the same ground truth); 0 = no table")
      ->capture_default_str();
  cmd->add_option("--fidelity-tolerance", o->fidelity_tolerance,
                  "HOTA points: how often a faithful model would have every preset of a class "
                  "within this of the real value (each simulation in turn as the real run, "
                  "against the mean of the others), printed with the table")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fidelity-out", o->fidelity_out,
                  "JSON file to write the fidelity table to (HOTA as fractions)");
  cmd->add_option("--threads", o->threads, "worker threads of the fidelity table (0 = all cores)")
      ->capture_default_str();
  add_data_root_option(*cmd, o->data);
  cmd->callback([o] { run(*o); });
}

}  // namespace motbench::cli
