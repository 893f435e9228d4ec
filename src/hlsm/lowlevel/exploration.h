#pragma once
// Explore's goal positions: floor cells on the boundary of what has been observed, away
// from walls and doors: Floor (max over z) x dilate3x3(unobserved) x not dilate3x3(Wall,
// Door). If no cell qualifies, cells whose occupancy over z 0..3 sums to exactly 1 (a free
// floor cell). One cell is sampled uniformly.
//
// As in the original (valtsblukis/hlsm, lgp/models/alfred/handcoded_skills/explore_skill.py):
// a column is unobserved when none of its voxels (any z) is observed; the walls are Wall,
// StandardWallSize and Door, max over z and classes; a dilation is a zero-padded 3x3 sum
// > 0.5, so cells outside the grid count as observed and wall-free. Our choice: the Floor
// value (max over z) counts when > 0.5, so the mask is binary and the sampling uniform,
// where the original weights cells by that value (the same for 0/1 segmentation). Unlike
// the original, an empty fallback yields no goal rather than a uniform draw over the grid.

#include <optional>
#include <vector>

#include "hlsm/core/random.h"
#include "hlsm/lowlevel/grid.h"

namespace hlsm {

inline constexpr float kExplorationFloorThreshold = 0.5f;

// The candidate mask ([x][y], 0 or 1) described above, fallback applied when empty.
std::vector<float> exploration_candidates(const VoxelMap& map);
// One candidate cell, or nothing if there is none.
std::optional<Cell> sample_exploration_goal(const VoxelMap& map, Rng& rng);

}  // namespace hlsm
