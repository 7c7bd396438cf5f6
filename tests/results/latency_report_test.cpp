// The gate compares ratios to the calibration benchmark, so a uniformly slower machine passes
// and one kernel slowing down beyond the tolerance fails.
#include <gtest/gtest.h>

#include "results/latency_report.hpp"

namespace motbench {
namespace {

const Timings kBaseline = {
    {"BM_Calibration", 100.0}, {"BM_A", 50.0}, {"BM_B", 200.0}, {"BM_Gone", 10.0}};

TEST(LatencyReport, UniformSlowdownOfTheMachinePasses) {
  const Timings now = {{"BM_Calibration", 300.0}, {"BM_A", 150.0}, {"BM_B", 600.0}};
  const auto r = compare_latency(kBaseline, now, 1.5);
  EXPECT_TRUE(r.passed());
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.rows[0].name, "BM_A");
  EXPECT_NEAR(r.rows[0].factor, 1.0, 1e-12);
  EXPECT_EQ(r.rows[2].name, "BM_Gone");
  EXPECT_EQ(r.rows[2].status, "missing");
}

TEST(LatencyReport, OneKernelTwiceAsSlowFails) {
  const Timings now = {
      {"BM_Calibration", 100.0}, {"BM_A", 100.0}, {"BM_B", 290.0}, {"BM_New", 1.0}};
  const auto r = compare_latency(kBaseline, now, 1.5);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.rows[0].status, "SLOWER");  // BM_A: 1.0 vs 0.5 -> factor 2
  EXPECT_NEAR(r.rows[0].factor, 2.0, 1e-12);
  EXPECT_EQ(r.rows[1].status, "ok");  // BM_B: 2.9 vs 2.0 -> 1.45 <= 1.5
  EXPECT_EQ(r.rows[3].status, "new");
}

TEST(LatencyReport, NewMissingAndFasterBenchmarksPassAndTheToleranceIsInclusive) {
  // BM_A at exactly 1.5x its ratio (0.75 vs 0.5) passes; BM_B 4x faster passes; BM_Gone is
  // missing and BM_New has no baseline: the gate reports them without failing.
  const Timings now = {{"BM_Calibration", 100.0}, {"BM_A", 75.0}, {"BM_B", 50.0}, {"BM_New", 1e9}};
  const auto r = compare_latency(kBaseline, now, 1.5);
  EXPECT_TRUE(r.passed());
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_NEAR(r.rows[0].factor, 1.5, 1e-12);
  EXPECT_EQ(r.rows[0].status, "ok");
  EXPECT_NEAR(r.rows[1].factor, 0.25, 1e-12);
  EXPECT_EQ(r.rows[2].status, "missing");
  EXPECT_EQ(r.rows[3].status, "new");
  // The same run fails with a tighter tolerance, on BM_A only.
  const auto tight = compare_latency(kBaseline, now, 1.4);
  EXPECT_FALSE(tight.passed());
  EXPECT_EQ(tight.rows[0].status, "SLOWER");
  EXPECT_EQ(tight.rows[1].status, "ok");
}

TEST(LatencyReport, WideningKeepsTheSlowerRatioOfEachBenchmark) {
  // Another machine: calibration 200 ns; BM_A's ratio 0.75 (> 0.5), BM_B's 1.0 (< 2.0), BM_New
  // 0.1. In the baseline's units (calibration 100): A 75, B stays 200, New 10, Gone kept.
  const Timings other = {
      {"BM_Calibration", 200.0}, {"BM_A", 150.0}, {"BM_B", 200.0}, {"BM_New", 20.0}};
  const Timings w = widen_baseline(kBaseline, other);
  const Timings expected = {{"BM_Calibration", 100.0},
                            {"BM_A", 75.0},
                            {"BM_B", 200.0},
                            {"BM_Gone", 10.0},
                            {"BM_New", 10.0}};
  ASSERT_EQ(w.size(), expected.size());
  for (const auto& [name, ns] : expected) EXPECT_NEAR(w.at(name), ns, 1e-12) << name;
  // Both machines now pass against the widened baseline; the other one failed before (A: 1.5x
  // at tolerance 1.4).
  EXPECT_FALSE(compare_latency(kBaseline, other, 1.4).passed());
  EXPECT_TRUE(compare_latency(w, other, 1.0).passed());
  EXPECT_TRUE(compare_latency(w, kBaseline, 1.0).passed());
  EXPECT_THROW(widen_baseline(Timings{{"BM_A", 1.0}}, other), std::invalid_argument);
  EXPECT_THROW(widen_baseline(kBaseline, Timings{{"BM_A", 1.0}}), std::invalid_argument);
}

TEST(LatencyReport, ABaselineWithoutCalibrationMarksEveryBenchmarkNew) {
  const Timings baseline = {{"BM_A", 50.0}};
  const auto r = compare_latency(baseline, Timings{{"BM_Calibration", 10.0}, {"BM_A", 500.0}}, 1.5);
  EXPECT_TRUE(r.passed());
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0].status, "new");
}

TEST(LatencyReport, TheTableListsEveryBenchmarkWithItsRatios) {
  const Timings now = {{"BM_Calibration", 100.0}, {"BM_A", 100.0}, {"BM_B", 200.0}};
  const std::string table = format_latency_report(compare_latency(kBaseline, now, 1.5), 1.5);
  EXPECT_NE(table.find("calibration: 100.0 ns"), std::string::npos);
  EXPECT_NE(table.find("BM_A"), std::string::npos);
  EXPECT_NE(table.find("2.000  SLOWER"), std::string::npos);  // BM_A: 1.0 / 0.5
  EXPECT_NE(table.find("1.000  ok"), std::string::npos);      // BM_B: 2.0 / 2.0
  EXPECT_NE(table.find("BM_Gone"), std::string::npos);
  EXPECT_EQ(table.find("BM_Calibration "), std::string::npos);  // the divisor is not a row
}

TEST(LatencyReport, BaselineJsonRoundTripAndErrors) {
  EXPECT_EQ(baseline_from_json(baseline_to_json(kBaseline), "b.json"), kBaseline);
  EXPECT_THROW(
      baseline_from_json(nlohmann::json::parse(R"({"benchmarks": {"BM_A": -1}})"), "b.json"),
      std::exception);
  EXPECT_THROW(compare_latency(kBaseline, Timings{{"BM_A", 1.0}}, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace motbench
