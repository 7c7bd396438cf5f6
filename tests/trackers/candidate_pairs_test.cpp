// CandidatePairs: each track's cheapest pairs (collect_cheapest) against every gated pair
// (collect), with a similarity whose cost grows with distance at a per-track rate plus a
// per-detection term — gates from a metre to far beyond the scene, tracks on and off the grid —
// and with one whose per-pair bound has elongated ellipses at every angle (as the gates of
// Doppler-started tracks), which the search visits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "trackers/similarity/candidate_pairs.hpp"

namespace motbench {
namespace {

// cost = distance / scale[t] + extra[d]; a pair is admissible at cost <= max_cost.
class RateSimilarity : public Similarity {
 public:
  RateSimilarity(std::vector<double> scale, std::vector<double> extra, double max_cost)
      : scale_(std::move(scale)), extra_(std::move(extra)), max_cost_(max_cost) {}
  void prepare(std::span<const Track* const> tracks, std::span<const Detection> detections,
               const MotionModel&) override {
    set(tracks, detections);
  }
  void set(std::span<const Track* const> tracks, std::span<const Detection> detections) {
    tracks_ = tracks;
    detections_ = detections;
  }
  double cost(std::size_t t, std::size_t d) const override {
    const double dx = offset_x(t, d), dy = offset_y(t, d);
    return std::sqrt(dx * dx + dy * dy) / scale_[t] + extra_[d];
  }
  double max_cost() const override { return max_cost_; }
  double track_gate(std::size_t t) const override { return max_cost_ * scale_[t]; }
  double detection_gate(std::size_t) const override { return 0; }
  bool has_cost_bound() const override { return true; }
  // The distance part, less a margin: hypot and the cost's sqrt may round apart.
  double pair_cost_bound(std::size_t t, double dx, double dy) const override {
    return std::hypot(dx, dy) / scale_[t] * (1 - 1e-12);
  }

 protected:
  double offset_x(std::size_t t, std::size_t d) const {
    return detections_[d].box.x - tracks_[t]->box.x;
  }
  double offset_y(std::size_t t, std::size_t d) const {
    return detections_[d].box.y - tracks_[t]->box.y;
  }

 private:
  std::vector<double> scale_, extra_;
  double max_cost_;
  std::span<const Track* const> tracks_;
  std::span<const Detection> detections_;
};

// cost = sqrt(f_t(dx, dy)) + extra[d], f_t a form whose ellipses are `scale[t]` long and up to
// a thousand times narrower, at any angle.
class FormSimilarity : public RateSimilarity {
 public:
  FormSimilarity(std::vector<double> scale, std::vector<double> extra, double max_cost,
                 unsigned seed)
      : RateSimilarity(scale, extra, max_cost), scale_(scale), extra_(std::move(extra)) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    for (const double length : scale_) {
      const double width = length * std::pow(10.0, -3 * unit(rng));
      const double angle = std::numbers::pi * unit(rng), c = std::cos(angle), e = std::sin(angle);
      // R diag(1 / length², 1 / width²) R^T, R the rotation by `angle`.
      const double a = 1 / (length * length), b = 1 / (width * width);
      forms_.push_back({a * c * c + b * e * e, (a - b) * c * e, a * e * e + b * c * c});
    }
  }
  double cost(std::size_t t, std::size_t d) const override {
    return std::sqrt(form_value(t, d)) + extra_[d];
  }
  // Its longest axis is scale[t] at f = 1: RateSimilarity's gate holds every admissible pair.
  double pair_cost_bound(std::size_t t, double dx, double dy) const override {
    return std::sqrt(value(forms_[t], dx, dy)) * (1 - 1e-12);
  }
  BevForm pair_cost_form(std::size_t t) const override { return forms_[t]; }

 private:
  static double value(const BevForm& f, double dx, double dy) {
    return f.xx * dx * dx + 2 * f.xy * dx * dy + f.yy * dy * dy;
  }
  double form_value(std::size_t t, std::size_t d) const {
    return value(forms_[t], offset_x(t, d), offset_y(t, d));
  }

  std::vector<double> scale_, extra_;
  std::vector<BevForm> forms_;
};

struct Scene {
  std::vector<Track> tracks;
  std::vector<const Track*> track_ptrs;
  std::vector<Detection> detections;
  std::vector<double> scale, extra;
};

Scene random_scene(unsigned seed, int tracks, int detections, double side) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0, side), unit(0, 1);
  Scene s;
  s.tracks.resize(tracks);
  for (int t = 0; t < tracks; ++t) {
    // Every tenth track far off the detections' square; rates from 0.1 m to 1 km per unit.
    const double off = t % 10 == 9 ? 3 * side : 0;
    s.tracks[t].box.x = pos(rng) + off;
    s.tracks[t].box.y = pos(rng) - off;
    s.scale.push_back(std::pow(10.0, -1 + 4 * unit(rng)));
  }
  for (const Track& t : s.tracks) s.track_ptrs.push_back(&t);
  s.detections.resize(detections);
  for (Detection& d : s.detections) {
    d.box.x = pos(rng);
    d.box.y = pos(rng);
    s.extra.push_back(unit(rng) < 0.3 ? 0.0 : unit(rng));  // some exact ties in the extra term
  }
  return s;
}

using PairsByTrack = std::map<int, std::vector<PairCost>>;

