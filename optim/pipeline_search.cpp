#include "optim/pipeline_search.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "optim/side_by_side.hpp"

namespace motbench {

namespace {

// Rungs until at most `finalists` candidates are left, each keeping ceil(n / eta).
std::vector<std::size_t> rung_sizes(std::size_t candidates, const PipelineSearchSettings& s) {
  std::vector<std::size_t> sizes{candidates};
  while (sizes.back() > std::max<std::size_t>(1, s.finalists))
    sizes.push_back((sizes.back() + s.eta - 1) / s.eta);
  return sizes;
}

// eta 1 would keep every candidate forever (and 0 divide by zero).
void check_settings(const PipelineSearchSettings& s) {
  if (s.eta < 2) throw std::invalid_argument("successive halving needs eta >= 2");
}

// Raises the candidate's budget to `budget` evaluations: its defaults first, then a study of
// its space (deterministic, so the evaluations of a smaller budget are found in the cache).
void advance(const PipelineCandidate& c, CandidateRecord& r, std::size_t budget,
             const PipelineSearchSettings& settings, const std::string& stage,
             EvaluationCache& cache, const ConfigEvaluator& evaluate) {
  const std::string key = stage + "/" + c.name;
  const Metric metric = settings.study.metric;
  const Scores own = cache.get(key, std::nullopt, [&] { return evaluate(c.config); }).scores;
  r.defaults = c.space.size() ? c.space.read(c.config) : std::vector<double>{};
  r.scores = own;
  r.objective = own.get(metric);
  r.best_is_default = true;
  r.values = r.defaults;
  r.config = c.config;
  r.evaluations = 1;
  if (budget <= 1 || c.space.size() == 0) return;
  StudySettings s = settings.study;
  s.max_evaluations = budget - 1;
  const StudyResult study =
      run_study(c.space, r.defaults, s, key, cache,
                [&](std::span<const double> v) { return evaluate(c.space.apply(c.config, v)); });
  r.evaluations += study.evaluations.size();
  const StudyEvaluation& best = study.best_evaluation();
  if (best.objective > r.objective) {
    r.scores = best.scores;
    r.objective = best.objective;
    r.best_is_default = false;
    r.values = best.values;
    r.config = c.space.apply(c.config, best.values);
  }
}

}  // namespace

std::size_t planned_evaluations(std::size_t candidates, const PipelineSearchSettings& settings) {
  const auto sizes = rung_sizes(candidates, settings);
  const auto budgets = rung_budgets(candidates, settings);
  std::size_t total = 0, previous = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    total += sizes[k] * (budgets[k] - previous);
    previous = budgets[k];
  }
  return total;
}

std::vector<std::size_t> rung_budgets(std::size_t candidates,
                                      const PipelineSearchSettings& settings) {
  check_settings(settings);
  if (candidates == 0) return {};
  // Hyperband's bracket: every rung spends about the same share of the budget. Rung 0 gives
  // each candidate at least its own configuration; rung k adds budget / (rungs n_k) each.
  const auto sizes = rung_sizes(candidates, settings);
  const double share = static_cast<double>(settings.max_evaluations) / sizes.size();
  std::vector<std::size_t> budgets;
  std::size_t cumulative = 0;
  for (std::size_t n : sizes) {
    const auto added = static_cast<std::size_t>(share / static_cast<double>(n));
    cumulative += std::max<std::size_t>(1, added);
    budgets.push_back(cumulative);
  }
  return budgets;
}

PipelineSearchResult run_pipeline_search(const std::vector<PipelineCandidate>& candidates,
                                         const PipelineSearchSettings& settings,
                                         const std::string& stage, EvaluationCache& cache,
                                         const ConfigEvaluator& evaluate) {
  check_settings(settings);
  PipelineSearchResult out;
  out.records.resize(candidates.size());
  if (candidates.empty()) return out;
  const auto sizes = rung_sizes(candidates.size(), settings);
  const auto budgets = rung_budgets(candidates.size(), settings);
  std::vector<std::size_t> alive(candidates.size());
  std::iota(alive.begin(), alive.end(), 0);
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const std::size_t budget = budgets[k];
    out.rungs.push_back({budget, alive.size()});
    // The rung's candidates are independent studies: side by side on the ranks of a job, or
    // on the threads of one process.
    evaluate_side_by_side(
        alive.size(), cache, settings.threads, [&](std::size_t j, EvaluationCache& copy) {
          CandidateRecord scratch;
          advance(candidates[alive[j]], scratch, budget, settings, stage, copy, evaluate);
        });
    for (std::size_t i : alive) {
      advance(candidates[i], out.records[i], budget, settings, stage, cache, evaluate);
      out.records[i].rung = k;
    }
    // Best first; equal scores keep the candidates' order (presets come first).
    std::stable_sort(alive.begin(), alive.end(), [&](std::size_t a, std::size_t b) {
      return out.records[a].objective > out.records[b].objective;
    });
    if (k + 1 < sizes.size()) alive.resize(sizes[k + 1]);
  }
  out.finalists = alive;
  for (const auto& r : out.records) out.evaluations += r.evaluations;
  return out;
}

}  // namespace motbench
