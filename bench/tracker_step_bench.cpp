// Whole-tracker steps, measured warm: the tracker keeps its tracks from one timed frame to the
// next as in a sequence. Frames cycle through a recorded sequence; at its end the tracker is
// reset and the first kWarmupFrames frames are replayed untimed, so every timed frame sees the
// track population of a running sequence (beyond min_hits and max_age), never a cold start.
//
// Synthetic frames of N objects: tiles of the core/sim urban scene (each tile its own seed; the
// radar sensor model with the vod-smurf parameters, as the leaderboard tracks the synthetic
// benchmark), laid on a square grid 100 m apart, added until the mean ground truth per frame
// reaches N. The density of a scene stays realistic and only its extent grows with N, which is
// what the scaling question asks (a denser scene would also grow the gate's candidates).
#include "bench/tracker_step_bench.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/sim/random.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/sensor_simulation.hpp"
#include "trackers/config/preset_catalog.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench::bench {
namespace {

constexpr std::size_t kWarmupFrames = 10;
constexpr const char* kKittiSequence = "0001";  // val, 447 frames, ~10 PointRCNN cars a frame
// The parameter sets the leaderboard uses for these sources (results/leaderboard_run.cpp).
constexpr const char* kKittiParams = "kitti-pointrcnn";
constexpr const char* kSyntheticParams = "vod-smurf";
constexpr int kSyntheticObjects[] = {10, 100, 500, 2000};

struct RecordedFrames {
  std::vector<std::vector<Detection>> detections;  // per frame
  std::vector<double> timestamps;
  std::optional<CameraCalibration> calibration;  // KITTI's, for trackers in the lidar frame
  double objects_per_frame = 0;                  // ground truth, mean over the frames
  double detections_per_frame = 0;
};

void finish(RecordedFrames& r, std::size_t ground_truth) {
  std::size_t dets = 0;
  for (const auto& f : r.detections) dets += f.size();
  const auto n = static_cast<double>(r.detections.size());
  r.objects_per_frame = static_cast<double>(ground_truth) / n;
  r.detections_per_frame = static_cast<double>(dets) / n;
}

std::string data_root() {
  if (const char* env = std::getenv("MOTBENCH_DATA"); env && *env) return env;
  const std::string beside_source = std::string(MOTBENCH_SOURCE_DIR) + "/../shared/data";
  if (std::filesystem::is_directory(beside_source)) return beside_source;
  return find_data_root();
}

bool kitti_available() {
  return std::filesystem::is_directory(data_root() + "/kitti/detections/pointrcnn_Car");
}

RecordedFrames kitti_frames() {
  const auto dataset = open_dataset("kitti", data_root());
  const Sequence seq = dataset->load(kKittiSequence, {"pointrcnn"});
  RecordedFrames r;
  r.timestamps = seq.timestamps;
  r.calibration = seq.calibration;
  std::size_t gt = 0;
  for (std::size_t k = 0; k < seq.num_frames(); ++k) {
    auto& frame = r.detections.emplace_back();
    for (const Detection& d : seq.detections.at("pointrcnn")[k])
      if (d.category == Category::Car) frame.push_back(d);
    for (const GroundTruthObject& g : seq.ground_truth[k])
      gt += g.category == Category::Car && g.track_id >= 0;
  }
  finish(r, gt);
  return r;
}

// Cell k of a square grid filled ring by ring, so that any number of tiles stays compact.
std::pair<int, int> grid_cell(int k) {
  const int ring = static_cast<int>(std::sqrt(static_cast<double>(k)));
  const int m = k - ring * ring;
  return m <= ring ? std::pair{ring, m} : std::pair{m - ring - 1, ring};
}

RecordedFrames synthetic_frames(int objects) {
  constexpr std::size_t kFrames = 100;
  constexpr double kTilePitch = 100.0;  // m; a tile's scene spans 50 m ahead and +-43 m across
  sim::ScenarioOptions options;
  options.num_frames = kFrames;
  const sim::SensorModel radar = sim::sensor_model_preset("radar");
  RecordedFrames r;
  r.detections.assign(kFrames, {});
  for (std::size_t k = 0; k < kFrames; ++k)
    r.timestamps.push_back(static_cast<double>(k) * options.frame_interval);
  std::size_t gt = 0;
  for (int tile = 0; static_cast<double>(gt) < static_cast<double>(objects) * kFrames; ++tile) {
    const std::uint64_t seed = sim::mix_seed(20261212, static_cast<std::uint64_t>(tile));
    const sim::Scenario scenario = sim::generate_scenario(options, seed, "tile");
    const PerFrame<Detection> dets = sim::simulate_detections(
        scenario.sequence, radar, sim::mix_seed(seed, 1), scenario.true_ego_poses);
    const auto [i, j] = grid_cell(tile);
    for (std::size_t k = 0; k < kFrames; ++k) {
      gt += scenario.sequence.ground_truth[k].size();
      for (Detection d : dets[k]) {
        d.box.x += kTilePitch * i, d.box.y += kTilePitch * j;
        r.detections[k].push_back(d);
      }
    }
  }
  finish(r, gt);
  return r;
}

// Frames are built on first use (not at registration), once per process.
const RecordedFrames& frames(const std::string& key) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<RecordedFrames>> cache;
  const std::lock_guard lock(mutex);
  auto& slot = cache[key];
  if (!slot) {
    slot = std::make_unique<RecordedFrames>(key == "kitti" ? kitti_frames()
                                                           : synthetic_frames(std::stoi(key)));
  }
  return *slot;
}

