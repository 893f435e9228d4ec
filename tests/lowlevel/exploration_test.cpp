// Explore's goal positions on voxel maps built from synthetic frames of a floor and a wall.

#include "hlsm/lowlevel/exploration.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;
constexpr double kMaxDepth = 5.0;

// The start's camera, pitched 30 degrees down, turned `yaw` left.
CameraPose camera(double yaw) {
  CameraPose c;
  c.position = Vec3(0.0, 0.0, 1.576);
  c.yaw = yaw;
  c.pitch = M_PI / 6.0;
  return c;
}

// A raised horizontal surface (a shelf top) at height z over x in [x0, x1], every y.
struct Shelf {
  double z = 0.0;
  double x0 = 0.0;
  double x1 = 0.0;
  int cls = -1;
};

// A frame of a floor plane z = 0 labelled `floor_cls`, optionally a wall plane x = `wall_x`
// labelled `wall_cls` and a shelf (nearest hit wins; beyond 5 m nothing is seen).
Percept frame(const CameraPose& cam, int floor_cls, std::optional<double> wall_x = {},
              int wall_cls = -1, std::optional<Shelf> shelf = {}) {
  const CameraIntrinsics k;
  const Mat3 r = cam.rotation();
  std::vector<float> depth(kW * kH, 0.0f);
  std::vector<int> labels(kW * kH, -1);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      // Camera-frame ray with unit forward component: its length t is the depth.
      const Vec3 ray = r * Vec3((u + 0.5 - k.cx) / k.focal, (v + 0.5 - k.cy) / k.focal, 1.0);
      double t = kMaxDepth + 1.0;
      int cls = -1;
      if (ray.z() < 0.0) {
        t = cam.position.z() / -ray.z();
        cls = floor_cls;
      }
      if (wall_x && ray.x() > 0.0 && (*wall_x - cam.position.x()) / ray.x() < t) {
        t = (*wall_x - cam.position.x()) / ray.x();
        cls = wall_cls;
      }
      if (shelf && ray.z() < 0.0) {
        const double ts = (cam.position.z() - shelf->z) / -ray.z();
        const double xs = cam.position.x() + ts * ray.x();
        if (ts < t && xs >= shelf->x0 && xs <= shelf->x1) {
          t = ts;
          cls = shelf->cls;
        }
      }
      if (t <= kMaxDepth) {
        depth[v * kW + u] = static_cast<float>(t);
        labels[v * kW + u] = cls;
      }
    }
  }
  return Percept::from_labels(depth, labels, kW, kH);
}

float at(const std::vector<float>& m, int x, int y) {
  return m[cell_index(x, y)];
}

bool column_observed(const VoxelMap& map, int x, int y) {
  for (int z = 0; z < kMapZ; ++z) {
    if (map.observed(x, y, z)) {
      return true;
    }
  }
  return false;
}

float column_max(const VoxelMap& map, int x, int y, int cls) {
  float m = 0.0f;
  for (int z = 0; z < kMapZ; ++z) {
    m = std::max(m, map.value(x, y, z, cls));
  }
  return m;
}

// Whether some cell of the 3x3 neighbourhood of (x, y), inside the grid, passes `pred`.
template <typename Pred>
bool any_neighbour(int x, int y, Pred pred) {
  for (int nx = x - 1; nx <= x + 1; ++nx) {
    for (int ny = y - 1; ny <= y + 1; ++ny) {
      if (in_grid(nx, ny) && pred(nx, ny)) {
        return true;
      }
    }
  }
  return false;
}

int count(const std::vector<float>& mask) {
  return static_cast<int>(std::count(mask.begin(), mask.end(), 1.0f));
}

