#pragma once
// BevForm: a quadratic form of a BEV offset, the shape of a similarity's per-pair lower bound
// (Similarity::pair_cost_form) whose ellipses the cheapest-pairs search visits.

namespace motbench {

// xx dx² + 2 xy dx dy + yy dy².
struct BevForm {
  double xx = 1, xy = 0, yy = 1;
};

}  // namespace motbench
