// Per-pair cost of the probabilistic similarities (Mahalanobis, association log-likelihood)
// as the pipeline computes them: tracks of the ab3dmot-mh / ab3dmot-all car pipeline after a
// few predict/update cycles, detections near them, the per-track innovation inverse prepared
// once per frame (outside the timed loop), then one 7 x 7 quadratic form per pair.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"
#include "trackers/config/tracker_config.hpp"
#include "trackers/tracker_factory.hpp"

namespace motbench {
namespace {

constexpr int kTracks = 64;

Detection car_detection(double x, double y, double yaw) {
  Detection d;
  d.category = Category::Car;
  d.box = Box{x, y, 0.8, 4.2, 1.8, 1.6, yaw};
  d.score = 5;
  return d;
}

void BM_SimilarityPerPair(benchmark::State& state, const std::string& preset) {
  const TrackerConfig config = load_tracker_config(preset);
  const PipelineComponents pipeline = build_pipeline(config.class_node(Category::Car));
  const MotionModel& motion = *pipeline.prediction;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-40.0, 40.0), noise(-0.3, 0.3), yaw(-3.1, 3.1);
  std::vector<Track> tracks(kTracks);
  std::vector<Detection> detections;
  for (Track& t : tracks) {
    Detection d = car_detection(pos(rng), pos(rng), yaw(rng));
    motion.init(t, d);
    for (int k = 0; k < 3; ++k) {  // a few frames of history: a realistic, non-diagonal S
      motion.predict(t, 0.1);
      d.box.x += 1.0 + noise(rng), d.box.y += noise(rng);
      motion.update(t, d);
    }
    motion.predict(t, 0.1);
    d.box.x += 1.0 + noise(rng), d.box.y += noise(rng);
    detections.push_back(d);
  }
  std::vector<const Track*> ptrs;
  for (const Track& t : tracks) ptrs.push_back(&t);
  pipeline.similarity->prepare(ptrs, detections, motion);
  const Similarity& similarity = *pipeline.similarity;
  std::size_t i = 0;
  for (auto _ : bench::measured(state)) {
    const std::size_t pair = i++ & (kTracks * kTracks - 1);
    benchmark::DoNotOptimize(similarity.cost(pair / kTracks, pair % kTracks));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_SimilarityPerPair, mahalanobis, std::string("ab3dmot-mh"))
    ->Apply(bench::counted<4096>);
BENCHMARK_CAPTURE(BM_SimilarityPerPair, association_log_likelihood, std::string("ab3dmot-all"))
    ->Apply(bench::counted<4096>);

}  // namespace
}  // namespace motbench