TEST(Exploration, CandidatesAreFloorNextToUnobservedAndAwayFromWalls) {
  const int floor = class_index("Floor");
  for (const char* wall_name : {"Wall", "StandardWallSize", "Door"}) {
    const int wall = class_index(wall_name);
    VoxelMap map;
    // Looking ahead at a wall 2.5 m away, then to the left over open floor.
    map.update(frame(camera(0.0), floor, 2.5, wall), camera(0.0));
    map.update(frame(camera(M_PI / 2), floor), camera(M_PI / 2));
    const std::vector<float> mask = exploration_candidates(map);
    ASSERT_EQ(mask.size(), static_cast<std::size_t>(kGridCells));
    ASSERT_GT(count(mask), 10) << wall_name;
    int checked = 0;
    for (int x = 0; x < kMapX; ++x) {
      for (int y = 0; y < kMapY; ++y) {
        const bool is_floor = column_max(map, x, y, floor) > 0.5f;
        const bool near_unobserved =
            any_neighbour(x, y, [&](int nx, int ny) { return !column_observed(map, nx, ny); });
        const bool near_wall =
            any_neighbour(x, y, [&](int nx, int ny) { return column_max(map, nx, ny, wall) > 0; });
        const float expected = is_floor && near_unobserved && !near_wall ? 1.0f : 0.0f;
        EXPECT_EQ(at(mask, x, y), expected) << wall_name << " " << x << "," << y;
        checked += is_floor && near_unobserved && near_wall;
      }
    }
    // The wall did exclude some floor on the boundary (the floor along its foot).
    EXPECT_GT(checked, 0) << wall_name;
    // The wall at x = 2.5 m is column 40; floor beside it is not a candidate, floor at the
    // far edge of the left view (y = 5 m, column 50) is.
    EXPECT_GT(column_max(map, 40, 30, wall), 0.5f) << wall_name;
    EXPECT_EQ(at(mask, 39, 30), 0.0f) << wall_name;
    bool far_left = false;
    for (int x = 25; x <= 35; ++x) {
      far_left = far_left || at(mask, x, 49) == 1.0f || at(mask, x, 50) == 1.0f;
    }
    EXPECT_TRUE(far_left) << wall_name;
  }
}

TEST(Exploration, SameSeedSameGoalAndGoalsAreCandidates) {
  const int floor = class_index("Floor");
  VoxelMap map;
  map.update(frame(camera(0.0), floor), camera(0.0));
  const std::vector<float> mask = exploration_candidates(map);
  ASSERT_GT(count(mask), 10);
  Rng a(7);
  Rng b(7);
  std::set<std::pair<int, int>> seen;
  for (int i = 0; i < 20; ++i) {
    const std::optional<Cell> ga = sample_exploration_goal(map, a);
    const std::optional<Cell> gb = sample_exploration_goal(map, b);
    ASSERT_TRUE(ga.has_value());
    ASSERT_TRUE(gb.has_value());
    EXPECT_EQ(*ga, *gb);
    EXPECT_EQ(at(mask, ga->x, ga->y), 1.0f);
    seen.insert({ga->x, ga->y});
  }
  // Uniform over many candidates: 20 draws are not all the same cell.
  EXPECT_GT(seen.size(), 5u);
}

TEST(Exploration, FallsBackToFreeFloorWhenThereIsNoBoundary) {
  // The ground is a Rug, not Floor: no floor boundary, so any cell with exactly one
  // occupied voxel over z 0..3 qualifies. A shelf top 0.6 m up (z-level 2) hides the rug
  // under it, so its columns too have exactly one occupied voxel there.
  const int rug = class_index("Rug");
  const Shelf shelf{0.6, 0.9, 2.25, class_index("Shelf")};
  VoxelMap map;
  map.update(frame(camera(0.0), rug, {}, -1, shelf), camera(0.0));
  const std::vector<float> mask = exploration_candidates(map);
  ASSERT_GT(count(mask), 10);
  // Column x = 38 (1.875-2.125 m) is under the shelf: occupied at z-level 2 only.
  EXPECT_EQ(map.occupancy(38, 30, 2), 1.0f);
  EXPECT_EQ(map.occupancy(38, 30, 0), 0.0f);
  EXPECT_EQ(at(mask, 38, 30), 1.0f);
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      float occupied = 0.0f;
      for (int z = 0; z < 4; ++z) {
        occupied += map.occupancy(x, y, z);
      }
      EXPECT_EQ(at(mask, x, y), occupied == 1.0f ? 1.0f : 0.0f) << x << "," << y;
    }
  }
  Rng rng(3);
  const std::optional<Cell> goal = sample_exploration_goal(map, rng);
  ASSERT_TRUE(goal.has_value());
  EXPECT_EQ(at(mask, goal->x, goal->y), 1.0f);
}

TEST(Exploration, AnEmptyMapHasNoGoal) {
  VoxelMap map;
  EXPECT_EQ(count(exploration_candidates(map)), 0);
  Rng rng(1);
  EXPECT_FALSE(sample_exploration_goal(map, rng).has_value());
}

}  // namespace
}  // namespace hlsm
