// Evaluation of one sequence, all three classes, HOTA + CLEAR + Identity (+ Count), as the
// leaderboard and every study run it: on a real KITTI reference case (when ../shared is there)
// and on a synthetic sequence with a seeded imperfect tracker. Files are read outside the loop;
// reading them is its own benchmark (the larger part of a `motbench eval` run).
#include <benchmark/benchmark.h>

#include <algorithm>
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
#include "core/sim/scene_tiling.hpp"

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

// A tracker that reports each object with 0.3 m jitter, misses 10 % of its frames and changes
// its id once in a while (to id + switched_id_offset, above every ground-truth id).
LoadedSequence with_jittered_tracks(const Sequence& s, int switched_id_offset) {
  LoadedSequence out;
  out.name = s.name;
  out.ground_truth = s.ground_truth;
  out.tracks.resize(s.ground_truth.size());
  std::mt19937 rng(11);
  std::normal_distribution<double> jitter(0, 0.3);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t t = 0; t < s.ground_truth.size(); ++t)
    for (const GroundTruthObject& g : s.ground_truth[t]) {
      if (g.track_id < 0 || u(rng) < 0.1) continue;
      TrackedObject o;
      o.track_id = g.track_id + (u(rng) < 0.02 ? switched_id_offset : 0);
      o.category = g.category;
      o.box = g.box;
      o.box.x += jitter(rng), o.box.y += jitter(rng);
      out.tracks[t].push_back(o);
    }
  return out;
}

// Synthetic sequence 0000 (200 frames) with the jittered tracker.
const LoadedSequence& synthetic_sequence() {
  static const LoadedSequence seq =
      with_jittered_tracks(open_dataset("synthetic", "")->load("0000", {}), 1000);
  return seq;
}

// `objects` ground-truth objects a frame (mean over 100 frames): scenes of the synthetic
// scenario side by side, so the density stays that of one scene (`simulate --tiles`), with the
// jittered tracker. Built on first use.
const LoadedSequence& dense_sequence(int objects) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<LoadedSequence>> cache;
  const std::lock_guard lock(mutex);
  auto& slot = cache[objects];
  if (!slot) {
    sim::ScenarioOptions options;
    options.num_frames = 100;
    std::vector<Sequence> tiles;
    for (std::size_t rows = 0; rows < static_cast<std::size_t>(objects) * options.num_frames;) {
      tiles.push_back(
          sim::generate_scenario(options, sim::mix_seed(20261222, tiles.size()), "dense").sequence);
      for (const auto& f : tiles.back().ground_truth) rows += f.size();
    }
    const Sequence scene = sim::tile_side_by_side(std::move(tiles), 200);
    int ids = 0;
    for (const auto& f : scene.ground_truth)
      for (const GroundTruthObject& g : f) ids = std::max(ids, g.track_id + 1);
    slot = std::make_unique<LoadedSequence>(with_jittered_tracks(scene, ids));
  }
  return *slot;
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
  // Cost per object as scenes grow at one density (issue "dense scenes"): centre distance.
  for (int objects : {10, 100, 500, 2000}) {
    const EvalSettings s = with(vod_protocol(), SimilarityKind::CenterDistance, -1);
    benchmark::RegisterBenchmark(
        ("BM_EvaluateSequence/dense_" + std::to_string(objects) + "_center-dist").c_str(),
        [s, objects](benchmark::State& st) { BM_EvaluateSequence(st, dense_sequence(objects), s); })
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace motbench
