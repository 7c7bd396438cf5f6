#include "optim/study.hpp"

#include <algorithm>
#include <exception>
#include <map>
#include <nlopt.hpp>
#include <random>
#include <set>

#include "core/io/input_error.hpp"
#include "optim/search_algorithm.hpp"
#include "optim/side_by_side.hpp"
#include "optim/sobol_sequence.hpp"

namespace motbench {

namespace {

// Thrown inside one run when it must end: its share of the budget is spent, or all of it.
struct RunEnds {};

// Safety cap on optimiser calls per distinct point, for algorithms that keep asking for
// cached points on a plateau.
constexpr std::size_t kCallsPerEvaluation = 50;
// Extra runs (after the configured restarts) that find no new point before the study stops.
constexpr int kFruitlessRunsBeforeStop = 3;

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1p-53;
}

class StudyRun {
 public:
  StudyRun(const ParameterSpace& space, const StudySettings& settings, const std::string& stage,
           EvaluationCache& cache, const PointEvaluator& evaluate)
      : space_(space), settings_(settings), stage_(stage), cache_(cache), evaluate_(evaluate) {}

  // The objective at a point of the unit cube; throws RunEnds when the run must stop.
  double ask(const std::vector<double>& unit) {
    ++result_.calls;
    if (result_.calls > call_cap()) throw RunEnds{};
    std::vector<double> values = space_.from_unit(unit);
    if (auto it = asked_.find(values); it != asked_.end())
      return result_.evaluations[it->second].objective;
    if (budget_spent() || asked_.size() >= allotment_) throw RunEnds{};
    const auto r = cache_.get(stage_, values, [&] { return evaluate_(values); });
    StudyEvaluation e{values, r.scores, r.scores.get(settings_.metric), r.seconds,
                      result_.runs - 1};
    asked_.emplace(std::move(values), result_.evaluations.size());
    result_.evaluation_seconds += e.seconds;
    if (result_.evaluations.empty() || e.objective > result_.best_evaluation().objective)
      result_.best = result_.evaluations.size();
    result_.evaluations.push_back(std::move(e));
    return result_.evaluations.back().objective;
  }

  // Evaluates `points` (parameter values) ahead of asking for them: side by side on the ranks
  // of a job.
  void prefetch(const std::vector<std::vector<double>>& points) {
    evaluate_side_by_side(points.size(), cache_, [&](std::size_t j, EvaluationCache& copy) {
      copy.get(stage_, points[j], [&] { return evaluate_(points[j]); });
    });
  }

  bool budget_spent() const {
    return asked_.size() >= settings_.max_evaluations ||
           (settings_.max_seconds > 0 && result_.evaluation_seconds >= settings_.max_seconds);
  }
  std::size_t call_cap() const { return kCallsPerEvaluation * settings_.max_evaluations + 1000; }
  bool calls_exhausted() const { return result_.calls >= call_cap(); }
  std::size_t distinct() const { return asked_.size(); }
  void begin_run(std::size_t allotment) {
    allotment_ = allotment;
    ++result_.runs;
  }
  StudyResult finish() {
    result_.stop_reason =
        asked_.size() >= settings_.max_evaluations ? "evaluations"
        : settings_.max_seconds > 0 && result_.evaluation_seconds >= settings_.max_seconds
            ? "time"
            : "converged";
    return std::move(result_);
  }

 private:
  const ParameterSpace& space_;
  const StudySettings& settings_;
  const std::string& stage_;
  EvaluationCache& cache_;
  const PointEvaluator& evaluate_;
  std::map<std::vector<double>, std::size_t> asked_;
  std::size_t allotment_ = 0;
  StudyResult result_;
};

// The NLopt callback: forwards to StudyRun and turns its stop, or any error, into NLopt's
// forced stop (an exception must not cross NLopt's C code); the error is rethrown later.
struct CallbackData {
  StudyRun* run;
  std::exception_ptr error;
};

double nlopt_objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto* d = static_cast<CallbackData*>(data);
  try {
    return d->run->ask(x);
  } catch (const RunEnds&) {
  } catch (...) {
    d->error = std::current_exception();
  }
  throw nlopt::forced_stop();
}

