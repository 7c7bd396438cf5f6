// The tasks of a study of several classes and the evaluations a task plans.
#include "optim/tuning.hpp"

#include <gtest/gtest.h>

#include <atomic>

#include "optim/synthetic_objective.hpp"

namespace motbench {
namespace {

TuningTask synthetic_task(std::size_t budget, bool baseline, std::size_t folds) {
  TuningTask t;
  t.preset = "synthetic";
  t.cls = "car";
  t.config = test::synthetic_config();
  t.space = test::synthetic_space();
  t.train = {"s1", "s2", "s3", "s4"};
  if (folds < 2) t.holdout = {"s5"};
  t.folds = folds;
  t.settings.algorithm = "SOBOL";
  t.settings.max_evaluations = budget;
  t.baseline = baseline;
  return t;
}

// The objective of the car's parameters, counting its calls.
Objective counting_objective(std::atomic<std::size_t>& calls) {
  return [&calls](const nlohmann::json& config, const std::vector<std::string>&) {
    ++calls;
    const auto& car = config.at("classes").at("car");
    return test::synthetic_scores(car.at("a").get<double>(), car.at("b").get<double>(),
                                  car.at("n").get<double>());
  };
}

TEST(ClassTasks, EachClassGetsItsOwnJournalInTheFolder) {
  TuningTask common = synthetic_task(10, true, 0);
  common.cls = "";
  const auto tasks = class_tasks(common, {Category::Car, Category::Cyclist}, "out/study");
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0].cls, "car");
  EXPECT_EQ(tasks[0].journal_path, "out/study/journal-car.jsonl");
  EXPECT_EQ(tasks[1].cls, "cyclist");
  EXPECT_EQ(tasks[1].journal_path, "out/study/journal-cyclist.jsonl");
  EXPECT_EQ(tasks[1].settings.max_evaluations, 10u);
  EXPECT_EQ(tasks[1].train, common.train);
}

TEST(PlannedEvaluations, CountsStudyBaselineSplitsAndFolds) {
  // 10 + 10 (baseline) + 4; without the baseline 10 + 4; two folds add 2 * (10 + 3).
  EXPECT_EQ(planned_evaluations(synthetic_task(10, true, 0)), 24u);
  EXPECT_EQ(planned_evaluations(synthetic_task(10, false, 0)), 14u);
  EXPECT_EQ(planned_evaluations(synthetic_task(10, false, 2)), 40u);
}

TEST(PlannedEvaluations, IsNeverExceededByTheJob) {
  for (const auto& task : {synthetic_task(12, true, 0), synthetic_task(12, false, 2)}) {
    std::atomic<std::size_t> calls{0};
    (void)run_tuning(task, counting_objective(calls));
    EXPECT_GT(calls.load(), task.settings.max_evaluations);
    EXPECT_LE(calls.load(), planned_evaluations(task)) << "folds " << task.folds;
  }
}

}  // namespace
}  // namespace motbench
