#pragma once
// The 61x61 floor-plan grid the low-level controller plans on: the voxel map's x-y cells,
// stored [x][y] like the affordance channels. Headings count quarter turns left from the
// map's +x (the agent's starting heading): 0 = +x, 1 = +y, 2 = -x, 3 = -y.

#include <array>

#include "hlsm/mapping/pose_tracker.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

inline constexpr int kGridCells = kMapX * kMapY;
// The start's cell: the map origin puts the agent's start at the centre.
inline constexpr int kStartCell = kMapX / 2;

struct Cell {
  int x = 0;
  int y = 0;

  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
  bool operator<(const Cell& o) const { return x != o.x ? x < o.x : y < o.y; }
};

inline bool in_grid(int x, int y) {
  return x >= 0 && x < kMapX && y >= 0 && y < kMapY;
}
inline int cell_index(int x, int y) {
  return x * kMapY + y;
}
inline int cell_index(const Cell& c) {
  return cell_index(c.x, c.y);
}

// One grid step along a heading.
inline constexpr std::array<int, 4> kHeadingDx = {1, 0, -1, 0};
inline constexpr std::array<int, 4> kHeadingDy = {0, 1, 0, -1};

// The agent's cell from its dead-reckoned pose.
inline Cell agent_cell(const PoseTracker& pose) {
  return {pose.x_cells() + kStartCell, pose.y_cells() + kStartCell};
}

}  // namespace hlsm