FrameContext context_of(const RecordedFrames& r, std::size_t k) {
  FrameContext c;
  c.frame_index = static_cast<int>(k);
  c.time = r.timestamps[k];
  c.dt = k == 0 ? 0.0 : r.timestamps[k] - r.timestamps[k - 1];
  if (r.calibration) c.calibration = &*r.calibration;
  return c;
}

// `layer`: a configuration layer on top of the preset and parameters (null: none).
void BM_TrackerStep(benchmark::State& state, const std::string& preset, const std::string& params,
                    const std::string& frames_key, const nlohmann::json& layer) {
  try {
    const RecordedFrames& r = frames(frames_key);
    std::vector<ConfigLayer> layers = tracker_config_layers(preset, params);
    if (!layer.is_null()) layers.push_back({"bench layer", layer});
    MultiClassTracker tracker = build_tracker(TrackerConfig(std::move(layers)));
    std::vector<TrackedObject> out;
    const std::size_t n = r.detections.size();
    std::size_t k = 0;
    const auto replay_warmup = [&] {
      tracker.reset();
      for (k = 0; k < kWarmupFrames; ++k) {
        out.clear();
        tracker.step(context_of(r, k), r.detections[k], out);
      }
    };
    replay_warmup();
    std::size_t reported = 0;
    for (auto _ : measured(state)) {
      if (k == n) {
        pause_measurement(state);
        replay_warmup();
        resume_measurement(state);
      }
      out.clear();
      tracker.step(context_of(r, k), r.detections[k], out);
      reported += out.size();
      ++k;
    }
    state.counters["frames_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["objects"] = r.objects_per_frame;
    state.counters["detections"] = r.detections_per_frame;
    state.counters["reported"] = static_cast<double>(reported) /
                                 static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
  } catch (const std::exception& e) {
    // Before or inside the timed loop alike: an errored run may return without finishing it,
    // and the latency gate fails on it.
    state.SkipWithError(e.what());
  }
}

}  // namespace

void register_tracker_step_benchmarks() {
  const bool kitti = kitti_available();
  for (const std::string& preset : preset_names()) {
    if (kitti) {
      const bool tuned = has_params(kKittiParams, preset);
      benchmark::RegisterBenchmark(
          ("BM_TrackerStep/" + preset + "/kitti_" + kKittiSequence + "_car").c_str(),
          BM_TrackerStep, preset, tuned ? kKittiParams : "", "kitti", nlohmann::json())
          ->Unit(benchmark::kMicrosecond)
          ->Apply(counted<32>);
    }
    const bool synthetic_tuned = has_params(kSyntheticParams, preset);
    for (int objects : kSyntheticObjects) {
      benchmark::RegisterBenchmark(
          ("BM_TrackerStep/" + preset + "/synthetic_" + std::to_string(objects)).c_str(),
          BM_TrackerStep, preset, synthetic_tuned ? kSyntheticParams : "", std::to_string(objects),
          nlohmann::json())
          ->Unit(benchmark::kMicrosecond)
          ->Apply(counted<32>);
    }
  }
  // The probabilistic presets with an option, named preset/option/frames (outside the latency
  // gate's preset/frames pattern): the physical bound on their gate (max_distance 4 m,
  // distance_bounded_similarity.hpp) and Doppler as a measurement (doppler_measurement.hpp;
  // the synthetic radar's detections carry radial velocities).
  const std::pair<const char*, nlohmann::json> options[] = {
      {"bounded_4m", {{"pipeline", {{"similarity", {{"max_distance", 4.0}}}}}}},
      {"doppler", {{"pipeline", {{"prediction", {{"doppler", nlohmann::json::object()}}}}}}}};
  for (const auto& [option, layer] : options)
    for (const char* preset : {"ab3dmot-mh", "ab3dmot-all"})
      for (int objects : kSyntheticObjects)
        benchmark::RegisterBenchmark(("BM_TrackerStep/" + std::string(preset) + "/" + option +
                                      "/synthetic_" + std::to_string(objects))
                                         .c_str(),
                                     BM_TrackerStep, preset, kSyntheticParams,
                                     std::to_string(objects), layer)
            ->Unit(benchmark::kMicrosecond)
            ->Apply(counted<32>);
}

}  // namespace motbench::bench
