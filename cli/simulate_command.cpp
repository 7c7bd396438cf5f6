// `motbench simulate`: writes synthetic scenes (or real KITTI / View-of-Delft labels) with the
// detections of chosen sensor models as a dataset folder in KITTI layout.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/option_lists.hpp"
#include "cli/terminal.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/io/text_file.hpp"
#include "core/sim/kitti_export.hpp"
#include "core/sim/random.hpp"
#include "core/sim/scene_tiling.hpp"
#include "core/sim/sensor_simulation.hpp"
#include "core/sim/synthetic_dataset.hpp"

namespace motbench::cli {

namespace {

struct SimulateOptions {
  std::string sensors = "radar";
  std::size_t sequences = 12;
  std::optional<std::size_t> val_sequences;  // default: a third of --sequences
  std::size_t frames = 200;
  double objects = 16;    // per 100 frames: 6 cars, 6 pedestrians, 4 cyclists
  std::size_t tiles = 1;  // scenes side by side per sequence
  std::uint64_t seed = SyntheticOptions{}.seed;
  double ego_translation_noise = 0, ego_yaw_noise = 0;
  std::string from;  // a dataset whose labels the sensors degrade, instead of synthetic scenes
  std::string false_positives = "per-frame";  // or "per-object": rates rescaled by density
  std::string split = "all";
  std::string data;
  std::string out;
};

// The sensors by name: a preset's own name, or a JSON file's `name` (its file stem when the
// file names none).
std::vector<sim::NamedSensor> load_sensors(const std::string& list) {
  std::vector<sim::NamedSensor> sensors;
  for (const std::string& item : comma_list(list)) {
    sim::SensorModel model = sim::load_sensor_model(item);
    const auto presets = sim::sensor_model_preset_names();
    std::string name = model.name;
    if (std::find(presets.begin(), presets.end(), item) == presets.end() &&
        (name.empty() || name == "perfect"))
      name = std::filesystem::path(item).stem().string();
    if (std::any_of(sensors.begin(), sensors.end(),
                    [&](const sim::NamedSensor& s) { return s.name == name; }))
      throw UsageError(fmt::format("--sensor: two sensors are named '{}'", name));
    sensors.push_back({name, std::move(model)});
  }
  if (sensors.empty()) throw UsageError("--sensor: no sensor given");
  return sensors;
}

constexpr std::uint64_t kTileStream = 0x711e0000;

// Far enough apart that no object, false positive or pair of boxes of one tile reaches another's
// (200 m with the presets' 50 m).
double tile_spacing(const sim::ScenarioOptions& scenario,
                    const std::vector<sim::NamedSensor>& sensors) {
  double range = scenario.max_range;
  for (const auto& s : sensors) range = std::max(range, s.model.max_range);
  return 2 * range + 100;
}

std::vector<Sequence> synthetic_sequences(const SimulateOptions& o,
                                          const std::vector<sim::NamedSensor>& sensors,
                                          Progress& progress) {
  sim::ScenarioOptions scenario;
  scenario.num_frames = o.frames;
  scenario.cars_per_100_frames = o.objects * 6 / 16;
  scenario.pedestrians_per_100_frames = o.objects * 6 / 16;
  scenario.cyclists_per_100_frames = o.objects * 4 / 16;
  scenario.ego_translation_noise = o.ego_translation_noise;
  scenario.ego_yaw_noise = o.ego_yaw_noise;
  std::vector<sim::SyntheticSource> sources;
  for (const auto& s : sensors) sources.push_back({s.name, &s.model});
  const double spacing = tile_spacing(scenario, sensors);
  std::vector<Sequence> out;
  for (std::size_t i = 0; i < o.sequences; ++i) {
    // Tile 0 is the sequence --tiles 1 writes; tile k draws from a stream of its own.
    std::vector<Sequence> tiles;
    for (std::size_t k = 0; k < o.tiles; ++k)
      tiles.push_back(sim::generate_synthetic_sequence(
          scenario, k == 0 ? o.seed : sim::mix_seed(o.seed, kTileStream + k), i,
          fmt::format("{:04d}", i), sources));
    out.push_back(sim::tile_side_by_side(std::move(tiles), spacing));
    progress.update(i + 1, o.sequences);
  }
  return out;
}

// The ground truth of a real dataset's split with detections of each sensor; sequence k of
// the split draws from stream k of the seed, each sensor from its own stream within it. With
// --false-positives per-object the sensors' models are first rescaled to the split's density
// (so the files written describe the models that drew the detections).
std::vector<Sequence> degraded_sequences(const Dataset& dataset, const std::string& split,
                                         const SimulateOptions& o,
                                         std::vector<sim::NamedSensor>& sensors,
                                         Progress& progress) {
  const std::vector<std::string> names = dataset.sequences(split);
  std::vector<Sequence> out;
  for (const std::string& name : names) out.push_back(dataset.load(name, {}));
  if (o.false_positives == "per-object")
    for (sim::NamedSensor& s : sensors)
      s.model = sim::with_false_positives_per_object(s.model, out, "sensor " + s.name);
  for (std::size_t k = 0; k < out.size(); ++k) {
    for (const sim::NamedSensor& s : sensors)
      out[k].detections[s.name] = sim::simulate_detections(
          out[k], s.model, sim::source_seed(sim::mix_seed(o.seed, k), s.name));
    progress.update(k + 1, names.size());
  }
  return out;
}

// OUT/dataset.json: each sensor's score units (so that the leaderboard picks the parameter set
// of those units) and kind; a sensor of unknown units is left out, and a note says so.
void write_simulated_profile(const std::string& out, const std::vector<sim::NamedSensor>& sensors) {
  std::vector<SourceProfile> sources;
  for (const sim::NamedSensor& s : sensors) {
    SourceProfile source = simulated_source(s.name, s.model);
    if (source.units != ScoreUnits::Unknown)
      sources.push_back(std::move(source));
    else
      fmt::print(stderr,
                 "motbench: note: the scores of sensor {} leave [0, 1] and its model declares no "
                 "\"score_units\": declare them in {}/dataset.json\n",
                 s.name, out);
  }
  write_file_atomically(out + "/dataset.json", folder_profile_json(sources));
}

void run(const SimulateOptions& o) {
  if (o.out.empty()) throw UsageError("--out is required");
  if (o.false_positives == "per-object" && o.from.empty())
    throw UsageError("--false-positives per-object needs --from (a scene of real labels)");
  std::vector<sim::NamedSensor> sensors = load_sensors(o.sensors);
  std::vector<Sequence> sequences;
  std::vector<std::pair<std::string, std::vector<std::string>>> splits;
  if (o.from.empty()) {
    if (o.sequences == 0 || o.frames == 0)
      throw UsageError("--sequences and --frames must be at least 1");
    const std::size_t val = o.val_sequences.value_or(o.sequences / 3);
    if (val > o.sequences)
      throw UsageError(fmt::format("--val-sequences {} exceeds --sequences {}", val, o.sequences));
    Progress progress("simulating");
    sequences = synthetic_sequences(o, sensors, progress);
    progress.finish();
    std::vector<std::string> train, val_names;
    for (std::size_t i = 0; i < sequences.size(); ++i)
      (i + val < sequences.size() ? train : val_names).push_back(sequences[i].name);
    if (val > 0) splits = {{"train", train}, {"val", val_names}};
  } else {
    const std::unique_ptr<Dataset> dataset =
        open_dataset(o.from, o.data.empty() ? find_data_root() : o.data);
    Progress progress("degrading " + dataset->name() + " labels");
    sequences = degraded_sequences(*dataset, o.split, o, sensors, progress);
    progress.finish();
    for (const std::string& split : dataset->splits()) {
      if (split == "all") continue;
      std::vector<std::string> kept;
      for (const std::string& name : dataset->sequences(split))
        if (std::any_of(sequences.begin(), sequences.end(),
                        [&](const Sequence& s) { return s.name == name; }))
          kept.push_back(name);
      if (!kept.empty()) splits.emplace_back(split, kept);
    }
  }
  sim::write_kitti_simulation(o.out, sequences, sensors, splits);
  write_simulated_profile(o.out, sensors);
  std::size_t frames = 0, objects = 0;
  for (const Sequence& s : sequences) {
    frames += s.num_frames();
    for (const auto& f : s.ground_truth) objects += f.size();
  }
  std::string names;
  for (const auto& s : sensors) names += (names.empty() ? "" : ", ") + s.name;
  fmt::print("wrote {}: {} sequences, {} frames, {} ground-truth boxes, detections of {}\n", o.out,
             sequences.size(), frames, objects, names);
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand(
      "simulate",
      "Write a dataset in KITTI layout: synthetic urban scenes at 10 Hz (cars, pedestrians, "
      "cyclists; turns, stop-and-go, crossing paths, objects leaving and re-entering the view, a "
      "moving ego) or, with --from, the labels of a real dataset; with the detections of one or "
      "more sensor models. Files: OUT/label_02/SEQ.txt (ground truth, 17 columns, KITTI camera "
      "frame), OUT/detections/SENSOR/SEQ.txt (KITTI tracking format, id -1, score last), "
      "OUT/evaluate_tracking.seqmap (+ .train/.val), OUT/poses/SEQ.txt (ego pose per frame, "
      "synthetic only), OUT/sensor.json (the first sensor's model), OUT/sensors/SENSOR.json and "
      "OUT/dataset.json (each sensor's score units: the model's score_units, else probabilities "
      "when its scores lie in [0, 1]; the leaderboard picks the parameter set by them). "
      "The folder reads back as --dataset OUT. Same options and seed -> same bytes. With the "
      "defaults and --sensor radar,lidar,perfect it holds the built-in `synthetic` benchmark "
      "(perfect = its `labels` source).");
  cmd->add_option("--sensor", o->sensors,
                  "comma-separated sensor models: radar, lidar, perfect or a sensor-model JSON "
                  "file (see README); each is a detection source named after the preset or the "
                  "file's \"name\"")
      ->capture_default_str();
  cmd->add_option("--sequences", o->sequences, "number of synthetic sequences (0000, 0001, ...)")
      ->capture_default_str();
  cmd->add_option("--val-sequences", o->val_sequences,
                  "how many of them (the last ones) form the val split, the others train "
                  "(default: a third; 0 = no split seqmaps)");
  cmd->add_option("--frames", o->frames, "frames per synthetic sequence (10 Hz)")
      ->capture_default_str();
  cmd->add_option("--objects", o->objects,
                  "road users per 100 frames of a sequence, 6:6:4 cars:pedestrians:cyclists")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--tiles", o->tiles,
                  "independent scenes side by side in each sequence, 200 m apart across the view "
                  "(twice the longest sensor range + 100 m when more), ids renumbered, the first "
                  "one's ego poses: K times the objects at the density of one, for scaling "
                  "measurements")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", o->seed, "seed of scenes and sensors")->capture_default_str();
  cmd->add_option("--ego-translation-noise", o->ego_translation_noise,
                  "noise of the written ego-pose estimate, m per frame (random walk; ground truth "
                  "stays exact)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--ego-yaw-noise", o->ego_yaw_noise,
                  "noise of the written ego-pose estimate, rad per frame")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--from", o->from,
                  "degrade the ground truth of this dataset instead (kitti, vod or a KITTI-layout "
                  "folder): its labels, converted to the KITTI camera frame, with simulated "
                  "detections; --sequences/--frames/--objects/--tiles are then unused");
  cmd->add_option("--split", o->split, "split of --from to write")->capture_default_str();
  cmd->add_option("--false-positives", o->false_positives,
                  "with --from: 'per-frame' keeps each model's false-positive rate per frame; "
                  "'per-object' scales it by the written split's ground-truth boxes of the class "
                  "per frame over those of the data sensor-fit fitted the model on "
                  "(objects_per_frame), so that false boxes per object stay as fitted")
      ->check(CLI::IsMember({"per-frame", "per-object"}))
      ->capture_default_str();
  add_data_root_option(*cmd, o->data);
  cmd->add_option("--out", o->out, "output folder (required)");
  cmd->callback([o] { run(*o); });
}

}  // namespace motbench::cli
