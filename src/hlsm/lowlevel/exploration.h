#pragma once
// Explore's goal positions (hlsm_reference.md §4): floor cells on the boundary of what has
// been observed, away from walls and doors: Floor (max over z) x dilate3x3(unobserved) x
// not dilate3x3(Wall, Door). If no cell qualifies, cells whose occupancy over z 0..3 sums
// to exactly 1 (a free floor cell). One cell is sampled uniformly.

#include <optional>
#include <vector>

#include "hlsm/core/random.h"
#include "hlsm/lowlevel/grid.h"

namespace hlsm {

// The candidate mask ([x][y], 0 or 1) described above, fallback applied when empty.
std::vector<float> exploration_candidates(const VoxelMap& map);
// One candidate cell, or nothing if there is none.
std::optional<Cell> sample_exploration_goal(const VoxelMap& map, Rng& rng);

}  // namespace hlsm
