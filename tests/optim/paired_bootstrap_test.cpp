// Paired bootstrap over sequences and the one-standard-error rule, on hand-made per-sequence
// metrics whose combined HOTA is known in closed form, and on small evaluated sequences: the
// intervals of hand-enumerated resamples, the documented generator reproduced independently,
// determinism for a seed, and which candidate the rule keeps.
#include "optim/paired_bootstrap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/eval/evaluation.hpp"
#include "optim/selection_rule.hpp"

namespace motbench {
namespace {

// One sequence whose HOTA counts are the same at every alpha: `tp` matches, `misses` false
// negatives, association score `ass`. Combined over sequences, DetA = sum(tp) / sum(tp + misses)
// and AssA = sum(ass tp) / sum(tp), so HOTA^2 = DetA AssA = sum(ass tp) / sum(tp + misses).
struct Part {
  double tp = 0, misses = 0, ass = 0;
};

ClassMetrics sequence(Part p) {
  ClassMetrics m;
  m.hota.tp.fill(p.tp);
  m.hota.fn.fill(p.misses);
  for (AlphaArray* f : {&m.hota.ass_a, &m.hota.ass_re, &m.hota.ass_pr}) f->fill(p.ass);
  m.hota.loc_a.fill(1.0);
  return m;
}

std::vector<ClassMetrics> sequences(const std::vector<Part>& parts) {
  std::vector<ClassMetrics> out;
  for (const Part& p : parts) out.push_back(sequence(p));
  return out;
}

// The closed form above, for a multiset of parts given by indices.
double hand_hota(const std::vector<Part>& parts, const std::vector<std::size_t>& indices) {
  double weighted = 0, total = 0;
  for (std::size_t i : indices)
    weighted += parts[i].ass * parts[i].tp, total += parts[i].tp + parts[i].misses;
  return std::sqrt(weighted / total);
}

// The header's specification, written out again: mt19937_64, rejection below 2^64 mod n,
// type-7 quantiles, sample standard deviation; HOTA from the closed form, not combine_*.
BootstrapInterval reference(const std::vector<Part>& a, const std::vector<Part>& b,
                            const BootstrapSettings& s) {
  const std::uint64_t n = a.size();
  std::mt19937_64 engine(s.seed);
  auto index = [&] {
    const std::uint64_t limit = (~std::uint64_t{0} % n + 1) % n;  // 2^64 mod n
    for (;;)
      if (const std::uint64_t x = engine(); x >= limit) return static_cast<std::size_t>(x % n);
  };
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  BootstrapInterval ci;
  ci.estimate = hand_hota(a, all) - hand_hota(b, all);
  std::vector<double> d;
  for (std::size_t r = 0; r < s.resamples; ++r) {
    std::vector<std::size_t> idx(n);
    for (auto& i : idx) i = index();
    d.push_back(hand_hota(a, idx) - hand_hota(b, idx));
  }
  double mean = 0, sq = 0;
  for (double x : d) mean += x / static_cast<double>(d.size());
  for (double x : d) sq += (x - mean) * (x - mean);
  ci.standard_error = std::sqrt(sq / static_cast<double>(d.size() - 1));
  std::sort(d.begin(), d.end());
  auto q = [&](double p) {
    const double h = static_cast<double>(d.size() - 1) * p;
    const auto lo = static_cast<std::size_t>(h);
    return d[lo] + (h - static_cast<double>(lo)) * (d[lo + 1] - d[lo]);
  };
  ci.lower = q((1 - s.level) / 2);
  ci.upper = q((1 + s.level) / 2);
  return ci;
}

// s1 is perfect in A (HOTA 1) and half associated in B (HOTA 0.5); s2 is the same in both
// (HOTA^2 = 0.5 * 4 / 8). Four equally likely resamples: s1 s1 gives d = 1 - 0.5, s2 s2 gives
// d = 0, and s1 s2 or s2 s1 give the pooled sqrt(6 / 12) - sqrt(3 / 12).
const std::vector<Part> kTwoA = {{4, 0, 1.0}, {4, 4, 0.5}};
const std::vector<Part> kTwoB = {{4, 0, 0.25}, {4, 4, 0.5}};

TEST(PairedBootstrap, TwoSequencesGiveTheRangeOfTheHandEnumeratedResamples) {
  const double pooled = std::sqrt(0.5) - 0.5;
  const BootstrapInterval ci = paired_bootstrap(sequences(kTwoA), sequences(kTwoB), Metric::HOTA);
  EXPECT_NEAR(ci.estimate, pooled, 1e-12);
  // Each outcome has probability 1/4 or 1/2, so among 2000 resamples the 2.5 % and 97.5 %
  // quantiles fall well inside the runs of the smallest and the largest outcome.
  EXPECT_NEAR(ci.lower, 0.0, 1e-12);
  EXPECT_NEAR(ci.upper, 0.5, 1e-12);
  // The standard deviation of the three-point distribution (0.5: 1/4, 0: 1/4, pooled: 1/2),
  // 0.1781, up to the resampling error of 2000 draws (about 0.002).
  const double mean = (0.5 + 0 + 2 * pooled) / 4;
  const double sd = std::sqrt(
      (std::pow(0.5 - mean, 2) + std::pow(0 - mean, 2) + 2 * std::pow(pooled - mean, 2)) / 4);
  EXPECT_NEAR(sd, 0.1781, 1e-4);
  EXPECT_NEAR(ci.standard_error, sd, 0.01);
  EXPECT_EQ(ci.level, 0.95);
  EXPECT_EQ(ci.resamples, 2000u);
  EXPECT_EQ(ci.seed, 1u);
  EXPECT_EQ(ci.sequences, 2u);
}

TEST(PairedBootstrap, FollowsTheDocumentedGeneratorAndQuantiles) {
  // Five sequences (126 distinct resamples, many drawn more than once), and eleven with
  // irregular values (ties are rare, so the interpolation between order statistics shows).
  const std::vector<Part> a5 = {{3, 1, 0.9}, {5, 0, 0.6}, {2, 2, 0.8}, {6, 3, 0.5}, {4, 1, 0.7}};
  const std::vector<Part> b5 = {{3, 1, 0.8}, {4, 1, 0.7}, {2, 2, 0.6}, {5, 4, 0.6}, {4, 1, 0.65}};
  std::vector<Part> a11, b11;
  for (int i = 0; i < 11; ++i) {
    a11.push_back({3.0 + (i * 7) % 5, 1.0 + i % 3, 0.5 + 0.037 * i});
    b11.push_back({2.0 + (i * 3) % 7, 2.0 + i % 2, 0.9 - 0.029 * i});
  }
  for (const auto& [a, b] : {std::pair{a5, b5}, std::pair{a11, b11}})
    for (const BootstrapSettings s :
         {BootstrapSettings{}, BootstrapSettings{999, 0.9, 7}, BootstrapSettings{250, 0.5, 123},
          BootstrapSettings{3, 0.5, 5}}) {
      const BootstrapInterval got = paired_bootstrap(sequences(a), sequences(b), Metric::HOTA, s);
      const BootstrapInterval want = reference(a, b, s);
      SCOPED_TRACE(testing::Message() << a.size() << " sequences, seed " << s.seed);
      EXPECT_NEAR(got.estimate, want.estimate, 1e-12);
      EXPECT_NEAR(got.lower, want.lower, 1e-12);
      EXPECT_NEAR(got.upper, want.upper, 1e-12);
      EXPECT_NEAR(got.standard_error, want.standard_error, 1e-12);
      EXPECT_LT(got.lower, got.upper);
      EXPECT_GT(got.standard_error, 0);
    }
}

TEST(PairedBootstrap, IdenticalInputsGiveZeroEverywhere) {
  const auto a = sequences({{3, 1, 0.9}, {5, 0, 0.6}, {2, 2, 0.8}});
  const BootstrapInterval ci = paired_bootstrap(a, a, Metric::HOTA, {500, 0.8, 3});
  EXPECT_EQ(ci.estimate, 0.0);
  EXPECT_EQ(ci.lower, 0.0);
  EXPECT_EQ(ci.upper, 0.0);
  EXPECT_EQ(ci.standard_error, 0.0);
  EXPECT_EQ(ci.level, 0.8);
  EXPECT_EQ(ci.resamples, 500u);
  EXPECT_EQ(ci.seed, 3u);
  EXPECT_EQ(ci.sequences, 3u);
}

TEST(PairedBootstrap, AConstantShiftHasNoSpread) {
  // Every sequence of A has HOTA^2 = 1 and every one of B 0.25, of different sizes: any resample
  // gives 1 - 0.5 (exactly: the sums are of powers of two).
  const auto a = sequences({{3, 0, 1.0}, {5, 0, 1.0}, {7, 0, 1.0}});
  const auto b = sequences({{3, 0, 0.25}, {5, 0, 0.25}, {7, 0, 0.25}});
  const BootstrapInterval ci = paired_bootstrap(a, b, Metric::HOTA);
  EXPECT_EQ(ci.estimate, 0.5);
  EXPECT_EQ(ci.lower, 0.5);
  EXPECT_EQ(ci.upper, 0.5);
  EXPECT_EQ(ci.standard_error, 0.0);
}

TEST(PairedBootstrap, ASeedGivesTheSameBytesAndAnotherSeedOtherResamples) {
  const auto a = sequences({{3, 1, 0.9}, {5, 0, 0.6}, {2, 2, 0.8}, {6, 3, 0.5}});
  const auto b = sequences({{3, 1, 0.8}, {4, 1, 0.7}, {2, 2, 0.6}, {5, 4, 0.6}});
  const auto first = to_json(paired_bootstrap(a, b, Metric::HOTA, {2000, 0.95, 42})).dump();
  const auto again = to_json(paired_bootstrap(a, b, Metric::HOTA, {2000, 0.95, 42})).dump();
  EXPECT_EQ(first, again);
  const BootstrapInterval x = paired_bootstrap(a, b, Metric::HOTA, {2000, 0.95, 42});
  const BootstrapInterval y = paired_bootstrap(a, b, Metric::HOTA, {2000, 0.95, 43});
  EXPECT_EQ(x.estimate, y.estimate);  // not resampled
  EXPECT_NE(x.standard_error, y.standard_error);
  EXPECT_NE(to_json(x).dump(), to_json(y).dump());
}

TEST(PairedBootstrap, JsonHoldsEveryFieldInOrder) {
  BootstrapInterval ci;
  ci.estimate = 0.125, ci.lower = -0.25, ci.upper = 0.5, ci.standard_error = 0.0625;
  ci.level = 0.9, ci.resamples = 100, ci.seed = 9, ci.sequences = 4;
  EXPECT_EQ(to_json(ci).dump(),
            R"({"estimate":0.125,"lower":-0.25,"upper":0.5,"standard_error":0.0625,)"
            R"("level":0.9,"resamples":100,"seed":9,"sequences":4})");
}

// A sequence evaluated by core: one object for four frames, its box matched exactly each frame,
// tracked under one id or with one id switch (MOTA 1, or (4 - 1) / 4).
ClassMetrics evaluated(bool id_switch) {
  PerFrame<GroundTruthObject> gt(4);
  PerFrame<TrackedObject> tracks(4);
  for (int t = 0; t < 4; ++t) {
    GroundTruthObject g;
    g.track_id = 1, g.category = Category::Car, g.box = Box{10, 0, 0, 4, 2, 1.5, 0};
    TrackedObject k;
    k.track_id = id_switch && t >= 2 ? 2 : 1, k.category = Category::Car, k.box = g.box;
    gt[t] = {g};
    tracks[t] = {k};
  }
  EvalSettings s = default_settings(kitti_protocol());
  s.similarity.kind = SimilarityKind::CenterDistance;
  return evaluate_sequence_class(SequenceView{"s", gt, tracks}, Category::Car, s);
}

TEST(PairedBootstrap, MotaOfEvaluatedSequences) {
  // A tracks both sequences perfectly, B switches ids in the second: resamples give
  // d = 0 (s1 s1), 1 - 3/4 (s2 s2) and 1 - 7/8 (one of each), the estimate.
  const std::vector<ClassMetrics> a = {evaluated(false), evaluated(false)};
  const std::vector<ClassMetrics> b = {evaluated(false), evaluated(true)};
  const BootstrapInterval ci = paired_bootstrap(a, b, Metric::MOTA);
  EXPECT_DOUBLE_EQ(ci.estimate, 0.125);
  EXPECT_DOUBLE_EQ(ci.lower, 0.0);
  EXPECT_DOUBLE_EQ(ci.upper, 0.25);
  EXPECT_GT(ci.standard_error, 0.05);
  EXPECT_LT(ci.standard_error, 0.12);  // the distribution's own: 0.0884
}

TEST(PairedBootstrap, RejectsBadInput) {
  const auto two = sequences(kTwoA);
  const auto one = sequences({kTwoA[0]});
  EXPECT_THROW(paired_bootstrap(two, one, Metric::HOTA), std::invalid_argument);
  EXPECT_THROW(paired_bootstrap({}, {}, Metric::HOTA), std::invalid_argument);
  for (double level : {0.0, 1.0, -0.5, 1.5, std::nan("")})
    EXPECT_THROW(paired_bootstrap(two, two, Metric::HOTA, {2000, level, 1}), std::invalid_argument)
        << level;
  EXPECT_THROW(paired_bootstrap(two, two, Metric::HOTA, {1, 0.95, 1}), std::invalid_argument);
  EXPECT_NO_THROW(paired_bootstrap(two, two, Metric::HOTA, {2, 0.95, 1}));
}

// Over two sequences of 4 matches each: HOTA^2 of a candidate is the mean of its two ratios.
// "tuned" scores 0.8 on both (HOTA 0.8 for every resample); "flat" 0.5 on both (always 0.3
// below: its standard error is 0 up to rounding); "mixed" 1 on s1 and 0.5 on s2, so
// sqrt((1 + 0.25) / 2) = 0.7906, 0.0094 below tuned, with resampled differences -0.2, 0.3 and
// 0.0094 (standard error about 0.178).
SelectionCandidate candidate(std::string name, double ratio1, double ratio2, int complexity) {
  return {std::move(name), sequences({{4, 0, ratio1}, {4, 0, ratio2}}), complexity};
}

TEST(OneStandardErrorSelection, KeepsTheSimplestCandidateWithinOneSe) {
  const std::vector<SelectionCandidate> c = {candidate("tuned", 0.64, 0.64, 3),
                                             candidate("mixed", 1.0, 0.25, 0),
                                             candidate("flat", 0.25, 0.25, 1)};
  const SelectionOutcome out = one_standard_error_choice(c, Metric::HOTA);
  EXPECT_EQ(out.best, 0u);
  EXPECT_EQ(out.chosen, 1u);
  ASSERT_EQ(out.scores.size(), 3u);
  EXPECT_NEAR(out.scores[0], 0.8, 1e-12);
  EXPECT_NEAR(out.scores[1], std::sqrt(0.625), 1e-12);
  EXPECT_NEAR(out.scores[2], 0.5, 1e-12);
  ASSERT_EQ(out.standard_errors.size(), 3u);
  EXPECT_EQ(out.standard_errors[0], 0.0);
  EXPECT_NEAR(out.standard_errors[1], 0.178, 0.01);
  EXPECT_LT(out.standard_errors[2], 1e-12);
  // The standard errors are those of paired_bootstrap(best, candidate).
  EXPECT_EQ(out.standard_errors[1],
            paired_bootstrap(c[0].per_sequence, c[1].per_sequence, Metric::HOTA).standard_error);
}

TEST(OneStandardErrorSelection, ASimplerCandidateBeyondOneSeIsNotChosen) {
  // flat (complexity 0) is 0.3 below with no spread; mixed (complexity 1) is within.
  const std::vector<SelectionCandidate> three = {candidate("tuned", 0.64, 0.64, 3),
                                                 candidate("flat", 0.25, 0.25, 0),
                                                 candidate("mixed", 1.0, 0.25, 1)};
  const SelectionOutcome out = one_standard_error_choice(three, Metric::HOTA);
  EXPECT_EQ(out.best, 0u);
  EXPECT_EQ(out.chosen, 2u);
  // Without mixed the best is kept.
  const std::vector<SelectionCandidate> two = {three[0], three[1]};
  const SelectionOutcome kept = one_standard_error_choice(two, Metric::HOTA);
  EXPECT_EQ(kept.best, 0u);
  EXPECT_EQ(kept.chosen, 0u);
}

TEST(OneStandardErrorSelection, TiesGoToTheHigherScoreThenTheLowerIndex) {
  // Two equally simple candidates within one SE: the same scores -> the first; "mixed+"
  // (sqrt((1 + 0.27) / 2) = 0.7969, still below tuned) -> the higher score.
  const SelectionCandidate tuned = candidate("tuned", 0.64, 0.64, 2);
  const std::vector<SelectionCandidate> same = {tuned, candidate("x", 1.0, 0.25, 0),
                                                candidate("y", 1.0, 0.25, 0)};
  EXPECT_EQ(one_standard_error_choice(same, Metric::HOTA).chosen, 1u);
  const std::vector<SelectionCandidate> better = {tuned, candidate("x", 1.0, 0.25, 0),
                                                  candidate("mixed+", 1.0, 0.27, 0)};
  const SelectionOutcome out = one_standard_error_choice(better, Metric::HOTA);
  EXPECT_EQ(out.best, 0u);
  EXPECT_EQ(out.chosen, 2u);
  // Equal best scores: the first is the best.
  const std::vector<SelectionCandidate> twins = {candidate("a", 0.64, 0.64, 2),
                                                 candidate("b", 0.64, 0.64, 2)};
  const SelectionOutcome t = one_standard_error_choice(twins, Metric::HOTA);
  EXPECT_EQ(t.best, 0u);
  EXPECT_EQ(t.chosen, 0u);
}

TEST(OneStandardErrorSelection, RejectsNoCandidateAndMismatchedSequences) {
  EXPECT_THROW(one_standard_error_choice({}, Metric::HOTA), std::invalid_argument);
  std::vector<SelectionCandidate> c = {candidate("tuned", 0.64, 0.64, 2),
                                       candidate("short", 1.0, 0.25, 0)};
  c[1].per_sequence.pop_back();
  EXPECT_THROW(one_standard_error_choice(c, Metric::HOTA), std::invalid_argument);
  c[1].per_sequence.clear();
  EXPECT_THROW(one_standard_error_choice(c, Metric::HOTA), std::invalid_argument);
}

}  // namespace
}  // namespace motbench
