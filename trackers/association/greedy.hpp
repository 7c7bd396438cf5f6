#pragma once
// Greedy assigners on the admissible pairs (core/assign/greedy_assignment):
//   "greedy"                  global: all pairs by ascending cost, first come first served
//                             (AB3DMOT, Chiu); ties by (detection, track) index.
//   "detection_order_greedy"  each detection in input order takes its cheapest free track
//                             (CenterPoint, CasTrack).

#include <memory>

#include "core/assign/greedy_assignment.hpp"
#include "trackers/association/assigner.hpp"
#include "trackers/config/config_node.hpp"

namespace motbench {

class GreedyAssigner : public Assigner {
 public:
  explicit GreedyAssigner(bool detection_order) : detection_order_(detection_order) {}

  void assign(const AssociationProblem& problem, std::vector<Match>& matches) override;
  bool takes_cheapest_first() const override { return !detection_order_; }

 private:
  bool detection_order_;
  std::vector<AssignmentPair> pairs_, sorted_;
  std::vector<int> row_to_col_;
  std::vector<char> taken_;
};

std::unique_ptr<Assigner> make_greedy_assigner(const ConfigNode& node);
std::unique_ptr<Assigner> make_detection_order_greedy_assigner(const ConfigNode& node);

}  // namespace motbench
