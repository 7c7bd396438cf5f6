// The pieces of an MPI job that need no MPI: ClassMetrics through bytes keep every bit (sAMOTA's
// kept sequences included), a short message is an error, ranks get units by least load, and a
// single process's run_spread returns every unit in order.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "optim/distributed/cluster.hpp"
#include "optim/distributed/metrics_bytes.hpp"

namespace motbench {
namespace {

// Values whose decimal text would not give back the same bits: they must travel as bits.
ClassMetrics awkward_metrics() {
  ClassMetrics m;
  for (int k = 0; k < kNumAlphas; ++k) m.hota.hota[static_cast<std::size_t>(k)] = 0.1 * k + 0.2;
  m.hota.loc_a0 = std::nextafter(1.0, 0.0);
  m.clear.mota = -0.0;
  m.clear.motp = std::numeric_limits<double>::denorm_min();
  m.identity.idf1 = 1.0 / 3.0;
  m.count.gt_ids = 12345678901;
  Samota s;
  SamotaSequence q;
  q.num_frames = 3;
  q.gt_begin = {0, 1, 1, 2};
  q.gt_ignored = {0, 1};
  q.tracker_score = {0.7, 1e-300};
  q.pairs = {{0, 1, 0.25}};
  q.num_trajectories = 2;
  q.num_tracks = 1;
  s.sequences = {q, q};
  s.summary.samota = 2.0 / 3.0;
  s.summary.best.id_switches = 4;
  s.summary.per_recall.resize(2);
  s.summary.per_recall[1].recall = 0.3;
  m.samota = s;
  return m;
}

std::string bytes_of(const std::vector<ClassMetrics>& metrics) {
  ByteWriter out;
  put_metrics(out, metrics);
  return out.take();
}

TEST(Distributed, ClassMetricsThroughBytesKeepEveryBit) {
  const std::vector<ClassMetrics> sent{awkward_metrics(), ClassMetrics{}};
  const std::string bytes = bytes_of(sent);
  ByteReader in(bytes);
  const std::vector<ClassMetrics> received = get_metrics(in);
  EXPECT_TRUE(in.at_end());
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(bytes_of(received), bytes);
  EXPECT_TRUE(std::signbit(received[0].clear.mota));
  EXPECT_EQ(received[0].clear.motp, std::numeric_limits<double>::denorm_min());
  ASSERT_TRUE(received[0].samota);
  ASSERT_EQ(received[0].samota->sequences.size(), 2u);
  EXPECT_EQ(received[0].samota->sequences[1].pairs[0].cost, 0.25);
  EXPECT_EQ(received[0].samota->sequences[1].tracker_score[1], 1e-300);
  EXPECT_EQ(received[0].samota->summary.per_recall[1].recall, 0.3);
  EXPECT_FALSE(received[1].samota);
}

TEST(Distributed, AShortMessageIsAnError) {
  const std::string bytes = bytes_of({awkward_metrics()});
  ByteReader in(std::string_view(bytes).substr(0, bytes.size() - 1));
  EXPECT_THROW(get_metrics(in), std::runtime_error);
}

TEST(Distributed, TheLongestUnitsGoFirstToTheLeastLoadedRank) {
  // Placed 5, then 3, then the 1s in unit order; two ranks end with 7 and 6.
  const std::vector<double> costs{5, 1, 1, 1, 1, 1, 3};
  EXPECT_EQ(assign_ranks(costs, 2), (std::vector<int>{0, 1, 1, 0, 1, 0, 1}));
  EXPECT_EQ(assign_ranks(costs, 3), (std::vector<int>{0, 2, 2, 2, 1, 2, 1}));
  EXPECT_EQ(assign_ranks(costs, 1), std::vector<int>(costs.size(), 0));
}

TEST(Distributed, OneProcessRunsEveryUnitAndReturnsThemInOrder) {
  ASSERT_EQ(Cluster::world().size(), 1);
  const std::vector<int> owner(20, 0);
  const SpreadResult r = run_spread(
      owner, [](std::size_t i) { return std::to_string(i * i); }, RunControl{4, nullptr, {}},
      "work");
  EXPECT_TRUE(r.complete);
  ASSERT_EQ(r.results.size(), 20u);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(r.results[i], std::to_string(i * i));

  const std::atomic<bool> stop{true};
  EXPECT_FALSE(
      run_spread(
          owner, [](std::size_t) { return std::string(); }, RunControl{1, &stop, {}}, "work")
          .complete);
}

}  // namespace
}  // namespace motbench
