#include "trackers/life/life_cycle_factory.hpp"

#include "trackers/config/component_table.hpp"
#include "trackers/life/confidence_life_cycle.hpp"
#include "trackers/life/count_life_cycle.hpp"
#include "trackers/life/track_score_life_cycle.hpp"
#include "trackers/life/two_stage_life_cycle.hpp"

namespace motbench {

std::unique_ptr<LifeCycle> make_life_cycle(const ConfigNode& node) {
  static constexpr ComponentMaker<LifeCycle> kTable[] = {
      {"count", &make_count_life_cycle},
      {"two_stage", &make_two_stage_life_cycle},
      {"confidence", &make_confidence_life_cycle},
      {"track_score", &make_track_score_life_cycle},
  };
  return make_component(kTable, "life-cycle", node);
}

}  // namespace motbench
