#pragma once
// CandidatePairs: which (track, detection) pairs an association computes a cost for — every
// pair, the pairs inside the similarity's centre-distance gate (a sweep over detections sorted
// by x), or each track's cheapest pairs only (the cells of a BEV grid inside growing ellipses
// of the similarity's per-pair bound), for an assigner whose result they determine
// (Assigner::takes_cheapest_first, the global greedy).
//
// Why the cheapest pairs suffice: the global greedy takes pairs by ascending (cost, detection,
// track). Give each track a list that holds every pair cheaper than some bound and none at or
// above it. If every track whose list left pairs out is matched, the greedy on the lists and on
// all pairs agree step for step: a left-out pair comes after its track's whole list, so its
// track is already matched when the full greedy reaches it. A track whose list was cut and
// that went unmatched gets a longer list, and the greedy runs again (ClassTracker::associate).

#include <cstddef>
#include <span>
#include <vector>

#include "core/data/sequence.hpp"
#include "trackers/association/assigner.hpp"
#include "trackers/similarity/similarity.hpp"
#include "trackers/track.hpp"

namespace motbench {

class CandidatePairs {
 public:
  // Every pair (with its full_cost when `all_pairs`, else only the admissible ones) or, with
  // `gate`, the admissible pairs inside the gate; sorted by (track, detection).
  void collect(const Similarity& similarity, std::span<const Track* const> tracks,
               std::span<const Detection> detections, bool gate, bool all_pairs,
               std::vector<PairCost>& out);

  // Whether collect_cheapest can serve this association: the similarity bounds its costs by
  // distance, has no detection gate, and every centre is finite.
  bool can_collect_cheapest(const Similarity& similarity, std::span<const Track* const> tracks,
                            std::span<const Detection> detections) const;

  // Builds the BEV grid of the detections for the collect_cheapest calls that follow.
  void index(std::span<const Detection> detections);

  // Appends to `out`, for every track t with wanted[t] > 0, its admissible pairs cheaper than
  // the pair cost bound on an ellipse of its pair_cost_form (Similarity), the ellipse widened
  // level by level until that holds at least wanted[t] pairs or every admissible pair; cut[t]
  // = 1 when pairs may have been left out (0 for the tracks not searched). Needs
  // index(detections) first.
  void collect_cheapest(const Similarity& similarity, std::span<const Track* const> tracks,
                        std::span<const int> wanted, std::vector<PairCost>& out,
                        std::vector<char>& cut);

 private:
  struct Ellipses;
  // One track's search; appends its pairs and returns whether some may have been left out.
  bool collect_track(const Similarity& similarity, int t, const Box& box, int wanted,
                     std::vector<PairCost>& out);
  // Visits the cells not yet visited that meet the ellipse {form <= level} within the gate.
  void visit_ellipse(const Ellipses& e, double level);
  // Visits the cells [i_lo, i_hi] of row j, those not yet visited.
  void visit_row(long long j, long long i_lo, long long i_hi);
  void visit_cell(long long c);

  // Gate sweep: detection indices sorted by x.
  std::vector<int> by_x_;
  // BEV grid: cells of side cell_ from (x0_, y0_), nx_ by ny_; the detections of cell c are
  // cell_detections_[cell_start_[c] .. cell_start_[c + 1]).
  std::span<const Detection> detections_;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  long long nx_ = 0, ny_ = 0;
  std::vector<int> cell_start_, cell_detections_;
  // One track's visited cells: per row of the grid the columns [lo, hi] (rows row_lo_ ..
  // row_hi_ hold a track's spans; the others are stale), and how many cells in all.
  struct Span {
    long long lo = 0, hi = -1;
  };
  std::vector<Span> spans_;
  long long row_lo_ = 0, row_hi_ = -1, visited_cells_ = 0;
  // The track searched: its index, BEV centre and gate, and the similarity's max_cost.
  struct Searched {
    const Similarity* similarity = nullptr;
    int t = 0;
    double x = 0, y = 0, gate = 0, max_cost = 0;
  };
  Searched searched_;
  // One track's detections seen so far: the lower bound on the pair's cost from its offset
  // (Similarity::pair_cost_bound) and, once computed, its cost.
  struct Seen {
    int detection = 0;
    double least = 0, cost = 0;
    bool known = false;
  };
  std::vector<Seen> seen_;
};

}  // namespace motbench
