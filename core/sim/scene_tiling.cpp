#include "core/sim/scene_tiling.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/sim/scenario.hpp"

namespace motbench::sim {
namespace {

template <class Object>
void shift(Object& o, double dy) {
  o.box.y += dy;
  o.alpha = observation_angle(o.box);
}

}  // namespace

Sequence tile_side_by_side(std::vector<Sequence> tiles, double spacing) {
  if (tiles.empty() || !(spacing > 0))
    throw std::invalid_argument("tile_side_by_side: no tiles or spacing <= 0");
  Sequence out = std::move(tiles[0]);
  int next_id = 0;
  for (const auto& frame : out.ground_truth)
    for (const GroundTruthObject& g : frame) next_id = std::max(next_id, g.track_id + 1);
  for (std::size_t k = 1; k < tiles.size(); ++k) {
    Sequence& tile = tiles[k];
    if (tile.num_frames() != out.num_frames() || tile.detections.size() != out.detections.size())
      throw std::invalid_argument("tile_side_by_side: tiles differ in frames or sources");
    const double dy = static_cast<double>(k) * spacing;
    const int id_offset = next_id;
    for (std::size_t f = 0; f < out.num_frames(); ++f) {
      for (GroundTruthObject& g : tile.ground_truth[f]) {
        shift(g, dy);
        if (g.track_id >= 0) g.track_id += id_offset;
        next_id = std::max(next_id, g.track_id + 1);
        out.ground_truth[f].push_back(std::move(g));
      }
      for (auto& [source, frames] : tile.detections) {
        auto& target = out.detections.at(source)[f];
        for (Detection& d : frames[f]) {
          shift(d, dy);
          target.push_back(std::move(d));
        }
      }
    }
  }
  return out;
}

}  // namespace motbench::sim
