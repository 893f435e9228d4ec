#pragma once
// The first-person interaction mask of a subgoal: for every pixel, the 3D argument mask
// gathered at each of the 50 depth-bin depths along the pixel's ray (b x 0.1 m, deeper than
// 0.5 m: b = 6..49), summed, clamped to [0, 1] and normalised by its maximum over the
// image; times the semantic match (the argument class's probability in the segmentation,
// normalised by its maximum); above 0.3 the pixel is in the mask. The percept's depth is
// not used: every bin counts, as in the original.

#include <cstdint>
#include <vector>

#include "hlsm/core/camera.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

inline constexpr float kInteractionMaskThreshold = 0.3f;
inline constexpr double kInteractionMinDepth = 0.5;

// A width x height binary mask (1 = interact), empty of ones when nothing matches (or the
// class is out of range). `argument_mask` holds kNumVoxels values in [0, 1] in
// VoxelMap::index order; throws std::invalid_argument on a wrong size or a segmentation
// that is not width x height.
std::vector<std::uint8_t> interaction_mask(const std::vector<float>& argument_mask,
                                           const Percept& percept, int argument_class,
                                           const CameraPose& camera,
                                           const CameraIntrinsics& intrinsics = {});

}  // namespace hlsm
