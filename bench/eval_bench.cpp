// Evaluation of one sequence, all three classes, HOTA + CLEAR + Identity (+ Count), as the
// leaderboard and every study run it: on a real KITTI reference case (when ../shared is there),
// on a synthetic sequence with a seeded imperfect tracker, and on scenes of 10 to 2,000 objects
// a frame (BM_EvaluateSequence/objects_N: the cost per object must not grow with N). Files are read
// outside the loop; reading them is its own benchmark (the larger part of a `motbench eval` run).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/evaluation.hpp"
#include "core/eval/tracking_file_evaluation.hpp"
#include "core/sim/random.hpp"
#include "core/sim/scenario.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

void BM_EvaluateSequence(benchmark::State& state, const LoadedSequence& seq,
                         const EvalSettings& settings) {
  const SequenceView view = seq.view();
  for (auto _ : bench::measured(state)) benchmark::DoNotOptimize(evaluate_sequence(view, settings));
  state.counters["frames"] = static_cast<double>(view.num_frames());
  state.SetItemsProcessed(state.iterations());
}

// KITTI sequence 0000 of reference case kitti-s1 (154 frames, tracker with seeded faults).
const LoadedSequence& kitti_sequence() {
  static const LoadedSequence seq = [] {
    const std::string dir = std::string(MOTBENCH_SOURCE_DIR) + "/../shared/reference/eval/kitti-s1";
    std::vector<std::string> warnings;
    EvalInputs in{dir + "/gt", dir + "/tracker", dir + "/seqmap"};
    return load_sequences(in, kitti_protocol(), warnings).front();
  }();
  return seq;
}

// Reports each ground-truth object with 0.3 m jitter, missing 10 % of its frames and taking
// id + `id_offset` once in a while; with `clutter` > 0 also that fraction of false tracks near
// real objects (ids offset by 200,000,000).
void add_imperfect_tracks(const PerFrame<GroundTruthObject>& gt, PerFrame<TrackedObject>& tracks,
                          std::mt19937& rng, int id_offset, double clutter) {
  std::normal_distribution<double> jitter(0, 0.3), scatter(0, 3);
  std::uniform_real_distribution<double> u(0, 1);
  tracks.resize(gt.size());
  for (std::size_t t = 0; t < gt.size(); ++t)
    for (const GroundTruthObject& g : gt[t]) {
      if (g.track_id < 0) continue;
      TrackedObject o;
      o.category = g.category;
      if (clutter > 0 && u(rng) < clutter) {
        o.track_id = 200'000'000 + g.track_id;
        o.box = g.box;
        o.box.x += scatter(rng), o.box.y += scatter(rng);
        tracks[t].push_back(o);
      }
      if (u(rng) < 0.1) continue;
      o.track_id = g.track_id + (u(rng) < 0.02 ? id_offset : 0);
      o.box = g.box;
      o.box.x += jitter(rng), o.box.y += jitter(rng);
      tracks[t].push_back(o);
    }
}

// Synthetic sequence 0000 (200 frames) with imperfect tracks, no clutter.
const LoadedSequence& synthetic_sequence() {
  static const LoadedSequence seq = [] {
    const Sequence s = open_dataset("synthetic", "")->load("0000", {});
    LoadedSequence out;
    out.name = s.name;
    out.ground_truth = s.ground_truth;
    std::mt19937 rng(11);
    add_imperfect_tracks(out.ground_truth, out.tracks, rng, 1000, 0);
    return out;
  }();
  return seq;
}

// About `objects` ground-truth objects a frame (100 frames): tiles of the core/sim urban scene,
// each its own seed, 100 m apart in rows of eight, added until the mean reaches `objects`; ids
// kept apart per tile. Only the scene's extent grows, its density stays realistic.
LoadedSequence tiled_sequence(int objects) {
  constexpr std::size_t kFrames = 100;
  constexpr double kTilePitch = 100.0;
  sim::ScenarioOptions options;
  options.num_frames = kFrames;
  LoadedSequence out;
  out.name = "objects_" + std::to_string(objects);
  out.ground_truth.resize(kFrames);
  std::size_t gt = 0;
  for (int tile = 0; static_cast<double>(gt) < static_cast<double>(objects) * kFrames; ++tile) {
    const std::uint64_t seed = sim::mix_seed(20261217, static_cast<std::uint64_t>(tile));
    const sim::Scenario scenario = sim::generate_scenario(options, seed, "tile");
    for (std::size_t k = 0; k < kFrames; ++k)
      for (GroundTruthObject g : scenario.sequence.ground_truth[k]) {
        g.box.x += kTilePitch * (tile % 8), g.box.y += kTilePitch * (tile / 8);
        if (g.track_id >= 0) g.track_id += 10'000 * tile, ++gt;
        out.ground_truth[k].push_back(g);
      }
  }
  std::mt19937 rng(static_cast<unsigned>(objects));
  add_imperfect_tracks(out.ground_truth, out.tracks, rng, 100'000'000, 0.2);
  return out;
}

