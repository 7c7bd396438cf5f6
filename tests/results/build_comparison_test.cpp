// Two builds compared per benchmark: instruction change, median time change and U test, with
// p-values worked out by hand in mann_whitney_u_test.cpp.
#include "results/build_comparison.hpp"

#include <gtest/gtest.h>

namespace motbench {
namespace {

TEST(BuildComparison, ChangesMediansAndSignificancePerBenchmark) {
  BuildRuns base, head;
  base.instructions = {{"BM_A", {10, 1000.0}}, {"BM_B", {10, 500.0}}};
  head.instructions = {{"BM_A", {10, 1100.0}}, {"BM_B", {10, 450.0}}};
  // A: wall 3 runs a side, medians 2 -> 5 (+150 %), exact p = 0.1: not significant.
  base.wall_ns["BM_A"] = {3, 1, 2};
  head.wall_ns["BM_A"] = {4, 6, 5};
  // A: CPU 9 runs a side, 1..9 vs 10..18: medians 5 -> 14, p = 4.1229e-4: significant.
  for (int i = 1; i <= 9; ++i)
    base.cpu_ns["BM_A"].push_back(i), head.cpu_ns["BM_A"].push_back(i + 9);
  // B: one run a side: a change, but no test.
  base.wall_ns["BM_B"] = {100};
  head.wall_ns["BM_B"] = {90};
  // C: only the head build has it.
  head.wall_ns["BM_C"] = {1, 2};
  const auto rows = compare_builds(base, head);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].name, "BM_A");  // +10 % instructions, the largest change first
  EXPECT_NEAR(rows[0].instruction_change(), 0.1, 1e-12);
  EXPECT_EQ(rows[0].wall.base_median, 2);
  EXPECT_EQ(rows[0].wall.head_median, 5);
  EXPECT_NEAR(rows[0].wall.change(), 1.5, 1e-12);
  EXPECT_NEAR(rows[0].wall.p_value, 0.1, 1e-12);
  EXPECT_FALSE(rows[0].wall.significant());
  EXPECT_EQ(rows[0].cpu.base_median, 5);
  EXPECT_EQ(rows[0].cpu.head_median, 14);
  EXPECT_NEAR(rows[0].cpu.p_value, 4.1229e-4, 1e-7);
  EXPECT_TRUE(rows[0].cpu.significant());
  EXPECT_EQ(rows[1].name, "BM_C");  // unknown instruction change (0) before B's -10 %
  EXPECT_EQ(rows[1].instruction_change(), 0);
  EXPECT_EQ(rows[1].wall.base_runs, 0u);
  EXPECT_EQ(rows[1].wall.change(), 0);
  EXPECT_EQ(rows[2].name, "BM_B");
  EXPECT_NEAR(rows[2].instruction_change(), -0.1, 1e-12);
  EXPECT_NEAR(rows[2].wall.change(), -0.1, 1e-12);
  EXPECT_EQ(rows[2].wall.p_value, 1);
  EXPECT_FALSE(rows[2].wall.significant());
  const std::string table = format_build_comparison(rows);
  EXPECT_NE(table.find("over 3 vs 3 interleaved runs"), std::string::npos) << table;
  EXPECT_NE(table.find("1000.0          1100.0   +10.00 %"), std::string::npos) << table;
  EXPECT_NE(table.find("+150.00 %  0.1000  no"), std::string::npos) << table;
  EXPECT_NE(table.find("+180.00 %  0.0004  yes"), std::string::npos) << table;
}

}  // namespace
}  // namespace motbench
