// Study: every algorithm gets close to the known optimum of a synthetic objective; integer
// plateaus and repeated points cost nothing; budgets hold; seeds make runs repeatable; a study
// killed mid-way and resumed from its journal ends exactly as an uninterrupted one.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/io/input_error.hpp"
#include "core/io/text_table.hpp"
#include "optim/search_algorithm.hpp"
#include "optim/study.hpp"
#include "support/temp_folder.hpp"
#include "synthetic_objective.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

const std::vector<double> kStart{0.9, 0.02, 7};  // the car defaults of the synthetic config

StudySettings settings_for(const std::string& algorithm, std::size_t budget) {
  StudySettings s;
  s.algorithm = algorithm;
  s.max_evaluations = budget;
  s.restarts = 2;
  s.seed = 7;
  return s;
}

struct Counted {
  int calls = 0;
  PointEvaluator evaluator() {
    return [this](std::span<const double> v) {
      ++calls;
      return test::synthetic_scores(v);
    };
  }
};

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

// The evolution strategies and random search converge slower: 400 evaluations bring them within
// 0.03 of the optimum; the others come within 0.01 with the right integer.
double tolerance(const std::string& algorithm) {
  return algorithm == "GN_ISRES" || algorithm == "GN_ESCH" || algorithm == "RANDOM" ? 0.03 : 0.01;
}

TEST_P(EveryAlgorithm, GetsCloseToTheKnownOptimum) {
  const auto space = test::synthetic_space().for_class("car");
  EvaluationCache cache;
  Counted f;
  const auto r =
      run_study(space, kStart, settings_for(GetParam(), 400), "train", cache, f.evaluator());
  const auto& best = r.best_evaluation();
  // From HOTA -0.16 at the defaults to near the optimum, 1.0.
  EXPECT_GT(best.objective, 1 - tolerance(GetParam()))
      << "a=" << best.values[0] << " b=" << best.values[1] << " n=" << best.values[2];
  EXPECT_NEAR(best.values[2], test::kBestN, tolerance(GetParam()) > 0.01 ? 1 : 0);
  EXPECT_EQ(r.evaluations.size(), 400u);
  EXPECT_EQ(f.calls, 400);  // each point evaluated once
  EXPECT_EQ(best.objective, test::synthetic_value(best.values[0], best.values[1], best.values[2]));
}

INSTANTIATE_TEST_SUITE_P(Study, EveryAlgorithm, ::testing::ValuesIn(search_algorithm_names()));

TEST(Study, IntegerPlateausCostNothing) {
  // Two integer parameters: 4 x 3 = 12 distinct points however long the optimiser searches.
  const auto space = ParameterSpace::parse(nlohmann::json::parse(R"({"parameters": [
      {"path": "/i", "type": "integer", "bounds": [1, 4]},
      {"path": "/j", "type": "integer", "bounds": [0, 2]}]})"),
                                           "s");
  for (const std::string algo : {"GN_DIRECT_L", "LN_NELDERMEAD", "RANDOM", "GN_CRS2_LM"}) {
    EvaluationCache cache;
    int calls = 0;
    const auto r = run_study(space, std::vector<double>{1, 0}, settings_for(algo, 100), "train",
                             cache, [&](std::span<const double> v) {
                               ++calls;
                               const double h =
                                   1 - 0.1 * std::abs(v[0] - 3) - 0.2 * std::abs(v[1] - 1);
                               return Scores{{h, h, h, h, h}, {}};
                             });
    EXPECT_LE(calls, 12) << algo;
    EXPECT_EQ(calls, static_cast<int>(r.evaluations.size())) << algo;
    EXPECT_GT(r.calls, r.evaluations.size()) << algo;  // the repeats were served from the cache
    for (const auto& e : r.evaluations) {
      EXPECT_EQ(e.values[0], std::round(e.values[0]));
      EXPECT_EQ(e.values[1], std::round(e.values[1]));
    }
    if (algo == "RANDOM") {
      EXPECT_EQ(calls, 12);
      EXPECT_EQ(r.best_evaluation().values, (std::vector<double>{3, 1}));
    }
  }
}

TEST(Study, SpendsExactlyTheEvaluationBudget) {
  const auto space = test::synthetic_space().for_class("car");
  for (const std::string algo : {"GN_DIRECT_L", "SOBOL", "GN_ISRES", "LN_SBPLX"}) {
    EvaluationCache cache;
    Counted f;
    const auto r = run_study(space, kStart, settings_for(algo, 37), "train", cache, f.evaluator());
    EXPECT_EQ(r.evaluations.size(), 37u) << algo;
    EXPECT_EQ(r.stop_reason, "evaluations") << algo;
    EXPECT_EQ(cache.fresh_evaluations(), 37u);
  }
}

TEST(Study, StopsOnTheTimeBudget) {
  const auto space = test::synthetic_space().for_class("car");
  auto s = settings_for("SOBOL", 1000);
  s.max_seconds = 0.05;
  EvaluationCache cache;
  const auto r = run_study(space, kStart, s, "train", cache, [](std::span<const double> v) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return test::synthetic_scores(v);
  });
  EXPECT_EQ(r.stop_reason, "time");
  EXPECT_GE(r.evaluation_seconds, 0.05);
  EXPECT_GE(r.evaluations.size(), 2u);
  EXPECT_LE(r.evaluations.size(), 10u);  // 5 ms each: 10 reach 50 ms
}

