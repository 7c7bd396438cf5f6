// The gate fails when a benchmark needs more than the tolerance more instructions per
// iteration than the baseline of its toolchain; times are shown beside and never fail it.
#include <gtest/gtest.h>

#include "results/latency_report.hpp"

namespace motbench {
namespace {

const InstructionCounts kBaseline = {{"BM_A", {100, 1000.0}},
                                     {"BM_B", {32, 200.0}},
                                     {"BM_Calibration", {1000, 50.0}},
                                     {"BM_Gone", {10, 7.0}}};

TEST(LatencyReport, MoreThanTheToleranceFailsAndTheSlowestComesFirst) {
  // A +3.5 % (fails at 3 %), B exactly +3 % (passes: the tolerance is inclusive), calibration
  // 10 % faster, Gone not measured, New without a baseline.
  const InstructionCounts now = {{"BM_A", {100, 1035.0}},
                                 {"BM_B", {32, 206.0}},
                                 {"BM_Calibration", {1000, 45.0}},
                                 {"BM_New", {5, 1.0}}};
  const LatencyReport r = compare_latency(kBaseline, now, {}, {}, 0.03);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.failing(), std::vector<std::string>{"BM_A"});
  ASSERT_EQ(r.rows.size(), 5u);
  EXPECT_EQ(r.rows[0].name, "BM_A");
  EXPECT_NEAR(r.rows[0].instruction_ratio, 1.035, 1e-12);
  EXPECT_EQ(r.rows[0].status, "SLOWER");
  EXPECT_EQ(r.rows[1].name, "BM_B");
  EXPECT_NEAR(r.rows[1].instruction_ratio, 1.03, 1e-12);
  EXPECT_EQ(r.rows[1].status, "ok");
  EXPECT_EQ(r.rows[2].name, "BM_Calibration");
  EXPECT_NEAR(r.rows[2].instruction_ratio, 0.9, 1e-12);
  EXPECT_EQ(r.rows[3].name, "BM_Gone");  // rows without a ratio last, by name
  EXPECT_EQ(r.rows[3].status, "missing");
  EXPECT_EQ(r.rows[4].name, "BM_New");
  EXPECT_EQ(r.rows[4].status, "new");
  // A looser tolerance passes the same run.
  EXPECT_TRUE(compare_latency(kBaseline, now, {}, {}, 0.04).passed());
}

TEST(LatencyReport, OtherIterationsCannotBeComparedAndFail) {
  // Per-iteration counts of a tracker step average over other frames with other iterations.
  const InstructionCounts now = {{"BM_A", {50, 1000.0}}};
  const LatencyReport r = compare_latency(kBaseline, now, {}, {}, 0.03);
  ASSERT_EQ(r.failing(), std::vector<std::string>{"BM_A"});
  EXPECT_EQ(r.rows[0].status, "iterations 50 != 100");
}

TEST(LatencyReport, TimesAreRatiosToTheCalibrationAndNeverFail) {
  // Baseline: calibration 10 ns, A 100 ns (ratio 10). Now: calibration 20 ns (a slower
  // machine), A 600 ns (ratio 30): a time factor of 3, and the gate still passes.
  const Timings time_baseline = {{"BM_Calibration", 10.0}, {"BM_A", 100.0}};
  const Timings times = {{"BM_Calibration", 20.0}, {"BM_A", 600.0}, {"BM_B", 1.0}};
  const LatencyReport r = compare_latency(kBaseline, kBaseline, time_baseline, times, 0.03);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.calibration_ns, 20.0);
  std::map<std::string, double> factor;
  for (const LatencyRow& row : r.rows) factor[row.name] = row.time_factor;
  EXPECT_NEAR(factor.at("BM_A"), 3.0, 1e-12);
  EXPECT_EQ(factor.at("BM_B"), 0.0);  // no baseline time
  EXPECT_NEAR(factor.at("BM_Calibration"), 1.0, 1e-12);
}

TEST(LatencyReport, TheSelfTestIsCaughtOnlyWhenTheGateNamesExactlyItsBenchmarks) {
  const InstructionCounts now = kBaseline;
  // +5 % on A: caught, A named.
  const SelfTestResult caught = check_self_test(kBaseline, now, {{"BM_A", {100, 1050.0}}}, 0.03);
  EXPECT_TRUE(caught.caught);
  EXPECT_EQ(caught.failing, std::vector<std::string>{"BM_A"});
  ASSERT_EQ(caught.rows.size(), 1u);
  EXPECT_NEAR(caught.rows[0].instruction_ratio, 1.05, 1e-12);
  // +2 % on A: not caught.
  EXPECT_FALSE(check_self_test(kBaseline, now, {{"BM_A", {100, 1020.0}}}, 0.03).caught);
  // B fails already (a real regression): the self-test still names A on top of it.
  InstructionCounts slower_b = now;
  slower_b["BM_B"] = {32, 300.0};
  const SelfTestResult both = check_self_test(kBaseline, slower_b, {{"BM_A", {100, 1050.0}}}, 0.03);
  EXPECT_TRUE(both.caught);
  EXPECT_EQ(both.failing, (std::vector<std::string>{"BM_B", "BM_A"}));
  // Extra work on two benchmarks, one of them too little to be caught: not caught.
  EXPECT_FALSE(
      check_self_test(kBaseline, now, {{"BM_A", {100, 1050.0}}, {"BM_B", {32, 202.0}}}, 0.03)
          .caught);
  EXPECT_FALSE(check_self_test(kBaseline, now, {}, 0.03).caught);
}

