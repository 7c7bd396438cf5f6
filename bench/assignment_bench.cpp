// Assignment solvers on n x n cost matrices, n = 4 ... 1024, dense (every pair admissible,
// uniform random costs) and gated (about 5 admissible candidates per row). Gated rows and
// columns fall into spatial clusters of 8, as a gate on a real scene leaves them: each row
// draws 5 distinct columns of its own cluster, so the admissible graph has many small
// components. Costs are seeded, so every run solves the same problems.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "bench/counted_iterations.hpp"
#include "bench/measured_loop.hpp"
#include "core/assign/linear_assignment.hpp"
#include "trackers/association/greedy.hpp"
#include "trackers/association/hungarian.hpp"

namespace motbench {
namespace {

constexpr int kCluster = 8;
constexpr int kCandidatesPerRow = 5;

struct CostProblem {
  int n = 0;
  std::vector<AssignmentPair> pairs;  // admissible pairs, row-major
  std::vector<double> matrix;         // n x n, +infinity where not admissible
};

CostProblem make_problem(int n, bool gated) {
  std::mt19937_64 rng(0x5eed0000u + static_cast<unsigned>(n) * 2u + (gated ? 1u : 0u));
  std::uniform_real_distribution<double> cost(0.0, 1.0);
  CostProblem p;
  p.n = n;
  p.matrix.assign(static_cast<std::size_t>(n) * n, std::numeric_limits<double>::infinity());
  std::vector<int> cols;
  for (int r = 0; r < n; ++r) {
    cols.clear();
    if (gated) {
      const int first = r / kCluster * kCluster, last = std::min(n, first + kCluster);
      for (int c = first; c < last; ++c) cols.push_back(c);
      std::shuffle(cols.begin(), cols.end(), rng);
      cols.resize(std::min<std::size_t>(cols.size(), kCandidatesPerRow));
      std::sort(cols.begin(), cols.end());
    } else {
      cols.resize(n);
      std::iota(cols.begin(), cols.end(), 0);
    }
    for (int c : cols) {
      const double v = cost(rng);
      p.pairs.push_back({r, c, v});
      p.matrix[static_cast<std::size_t>(r) * n + c] = v;
    }
  }
  return p;
}

void set_counters(benchmark::State& state, const CostProblem& p) {
  state.SetItemsProcessed(state.iterations() * p.n);  // rows assigned
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(p.pairs.size()),
      benchmark::Counter::kIsRate);
}

// core/assign: the dense Jonker-Volgenant solver (gated = +infinity outside the gate).
void BM_LinearAssignment(benchmark::State& state, bool gated) {
  const CostProblem p = make_problem(static_cast<int>(state.range(0)), gated);
  AssignmentWorkspace ws;
  std::vector<int> row_to_col;
  for (auto _ : bench::measured(state)) {
    benchmark::DoNotOptimize(solve_linear_assignment(p.matrix, p.n, p.n, row_to_col, ws));
    benchmark::ClobberMemory();
  }
  set_counters(state, p);
}

// core/assign: the gated solver, one connected component of the admissible graph at a time.
void BM_GatedAssignment(benchmark::State& state, bool gated) {
  const CostProblem p = make_problem(static_cast<int>(state.range(0)), gated);
  AssignmentWorkspace ws;
  std::vector<int> row_to_col;
  for (auto _ : bench::measured(state)) {
    solve_gated_assignment(p.pairs, p.n, p.n, 1.0, row_to_col, ws);
    benchmark::DoNotOptimize(row_to_col.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, p);
}

// trackers/association: an Assigner as the pipeline calls it (pairs in, matches out).
template <class MakeAssigner>
void run_assigner(benchmark::State& state, bool gated, MakeAssigner make) {
  const CostProblem p = make_problem(static_cast<int>(state.range(0)), gated);
  std::vector<PairCost> pairs;
  for (const AssignmentPair& a : p.pairs) pairs.push_back({a.col, a.row, a.cost});
  const std::vector<const Track*> tracks(p.n, nullptr);  // assigners only count them
  const std::vector<Detection> detections(p.n);
  const AssociationProblem problem{tracks, detections, pairs, 1.0};
  auto assigner = make();
  std::vector<Match> matches;
  for (auto _ : bench::measured(state)) {
    assigner->assign(problem, matches);
    benchmark::DoNotOptimize(matches.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, p);
}

void BM_HungarianAssigner(benchmark::State& state, bool gated) {
  run_assigner(state, gated, [] { return std::make_unique<HungarianAssigner>(false); });
}
// AB3DMOT's rule: the full matrix of true costs, then the threshold.
void BM_HungarianAssignerAllPairs(benchmark::State& state, bool gated) {
  run_assigner(state, gated, [] { return std::make_unique<HungarianAssigner>(true); });
}
void BM_GreedyAssigner(benchmark::State& state, bool gated) {
  run_assigner(state, gated, [] { return std::make_unique<GreedyAssigner>(false); });
}
void BM_DetectionOrderGreedyAssigner(benchmark::State& state, bool gated) {
  run_assigner(state, gated, [] { return std::make_unique<GreedyAssigner>(true); });
}

// `counted`: the iterations of an instruction count (bench/counted_iterations.hpp). The
// Hungarian's are many so that the gate's self-test can add work to it in steps of 0.5 %.
#define MOTBENCH_ASSIGNMENT_BENCHMARK(fn, counted_iterations) \
  BENCHMARK_CAPTURE(fn, dense, false)                         \
      ->RangeMultiplier(4)                                    \
      ->Range(4, 1024)                                        \
      ->Unit(benchmark::kMicrosecond)                         \
      ->Apply(bench::counted<counted_iterations>);            \
  BENCHMARK_CAPTURE(fn, gated, true)                          \
      ->RangeMultiplier(4)                                    \
      ->Range(4, 1024)                                        \
      ->Unit(benchmark::kMicrosecond)                         \
      ->Apply(bench::counted<counted_iterations>)

MOTBENCH_ASSIGNMENT_BENCHMARK(BM_LinearAssignment, 20);
MOTBENCH_ASSIGNMENT_BENCHMARK(BM_GatedAssignment, 20);
MOTBENCH_ASSIGNMENT_BENCHMARK(BM_HungarianAssigner, 200);
MOTBENCH_ASSIGNMENT_BENCHMARK(BM_HungarianAssignerAllPairs, 20);
MOTBENCH_ASSIGNMENT_BENCHMARK(BM_GreedyAssigner, 20);
MOTBENCH_ASSIGNMENT_BENCHMARK(BM_DetectionOrderGreedyAssigner, 20);

}  // namespace
}  // namespace motbench
