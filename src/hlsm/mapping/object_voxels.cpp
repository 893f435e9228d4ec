#include "hlsm/mapping/object_voxels.h"

#include <algorithm>
#include <cmath>

namespace hlsm {

std::vector<int> class_voxels_near_box(const VoxelMap& map, const MapFrame& frame,
                                       const OrientedBox& box, int cls, double reach_limit) {
  std::vector<int> voxels;
  if (cls < 0 || cls >= kNumClasses) {
    return voxels;
  }
  const Vec3 c = frame.to_map(box.center);
  const double reach = box.half_extents.norm() + reach_limit;
  int x0 = 0;
  int y0 = 0;
  int z0 = 0;
  VoxelMap::voxel_of(c, &x0, &y0, &z0);
  const int n = static_cast<int>(std::ceil(reach / kVoxelSize)) + 1;
  for (int x = std::max(0, x0 - n); x <= std::min(kMapX - 1, x0 + n); ++x) {
    for (int y = std::max(0, y0 - n); y <= std::min(kMapY - 1, y0 + n); ++y) {
      for (int z = 0; z < kMapZ; ++z) {
        if (map.value(x, y, z, cls) > kObjectVoxelThreshold &&
            box.distance(frame.to_thor(VoxelMap::voxel_center(x, y, z))) <= reach_limit) {
          voxels.push_back(VoxelMap::index(x, y, z));
        }
      }
    }
  }
  return voxels;
}

}  // namespace hlsm