PairsByTrack by_track(const std::vector<PairCost>& pairs) {
  PairsByTrack out;
  for (const PairCost& p : pairs) out[p.track].push_back(p);
  for (auto& [t, list] : out)
    std::sort(list.begin(), list.end(),
              [](const PairCost& a, const PairCost& b) { return a.detection < b.detection; });
  return out;
}

bool same(const std::vector<PairCost>& a, const std::vector<PairCost>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.track == y.track && x.detection == y.detection && x.cost == y.cost;
  });
}

struct Collected {
  PairsByTrack gated, cheapest;
  std::vector<char> cut;
};

// With `elongated`, FormSimilarity (its forms from `seed`), else RateSimilarity.
Collected collect_both(const Scene& s, double max_cost, int wanted, bool elongated = false,
                       unsigned seed = 0) {
  std::unique_ptr<RateSimilarity> similarity =
      elongated ? std::make_unique<FormSimilarity>(s.scale, s.extra, max_cost, seed)
                : std::make_unique<RateSimilarity>(s.scale, s.extra, max_cost);
  RateSimilarity& sim = *similarity;
  sim.set(s.track_ptrs, s.detections);
  CandidatePairs candidates;
  std::vector<PairCost> gated, cheapest;
  candidates.collect(sim, s.track_ptrs, s.detections, true, false, gated);
  EXPECT_TRUE(candidates.can_collect_cheapest(sim, s.track_ptrs, s.detections));
  candidates.index(s.detections);
  const std::vector<int> want(s.tracks.size(), wanted);
  Collected c;
  candidates.collect_cheapest(sim, s.track_ptrs, want, cheapest, c.cut);
  c.gated = by_track(gated);
  c.cheapest = by_track(cheapest);
  return c;
}

void expect_every_gated_pair_without_a_limit(bool elongated) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Scene s = random_scene(seed, 60, 400, 100);
    const Collected c = collect_both(s, 3.0, 1 << 30, elongated, seed);
    for (int t = 0; t < 60; ++t) {
      EXPECT_FALSE(c.cut[t]) << "seed " << seed << " track " << t;
      EXPECT_TRUE(same(c.gated.count(t) ? c.gated.at(t) : std::vector<PairCost>{},
                       c.cheapest.count(t) ? c.cheapest.at(t) : std::vector<PairCost>{}))
          << "seed " << seed << " track " << t;
    }
  }
}

TEST(CandidatePairs, WithoutALimitEveryTrackGetsEveryGatedPair) {
  expect_every_gated_pair_without_a_limit(false);
}

TEST(CandidatePairs, WithoutALimitEveryTrackGetsEveryGatedPairOfElongatedBounds) {
  expect_every_gated_pair_without_a_limit(true);
}

void expect_cut_lists_hold_the_cheapest_pairs(bool elongated) {
  int cut_lists = 0, complete_lists = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Scene s = random_scene(seed, 60, 400, 100);
    const Collected c = collect_both(s, 3.0, 3, elongated, seed);
    for (int t = 0; t < 60; ++t) {
      const std::vector<PairCost> all = c.gated.count(t) ? c.gated.at(t) : std::vector<PairCost>{};
      const std::vector<PairCost> list =
          c.cheapest.count(t) ? c.cheapest.at(t) : std::vector<PairCost>{};
      if (!c.cut[t]) {
        ++complete_lists;
        EXPECT_TRUE(same(all, list)) << "seed " << seed << " track " << t;
        continue;
      }
      ++cut_lists;
      ASSERT_GE(list.size(), 3u) << "seed " << seed << " track " << t;
      ASSERT_LE(list.size(), all.size()) << "seed " << seed << " track " << t;
      double most = -1;
      for (const PairCost& p : list) {
        EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const PairCost& q) {
          return q.detection == p.detection && q.cost == p.cost;
        }));
        most = std::max(most, p.cost);
      }
      for (const PairCost& q : all) {
        const bool listed = std::any_of(list.begin(), list.end(), [&](const PairCost& p) {
          return p.detection == q.detection;
        });
        if (!listed) {
          EXPECT_GT(q.cost, most) << "seed " << seed << " track " << t;
        }
      }
    }
  }
  // Both kinds occur: wide-gated tracks are cut, narrow ones (and far ones) are complete.
  EXPECT_GT(cut_lists, 200);
  EXPECT_GT(complete_lists, 200);
}

TEST(CandidatePairs, ACutListHoldsItsTracksCheapestPairsAndNoneAtOrAboveTheRest) {
  expect_cut_lists_hold_the_cheapest_pairs(false);
}

TEST(CandidatePairs, ACutListOfElongatedBoundsHoldsItsTracksCheapestPairs) {
  expect_cut_lists_hold_the_cheapest_pairs(true);
}

TEST(CandidatePairs, DetectionsAtOnePointAndOnALineAreIndexed) {
  for (const bool elongated : {false, true})
    for (const double spread : {0.0, 1.0}) {
      Scene s = random_scene(7, 10, 100, 50);
      for (std::size_t d = 0; d < s.detections.size(); ++d) {
        s.detections[d].box.x = 5 + spread * static_cast<double>(d);
        s.detections[d].box.y = -2;
      }
      const Collected c = collect_both(s, 5.0, 1 << 30, elongated, 7);
      for (int t = 0; t < 10; ++t)
        EXPECT_TRUE(same(c.gated.count(t) ? c.gated.at(t) : std::vector<PairCost>{},
                         c.cheapest.count(t) ? c.cheapest.at(t) : std::vector<PairCost>{}))
            << "spread " << spread << " track " << t << " elongated " << elongated;
    }
}

}  // namespace
}  // namespace motbench