constexpr int kSceneObjects[] = {10, 100, 500, 2000};

const LoadedSequence& scene_of(int objects) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<LoadedSequence>> cache;
  const std::lock_guard lock(mutex);
  auto& slot = cache[objects];
  if (!slot) slot = std::make_unique<LoadedSequence>(tiled_sequence(objects));
  return *slot;
}

void BM_EvaluateScene(benchmark::State& state, int objects, const EvalSettings& settings) {
  const LoadedSequence& seq = scene_of(objects);
  std::size_t rows = 0;
  for (const auto& f : seq.ground_truth) rows += f.size();
  for (const auto& f : seq.tracks) rows += f.size();
  BM_EvaluateSequence(state, seq, settings);
  state.counters["rows"] = static_cast<double>(rows);
  // Rows per second: constant across N when the cost is linear in the objects.
  state.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(rows) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

// Reading one KITTI ground-truth file as `motbench eval` reads it (parsing, checks, objects by
// frame): val sequence 0019, 11,192 rows, 1.6 MB.
void BM_ReadTrackingFile(benchmark::State& state, const std::string& path) {
  const Protocol protocol = kitti_protocol();
  std::size_t rows = 0;
  for (auto _ : bench::measured(state)) {
    const PerFrame<GroundTruthObject> frames = read_ground_truth_file(path, protocol, 1059);
    rows = 0;
    for (const auto& f : frames) rows += f.size();
    benchmark::DoNotOptimize(rows);
  }
  state.counters["rows"] = static_cast<double>(rows);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rows));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(fs::file_size(path)));
}

EvalSettings with(const Protocol& p, SimilarityKind kind, double min_height) {
  EvalSettings s = default_settings(p);
  s.similarity.kind = kind;
  s.min_height = min_height;
  return s;
}

[[maybe_unused]] const bool registered = [] {
  if (fs::is_directory(std::string(MOTBENCH_SOURCE_DIR) + "/../shared/reference/eval/kitti-s1")) {
    for (SimilarityKind k : {SimilarityKind::ImageIou, SimilarityKind::Iou3d}) {
      const EvalSettings s = with(kitti_protocol(), k, 25);
      benchmark::RegisterBenchmark(
          ("BM_EvaluateSequence/kitti_0000_" + std::string(similarity_name(k))).c_str(),
          [s](benchmark::State& st) { BM_EvaluateSequence(st, kitti_sequence(), s); })
          ->Unit(benchmark::kMillisecond)
          ->Apply(bench::counted<2>);
    }
  }
  const std::string gt_0019 =
      std::string(MOTBENCH_SOURCE_DIR) + "/../shared/data/kitti/label_02/0019.txt";
  if (fs::is_regular_file(gt_0019))
    benchmark::RegisterBenchmark("BM_ReadTrackingFile/kitti_label_0019", [gt_0019](
                                                                             benchmark::State& st) {
      BM_ReadTrackingFile(st, gt_0019);
    })->Unit(benchmark::kMillisecond);
  for (SimilarityKind k : {SimilarityKind::CenterDistance, SimilarityKind::Iou3d}) {
    const EvalSettings s = with(vod_protocol(), k, -1);
    benchmark::RegisterBenchmark(
        ("BM_EvaluateSequence/synthetic_0000_" + std::string(similarity_name(k))).c_str(),
        [s](benchmark::State& st) { BM_EvaluateSequence(st, synthetic_sequence(), s); })
        ->Unit(benchmark::kMillisecond)
        ->Apply(bench::counted<2>);
  }
  // Not in the latency gate's subset: its filter names the kitti_ and synthetic_ cases.
  for (SimilarityKind k : {SimilarityKind::CenterDistance, SimilarityKind::Iou3d})
    for (int objects : kSceneObjects) {
      const EvalSettings s = with(vod_protocol(), k, -1);
      benchmark::RegisterBenchmark(
          ("BM_EvaluateSequence/objects_" + std::to_string(objects) + "_" +
           std::string(similarity_name(k)))
              .c_str(),
          [s, objects](benchmark::State& st) { BM_EvaluateScene(st, objects, s); })
          ->Unit(benchmark::kMillisecond);
    }
  return true;
}();

}  // namespace
}  // namespace motbench
