#pragma once
// Assigner: the fourth pipeline stage — chooses which admissible (track, detection) pairs are
// matched, each track and each detection at most once (Hungarian, greedy, ...).

#include <span>
#include <vector>

#include "core/data/sequence.hpp"
#include "trackers/track.hpp"

namespace motbench {

// A candidate pair with its cost; indices into AssociationProblem::tracks / detections.
struct PairCost {
  int track = 0;
  int detection = 0;
  double cost = 0;
};

struct Match {
  int track = 0;
  int detection = 0;
};

struct AssociationProblem {
  std::span<const Track* const> tracks;
  std::span<const Detection> detections;
  // Candidate pairs in no particular order, each pair at most once. Only admissible pairs
  // (cost <= max_cost) unless the assigner asked for all pairs (needs_all_pairs()).
  std::span<const PairCost> pairs;
  double max_cost = 0;
};

class Assigner {
 public:
  virtual ~Assigner() = default;
  // Fills `matches` (cleared first) with admissible pairs only, in a deterministic order.
  // Non-const: implementations keep their work buffers between frames.
  virtual void assign(const AssociationProblem& problem, std::vector<Match>& matches) = 0;
  // True when the solver must see every pair's true cost, admissible or not (AB3DMOT solves
  // the Hungarian on the full matrix and only then drops pairs beyond the threshold).
  virtual bool needs_all_pairs() const { return false; }
  // True when pairs are taken by ascending (cost, detection, track), first come first served
  // (the global greedy): then a matched track's pairs beyond its cheapest do not change the
  // result, and the candidates can be each track's cheapest pairs
  // (trackers/similarity/candidate_pairs.hpp).
  virtual bool takes_cheapest_first() const { return false; }
};

}  // namespace motbench