TEST(Study, MaximisesTheChosenMetric) {
  // AssA of the synthetic scores is 1 - a: its maximum is at a = 0, not at the HOTA optimum.
  const auto space = test::synthetic_space().for_class("car");
  auto s = settings_for("GN_DIRECT_L", 100);
  s.metric = Metric::AssA;
  EvaluationCache cache;
  Counted f;
  const auto r = run_study(space, kStart, s, "train", cache, f.evaluator());
  EXPECT_LT(r.best_evaluation().values[0], 0.02);
  EXPECT_EQ(r.best_evaluation().objective, r.best_evaluation().scores.get(Metric::AssA));
}

TEST(Study, SameSeedSameStudyOtherSeedOtherStudy) {
  const auto space = test::synthetic_space().for_class("car");
  auto run = [&](const std::string& algo, std::uint64_t seed) {
    auto s = settings_for(algo, 60);
    s.seed = seed;
    EvaluationCache cache;
    Counted f;
    std::vector<std::vector<double>> points;
    for (const auto& e : run_study(space, kStart, s, "train", cache, f.evaluator()).evaluations)
      points.push_back(e.values);
    return points;
  };
  for (const std::string algo :
       {"GN_CRS2_LM", "GN_ESCH", "GN_ISRES", "GN_MLSL_LDS", "RANDOM", "SOBOL", "LN_NELDERMEAD"}) {
    EXPECT_EQ(run(algo, 3), run(algo, 3)) << algo;
    EXPECT_NE(run(algo, 3), run(algo, 4)) << algo;
  }
}

TEST(Study, RejectsAlgorithmsThatCannotRun) {
  const auto one = ParameterSpace::parse(
      nlohmann::json::parse(
          R"({"parameters": [{"path": "/x", "type": "real", "bounds": [0, 1]}]})"),
      "s");
  EvaluationCache cache;
  const PointEvaluator f = [](std::span<const double>) { return Scores{}; };
  const std::vector<double> x0{0.5};
  EXPECT_THROW(run_study(one, x0, settings_for("LN_BOBYQA", 10), "t", cache, f), InputError);
  EXPECT_THROW(run_study(one, x0, settings_for("LN_PRAXIS", 10), "t", cache, f), InputError);
  auto s = settings_for("GN_MLSL_LDS", 10);
  s.local_algorithm = "GN_DIRECT_L";
  EXPECT_THROW(run_study(one, x0, s, "t", cache, f), InputError);
}

// A simulated kill: the objective fails after `limit` fresh evaluations, as if the process died.
struct Killed {};

class ResumeEveryAlgorithm : public ::testing::TestWithParam<std::string> {
 protected:
  // Runs the study with a journal at `path`; throws Killed after `limit` fresh evaluations.
  StudyResult run(const std::string& path, bool resume, int limit, int* fresh) {
    const nlohmann::json identity = {{"test", "resume"}};
    Journal journal = resume ? Journal::resume(path, identity) : Journal::create(path, identity);
    EvaluationCache cache(&journal);
    return run_study(space_, kStart, settings_for(GetParam(), 30), "train", cache,
                     [&](std::span<const double> v) {
                       if (*fresh == limit) throw Killed{};
                       ++*fresh;
                       return test::synthetic_scores(v);
                     });
  }

  const ParameterSpace space_ = test::synthetic_space().for_class("car");
  const test::TempFolder dir_{"resume"};
};

void expect_same(const StudyResult& a, const StudyResult& b) {
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i) {
    EXPECT_EQ(a.evaluations[i].values, b.evaluations[i].values) << i;
    EXPECT_EQ(a.evaluations[i].scores, b.evaluations[i].scores) << i;
  }
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.calls, b.calls);
  EXPECT_EQ(a.stop_reason, b.stop_reason);
}

TEST_P(ResumeEveryAlgorithm, ContinuesFromTheJournalWithIdenticalResults) {
  int fresh = 0;
  const std::string whole = (dir_ / "whole.jsonl").string();
  const StudyResult uninterrupted = run(whole, false, -1, &fresh);
  const int total = fresh;
  ASSERT_GT(total, 12);

  // Killed after 12 evaluations, then resumed: only the remaining points are evaluated.
  const std::string cut = (dir_ / "cut.jsonl").string();
  fresh = 0;
  EXPECT_THROW(run(cut, false, 12, &fresh), Killed);
  fresh = 0;
  const StudyResult resumed = run(cut, true, -1, &fresh);
  EXPECT_EQ(fresh, total - 12);
  expect_same(uninterrupted, resumed);

  // Killed again, this time while the last journal line was being written.
  const std::string torn = (dir_ / "torn.jsonl").string();
  fresh = 0;
  EXPECT_THROW(run(torn, false, 12, &fresh), Killed);
  fs::resize_file(torn, fs::file_size(torn) - 20);
  fresh = 0;
  const StudyResult repaired = run(torn, true, -1, &fresh);
  EXPECT_EQ(fresh, total - 11);  // the torn evaluation is made again, nothing else
  expect_same(uninterrupted, repaired);

  // Resuming a finished study evaluates nothing.
  fresh = 0;
  expect_same(uninterrupted, run(whole, true, -1, &fresh));
  EXPECT_EQ(fresh, 0);
}

INSTANTIATE_TEST_SUITE_P(Study, ResumeEveryAlgorithm,
                         ::testing::ValuesIn(search_algorithm_names()));

}  // namespace
}  // namespace motbench
