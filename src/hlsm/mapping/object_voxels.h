#pragma once
// The voxels of the map that hold an object: those of its class (value > 0.5) within
// 0.5 m of its true box. The oracle high level's argument mask is made of them, and the
// map replay's target_recall asks whether there is any.

#include <vector>

#include "hlsm/core/frames.h"
#include "hlsm/core/geometry.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

inline constexpr double kObjectVoxelReach = 0.5;
inline constexpr float kObjectVoxelThreshold = 0.5f;
// The centre of a 0.25 m voxel that overlaps a box is within half its diagonal (0.217 m).
inline constexpr double kOverlappingVoxelReach = 0.22;

// Voxel indices (VoxelMap::index); `box` is in AI2-THOR's frame, related to the map by
// `frame`; `reach` is how far from the box a voxel centre may be.
std::vector<int> class_voxels_near_box(const VoxelMap& map, const MapFrame& frame,
                                       const OrientedBox& box, int cls,
                                       double reach = kObjectVoxelReach);

}  // namespace hlsm