nlopt::opt make_optimiser(const SearchAlgorithm& algo, const SearchAlgorithm& local,
                          const ParameterSpace& space, std::size_t call_cap) {
  const unsigned n = static_cast<unsigned>(space.size());
  nlopt::opt opt(algo.nlopt_id, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(static_cast<int>(call_cap));
  if (algo.local) {
    // A quarter of each range, and at least one integer bin, so the first steps leave a plateau.
    std::vector<double> step(n);
    for (unsigned i = 0; i < n; ++i) {
      const auto& p = space.parameters()[i];
      const double bin = p.type == ParameterType::Integer ? 1.0 / (p.upper - p.lower + 1) : 0.0;
      step[i] = std::min(0.5, std::max(0.25, bin));
    }
    opt.set_initial_step(step);
    opt.set_xtol_abs(1e-4);
  }
  if (algo.needs_local) {
    nlopt::opt inner(local.nlopt_id, n);
    inner.set_xtol_abs(1e-3);
    inner.set_ftol_abs(1e-9);
    opt.set_local_optimizer(inner);
  }
  return opt;
}

void check_algorithm(const SearchAlgorithm& algo, const SearchAlgorithm& local,
                     const ParameterSpace& space) {
  if (space.size() == 0)
    throw InputError(space.source(), "/parameters", "parameters",
                     "no parameter of the space applies to this class");
  if (algo.min_two_dimensions && space.size() < 2)
    throw InputError("", "", "algorithm", algo.name + " needs at least 2 parameters");
  if (algo.kind == SearchAlgorithm::Kind::Sobol && space.size() > SobolSequence::kMaxDimensions)
    throw InputError("", "", "algorithm", "SOBOL supports at most 31 parameters");
  if (algo.needs_local && !local.local)
    throw InputError("", "", "local_algorithm",
                     local.name + " is not a local algorithm (use an LN_ algorithm)");
}

void run_nlopt(const SearchAlgorithm& algo, const SearchAlgorithm& local,
               const ParameterSpace& space, std::span<const double> start,
               const StudySettings& settings, StudyRun& run) {
  std::mt19937_64 rng(settings.seed);
  // DIRECT-L ignores the start point and the seed: a second run would repeat the first.
  const bool repeats_itself = !algo.local && !algo.stochastic;
  const std::size_t budget = settings.max_evaluations;
  const std::size_t restarts = repeats_itself ? 1 : std::max<std::size_t>(1, settings.restarts);
  int fruitless = 0;
  for (std::size_t r = 0; !run.budget_spent(); ++r) {
    run.begin_run(r < restarts ? budget * (r + 1) / restarts : budget);
    std::vector<double> x(space.size());
    for (double& u : x) u = uniform01(rng);  // drawn every run, so run r is the same always
    if (r == 0) x = space.to_unit(start);
    nlopt::opt opt = make_optimiser(algo, local, space, run.call_cap());
    nlopt::srand(settings.seed * 1000003u + r);
    CallbackData data{&run, nullptr};
    opt.set_max_objective(nlopt_objective, &data);
    const std::size_t before = run.distinct();
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    }
    if (data.error) std::rethrow_exception(data.error);
    if (run.calls_exhausted()) break;
    if (repeats_itself) break;
    if (r + 1 >= restarts) fruitless = run.distinct() == before ? fruitless + 1 : 0;
    if (fruitless >= kFruitlessRunsBeforeStop) break;
  }
}

// The unit-cube points of a SOBOL or RANDOM study, in the order it asks for them.
class SamplePoints {
 public:
  SamplePoints(const SearchAlgorithm& algo, std::size_t dimensions, std::uint64_t seed)
      : sobol_(algo.kind == SearchAlgorithm::Kind::Sobol),
        rng_(seed),
        sequence_(std::min(dimensions, SobolSequence::kMaxDimensions), seed),
        x_(dimensions) {}

  const std::vector<double>& next() {
    if (sobol_)
      x_ = sequence_.next();
    else
      for (double& u : x_) u = uniform01(rng_);
    return x_;
  }

 private:
  bool sobol_;
  std::mt19937_64 rng_;
  SobolSequence sequence_;
  std::vector<double> x_;
};

// The distinct points (parameter values) a sampling study evaluates, in order: its budget of
// evaluations or of calls ends it, never a score, so they are known before any evaluation. A
// time budget ends it at a point only the times decide: then nothing is planned.
std::vector<std::vector<double>> planned_points(const SearchAlgorithm& algo,
                                                const ParameterSpace& space,
                                                const StudySettings& settings,
                                                std::size_t call_cap) {
  std::vector<std::vector<double>> out;
  if (settings.max_seconds > 0) return out;
  SamplePoints points(algo, space.size(), settings.seed);
  std::set<std::vector<double>> seen;
  for (std::size_t call = 1; call <= call_cap && out.size() < settings.max_evaluations; ++call) {
    std::vector<double> values = space.from_unit(points.next());
    if (seen.insert(values).second) out.push_back(std::move(values));
  }
  return out;
}

void run_sampling(const SearchAlgorithm& algo, const ParameterSpace& space,
                  const StudySettings& settings, StudyRun& run) {
  run.prefetch(planned_points(algo, space, settings, run.call_cap()));
  run.begin_run(settings.max_evaluations);
  SamplePoints points(algo, space.size(), settings.seed);
  try {
    while (true) run.ask(points.next());
  } catch (const RunEnds&) {
  }
}

}  // namespace

std::size_t StudyResult::failures() const {
  return static_cast<std::size_t>(
      std::count_if(evaluations.begin(), evaluations.end(),
                    [](const StudyEvaluation& e) { return e.scores.failed(); }));
}

StudyResult run_study(const ParameterSpace& space, std::span<const double> start,
                      const StudySettings& settings, const std::string& stage,
                      EvaluationCache& cache, const PointEvaluator& evaluate) {
  const auto algo = parse_search_algorithm(settings.algorithm, "algorithm");
  const auto local = parse_search_algorithm(settings.local_algorithm, "local_algorithm");
  check_algorithm(algo, local, space);
  StudyRun run(space, settings, stage, cache, evaluate);
  if (algo.kind == SearchAlgorithm::Kind::Nlopt)
    run_nlopt(algo, local, space, start, settings, run);
  else
    run_sampling(algo, space, settings, run);
  return run.finish();
}

}  // namespace motbench