TEST(LatencyReport, BaselinesArePerToolchain) {
  const Toolchain gcc12 = {{"compiler", "GNU 12.2.0"}, {"glibc", "2.36"}};
  const Toolchain gcc13 = {{"compiler", "GNU 13.2.0"}, {"glibc", "2.36"}, {"eigen", "3.4.0"}};
  LatencyBaselines all;
  store_baseline(all, {gcc12, "cpu", kBaseline, {{"BM_Calibration", 10.0}}});
  store_baseline(all, {gcc13, "cpu", {}, {}});
  store_baseline(all, {gcc12, "other cpu", {{"BM_A", {1, 2.0}}}, {}});  // replaces gcc12's
  ASSERT_EQ(all.size(), 2u);
  ASSERT_NE(find_baseline(all, gcc12), nullptr);
  EXPECT_EQ(find_baseline(all, gcc12)->machine, "other cpu");
  EXPECT_EQ(find_baseline(all, gcc13), &all[1]);
  EXPECT_EQ(find_baseline(all, {{"compiler", "Clang 14.0.6"}}), nullptr);
  EXPECT_EQ(toolchain_differences(gcc12, gcc13),
            (std::vector<std::string>{"compiler: GNU 13.2.0 here, GNU 12.2.0 in the baseline",
                                      "eigen: 3.4.0 here, (not recorded) in the baseline"}));
  EXPECT_TRUE(toolchain_differences(gcc12, gcc12).empty());
}

TEST(LatencyReport, BaselineJsonRoundTripAndErrors) {
  const LatencyBaselines all = {
      {{{"compiler", "GNU 12.2.0"}}, "AMD EPYC", kBaseline, {{"BM_Calibration", 10.5}}}};
  const LatencyBaselines back = baselines_from_json(baselines_to_json(all), "b.json");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].toolchain, all[0].toolchain);
  EXPECT_EQ(back[0].machine, "AMD EPYC");
  EXPECT_EQ(back[0].times, all[0].times);
  ASSERT_EQ(back[0].instructions.size(), kBaseline.size());
  EXPECT_EQ(back[0].instructions.at("BM_B").iterations, 32);
  EXPECT_EQ(back[0].instructions.at("BM_B").per_iteration, 200.0);
  nlohmann::json bad = baselines_to_json(all);
  bad["baselines"][0]["instructions"]["BM_A"]["per_iteration"] = -1;
  try {
    baselines_from_json(bad, "b.json");
    FAIL() << "a negative count was accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("b.json"), std::string::npos) << what;
    EXPECT_NE(what.find("/baselines/0/instructions/BM_A/per_iteration"), std::string::npos) << what;
  }
  EXPECT_THROW(baselines_from_json(nlohmann::json::parse(R"({"benchmarks": {}})"), "b.json"),
               std::exception);
}

TEST(LatencyReport, TheTableShowsCountsRatiosTimeFactorsAndStatus) {
  const InstructionCounts now = {{"BM_A", {100, 1100.0}}, {"BM_B", {32, 200.0}}};
  const Timings time_baseline = {{"BM_Calibration", 10.0}, {"BM_A", 100.0}};
  const Timings times = {{"BM_Calibration", 10.0}, {"BM_A", 150.0}};
  const std::string table =
      format_latency_report(compare_latency(kBaseline, now, time_baseline, times, 0.03));
  EXPECT_NE(table.find("more than 3.0 % more instructions"), std::string::npos) << table;
  EXPECT_NE(table.find("10.0 ns in this run"), std::string::npos) << table;
  EXPECT_NE(table.find("1000.0          1100.0    1.1000    1.50  SLOWER"), std::string::npos)
      << table;
  EXPECT_NE(table.find("200.0           200.0    1.0000       -  ok"), std::string::npos) << table;
  // The first row is the slowest.
  EXPECT_LT(table.find("BM_A"), table.find("BM_B"));
}

}  // namespace
}  // namespace motbench
