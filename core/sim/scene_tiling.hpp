#pragma once
// Scenes side by side: independent sequences laid next to each other across the ego's view, so
// that a scene holds K times the objects at the density of one — what a cost-per-row scaling
// measurement needs (more objects in one field of view would also multiply the pairs per row).

#include <vector>

#include "core/data/sequence.hpp"

namespace motbench::sim {

// One sequence of `tiles[0]`'s name, timestamps and ego poses; tile k's ground truth and
// detections are moved by k * spacing along +y of the ego frame (alpha recomputed for the new
// position) and its track ids follow those of the tiles before it. Radar summaries keep their
// radial velocities, so a Doppler tracker sees far tiles' values unchanged (their line of sight
// moved): tiles are for timing. Every tile must have the same frames and detection sources;
// spacing > 0.
Sequence tile_side_by_side(std::vector<Sequence> tiles, double spacing);

}  // namespace motbench::sim
