#pragma once
// Similarity: the third pipeline stage — the cost of pairing a track with a detection (lower is
// better) and which pairs are admissible. Costs are computed only for pairs inside a centre-
// distance gate that the similarity derives from its own threshold, so the gate never removes
// a pair the threshold would accept.

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "core/data/sequence.hpp"
#include "trackers/prediction/motion_model.hpp"
#include "trackers/similarity/bev_form.hpp"
#include "trackers/track.hpp"

namespace motbench {

inline constexpr double kInfiniteCost = std::numeric_limits<double>::infinity();

class Similarity {
 public:
  virtual ~Similarity() = default;

  // Called once per association, before any cost(): caches per-track and per-detection data
  // (footprints, innovation inverses). The spans stay valid until the next prepare().
  virtual void prepare(std::span<const Track* const> tracks, std::span<const Detection> detections,
                       const MotionModel& motion) = 0;
  // Cost of pairing track t with detection d (indices into the prepared spans). May return
  // kInfiniteCost for a pair it can prove inadmissible without the full computation.
  virtual double cost(std::size_t t, std::size_t d) const = 0;
  // The true cost even of inadmissible pairs, for assigners that solve on every pair
  // (Assigner::needs_all_pairs). Defaults to cost().
  virtual double full_cost(std::size_t t, std::size_t d) const { return cost(t, d); }
  // A pair is admissible iff cost <= max_cost().
  virtual double max_cost() const = 0;
  // The gate: a pair whose BEV centre distance exceeds track_gate(t) + detection_gate(d) has
  // cost > max_cost(). Infinity disables the gate.
  virtual double track_gate(std::size_t t) const = 0;
  virtual double detection_gate(std::size_t d) const = 0;
  // Whether pair_cost_bound() gives a bound (then every detection gate is zero). It lets an
  // assigner that needs only each track's cheapest pairs skip the rest
  // (trackers/similarity/candidate_pairs.hpp).
  virtual bool has_cost_bound() const { return false; }
  // A lower bound on cost(t, d) for a detection at BEV offset (dx, dy) from track t (detection
  // minus track), a nondecreasing function of pair_cost_form(t) at (dx, dy): what a pair can
  // cost at most is known before its cost is computed, and no detection outside an ellipse of
  // the form costs less than the bound on that ellipse.
  virtual double pair_cost_bound(std::size_t, double, double) const { return -kInfiniteCost; }
  // The BEV quadratic form of pair_cost_bound: positive definite, or zero for a bound that does
  // not depend on the offset. Default: the Euclidean distance's.
  virtual BevForm pair_cost_form(std::size_t) const { return {}; }
};

}  // namespace motbench
