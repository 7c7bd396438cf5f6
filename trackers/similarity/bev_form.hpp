#pragma once
// BevForm: a quadratic form of a BEV offset, the shape of a similarity's per-pair lower bound
// (Similarity::pair_cost_form) whose ellipses the cheapest-pairs search visits.

#include <cmath>

namespace motbench {

// xx dx² + 2 xy dx dy + yy dy².
struct BevForm {
  double xx = 1, xy = 0, yy = 1;
};

// The larger (sign +1) or smaller (sign -1) eigenvalue of the form's symmetric 2 x 2 matrix.
inline double eigenvalue(const BevForm& f, double sign) {
  return (f.xx + f.yy) / 2 + sign * std::sqrt((f.xx - f.yy) * (f.xx - f.yy) / 4 + f.xy * f.xy);
}

}  // namespace motbench
