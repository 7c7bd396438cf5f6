// Evaluation of one sequence, all three classes, HOTA + CLEAR + Identity (+ Count), as the
// leaderboard and every study run it: on a real KITTI reference case (when ../shared is there)
// and on a synthetic sequence with a seeded imperfect tracker. Files are read outside the loop;
// reading them is its own benchmark (the larger part of a `motbench eval` run).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"
#include "core/datasets/dataset_catalogue.hpp"
#include "core/eval/evaluation.hpp"
#include "core/eval/tracking_file_evaluation.hpp"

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

// Synthetic sequence 0000 (200 frames); the tracker reports each object with 0.3 m jitter,
// misses 10 % of its frames and changes its id once in a while.
const LoadedSequence& synthetic_sequence() {
  static const LoadedSequence seq = [] {
    const Sequence s = open_dataset("synthetic", "")->load("0000", {});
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
        o.track_id = g.track_id + (u(rng) < 0.02 ? 1000 : 0);
        o.category = g.category;
        o.box = g.box;
        o.box.x += jitter(rng), o.box.y += jitter(rng);
        out.tracks[t].push_back(o);
      }
    return out;
  }();
  return seq;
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
  return true;
}();

}  // namespace
}  // namespace motbench
