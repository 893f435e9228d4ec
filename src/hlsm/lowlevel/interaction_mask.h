#pragma once
// The first-person interaction mask of a subgoal (hlsm_reference.md §4): for every pixel,
// the 3D argument mask gathered at each of the 50 depth-bin depths along the pixel's ray
// (from 0.5 m), summed, clamped to [0, 1] and normalised by its maximum; times the semantic
// match (the argument class's probability in the segmentation, normalised); above 0.3 the
// pixel is in the mask.

#include <cstdint>
#include <vector>

#include "hlsm/core/camera.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

inline constexpr float kInteractionMaskThreshold = 0.3f;
inline constexpr double kInteractionMinDepth = 0.5;

// A width x height binary mask (1 = interact), empty of ones when nothing matches.
// `argument_mask` holds kNumVoxels values in VoxelMap::index order.
std::vector<std::uint8_t> interaction_mask(const std::vector<float>& argument_mask,
                                           const Percept& percept, int argument_class,
                                           const CameraPose& camera,
                                           const CameraIntrinsics& intrinsics = {});

}  // namespace hlsm
