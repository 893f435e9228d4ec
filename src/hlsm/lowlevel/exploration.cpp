#include "hlsm/lowlevel/exploration.h"

#include <algorithm>
#include <array>

#include "hlsm/core/ontology.h"

namespace hlsm {

namespace {

// Occupied voxels over z 0..3 (the floor and the space an agent passes through).
constexpr int kGroundLevels = 4;
constexpr float kDilationThreshold = 0.5f;

// Zero-padded 3x3 sum of a [x][y] map at (x, y).
float sum3x3(const std::vector<float>& m, int x, int y) {
  float s = 0.0f;
  for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, kMapX - 1); ++nx) {
    for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, kMapY - 1); ++ny) {
      s += m[cell_index(nx, ny)];
    }
  }
  return s;
}

}  // namespace

std::vector<float> exploration_candidates(const VoxelMap& map) {
  const int floor_cls = class_index("Floor");
  // Every wall-like structural class, and doors, as in the original's list.
  const std::array<int, 3> wall_cls = {class_index("Wall"), class_index("StandardWallSize"),
                                       class_index("Door")};

  // Per column: Floor max over z, wall max over z and classes, observed anywhere, and the
  // occupancy over the ground levels.
  std::vector<float> floor(kGridCells, 0.0f);
  std::vector<float> wall(kGridCells, 0.0f);
  std::vector<float> unobserved(kGridCells, 1.0f);
  std::vector<float> ground_occupancy(kGridCells, 0.0f);
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      const int i = cell_index(x, y);
      for (int z = 0; z < kMapZ; ++z) {
        const float* v = map.values(x, y, z);
        floor[i] = std::max(floor[i], v[floor_cls]);
        for (const int w : wall_cls) {
          wall[i] = std::max(wall[i], v[w]);
        }
        if (map.observed(x, y, z)) {
          unobserved[i] = 0.0f;
        }
        if (z < kGroundLevels) {
          ground_occupancy[i] += map.occupancy(x, y, z);
        }
      }
    }
  }

  std::vector<float> mask(kGridCells, 0.0f);
  bool any = false;
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      const int i = cell_index(x, y);
      if (floor[i] > kExplorationFloorThreshold && sum3x3(unobserved, x, y) > kDilationThreshold &&
          !(sum3x3(wall, x, y) > kDilationThreshold)) {
        mask[i] = 1.0f;
        any = true;
      }
    }
  }
  if (!any) {
    // No observed-floor boundary: any free floor cell (one occupied ground voxel).
    for (int i = 0; i < kGridCells; ++i) {
      mask[i] = ground_occupancy[i] == 1.0f ? 1.0f : 0.0f;
    }
  }
  return mask;
}

std::optional<Cell> sample_exploration_goal(const VoxelMap& map, Rng& rng) {
  const std::vector<float> mask = exploration_candidates(map);
  std::vector<int> candidates;
  for (int i = 0; i < kGridCells; ++i) {
    if (mask[i] > 0.0f) {
      candidates.push_back(i);
    }
  }
  if (candidates.empty()) {
    return std::nullopt;
  }
  const int i = candidates[rng.uniform_int(static_cast<int>(candidates.size()))];
  return Cell{i / kMapY, i % kMapY};
}

}  // namespace hlsm
