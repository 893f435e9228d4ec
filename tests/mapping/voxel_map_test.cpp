// The observation model against hand-computed geometry.

#include "hlsm/mapping/voxel_map.h"

#include <gtest/gtest.h>

#include "hlsm/mapping/pose_tracker.h"

#include "percept_fixtures.h"

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;

using testing::level_camera;

// Every pixel sees a wall plane at forward distance `distance`, class `cls`.
Percept wall_percept(float distance, int cls) {
  return Percept::from_labels(std::vector<float>(kW * kH, distance), std::vector<int>(kW * kH, cls),
                              kW, kH);
}

TEST(VoxelMap, GridConstants) {
  int x = 0;
  int y = 0;
  int z = 0;
  // The start's floor cell is the centre voxel at z-level 0.
  ASSERT_TRUE(VoxelMap::voxel_of(Vec3(0.0, 0.0, 0.0), &x, &y, &z));
  EXPECT_EQ(x, 30);
  EXPECT_EQ(y, 30);
  EXPECT_EQ(z, 0);
  EXPECT_TRUE(VoxelMap::voxel_center(30, 30, 0).isApprox(Vec3(0.0, 0.0, 0.0)));
  EXPECT_FALSE(VoxelMap::voxel_of(Vec3(8.0, 0.0, 0.0), &x, &y, &z));
  EXPECT_FALSE(VoxelMap::voxel_of(Vec3(0.0, 0.0, 2.5), &x, &y, &z));
}

TEST(VoxelMap, AWallAtAKnownDistanceFillsTheExpectedVoxels) {
  VoxelMap map;
  const int wall = class_index("Wall");
  map.update(wall_percept(2.0f, wall), level_camera());
  // Points at x = 2.0 m land in voxel column x = floor((2.0 + 7.625) / 0.25) = 38.
  // Over +-30 degrees, y and height span +-1.155 m around the camera: heights 0.42-2.73,
  // so z-levels 2..9 (z-level 9 tops out at 2.375 m).
  for (int z = 2; z < kMapZ; ++z) {
    EXPECT_FLOAT_EQ(map.value(38, 30, z, wall), 1.0f) << z;
    EXPECT_EQ(map.occupancy(38, 30, z), 1.0f) << z;
  }
  EXPECT_EQ(map.value(38, 30, 1, wall), 0.0f);
  EXPECT_EQ(map.value(37, 30, 5, wall), 0.0f);
  EXPECT_EQ(map.value(39, 30, 5, wall), 0.0f);
  // Lateral extent: pixel centres reach y = +-149.5 / 259.8 * 2 = +-1.151 m -> voxels 25..35.
  EXPECT_FLOAT_EQ(map.value(38, 25, 5, wall), 1.0f);
  EXPECT_FLOAT_EQ(map.value(38, 35, 5, wall), 1.0f);
  EXPECT_EQ(map.value(38, 24, 5, wall), 0.0f);
  EXPECT_EQ(map.value(38, 36, 5, wall), 0.0f);
  // Rows 0..45 see the wall above 2.375 m, the top of the grid: 46 x 300 points fall out.
  EXPECT_EQ(map.last_points(), kW * kH - 46 * kW);
}

TEST(VoxelMap, AVoxelBehindAnObstacleStaysUnobserved) {
  VoxelMap map;
  map.update(wall_percept(2.0f, class_index("Wall")), level_camera());
  // In front of the wall (free space) and the wall itself: observed; behind it: not.
  EXPECT_TRUE(map.observed(34, 30, 6));   // x = 1.0 m
  EXPECT_TRUE(map.observed(38, 30, 6));   // the wall's voxel, x = 1.875 m centre
  EXPECT_FALSE(map.observed(40, 30, 6));  // x = 2.375 m: behind
  EXPECT_FALSE(map.observed(45, 30, 6));
  // Outside the field of view: behind the camera.
  EXPECT_FALSE(map.observed(25, 30, 6));
}

TEST(VoxelMap, AccumulationKeepsWhatIsOutOfViewAndOverwritesWhatIsInView) {
  VoxelMap map;
  const int wall = class_index("Wall");
  const int fridge = class_index("Fridge");
  map.update(wall_percept(2.0f, wall), level_camera());
  // Turn around: the wall ahead is out of view and stays.
  CameraPose back = level_camera();
  back.yaw = M_PI;
  map.update(wall_percept(1.5f, fridge), back);
  EXPECT_FLOAT_EQ(map.value(38, 30, 5, wall), 1.0f);
  EXPECT_FLOAT_EQ(map.value(24, 30, 5, fridge), 1.0f);  // x = -1.5 m -> voxel 24
  // Look ahead again: the wall moved to 3 m; its old voxels, now seen empty, are cleared.
  map.update(wall_percept(3.0f, wall), level_camera());
  EXPECT_EQ(map.value(38, 30, 5, wall), 0.0f);
  EXPECT_EQ(map.occupancy(38, 30, 5), 0.0f);
  EXPECT_FLOAT_EQ(map.value(42, 30, 5, wall), 1.0f);
  EXPECT_FLOAT_EQ(map.value(24, 30, 5, fridge), 1.0f);  // behind: kept
  EXPECT_TRUE(map.observed(38, 30, 5));
}

TEST(VoxelMap, UntrustedAndNearPixelsAreNotProjected) {
  VoxelMap map;
  Percept p = wall_percept(2.0f, class_index("Wall"));
  std::fill(p.trusted.begin(), p.trusted.end(), 0);
  map.update(p, level_camera());
  EXPECT_EQ(map.last_points(), 0);
  map.update(wall_percept(0.6f, class_index("Wall")), level_camera());  // under 0.7 m
  EXPECT_EQ(map.last_points(), 0);
}

TEST(VoxelMap, FewPointsAreNotOccupiedButKeepTheirClass) {
  VoxelMap map;
  const int apple = class_index("Apple");
  std::vector<float> depth(kW * kH, 0.0f);
  std::vector<int> labels(kW * kH, -1);
  for (int i = 0; i < 5; ++i) {  // 5 pixels of an apple 2 m ahead at the centre
    depth[150 * kW + 150 + i] = 2.0f;
    labels[150 * kW + 150 + i] = apple;
  }
  map.update(Percept::from_labels(depth, labels, kW, kH), level_camera());
  int x = 0;
  int y = 0;
  int z = 0;
  ASSERT_TRUE(VoxelMap::voxel_of(level_camera().to_map(Vec3(0.0, 0.0, 2.0)), &x, &y, &z));
  EXPECT_FLOAT_EQ(map.value(x, y, z, apple), 1.0f);
  EXPECT_EQ(map.occupancy(x, y, z), 0.0f);
  EXPECT_TRUE(map.observed(x, y, z));  // by its data, though depth elsewhere is 0
}

TEST(VoxelMap, AffordancesSumTheirClassLists) {
  VoxelMap map;
  map.update(wall_percept(2.0f, class_index("Fridge")), level_camera());
  const auto a = map.affordances();
  auto at = [&a](int c, int x, int y) {
    return a[(static_cast<std::size_t>(c) * kMapX + x) * kMapY + y];
  };
  EXPECT_EQ(at(0, 38, 30), 1.0f);  // observed
  EXPECT_EQ(at(1, 38, 30), 1.0f);  // obstacle (occupied)
  EXPECT_EQ(at(3, 38, 30), 1.0f);  // receptacle: Fridge
  EXPECT_EQ(at(5, 38, 30), 1.0f);  // openable: Fridge
  EXPECT_EQ(at(2, 38, 30), 0.0f);  // pickable
  EXPECT_EQ(at(6, 38, 30), 0.0f);  // ground
  EXPECT_EQ(at(0, 45, 30), 0.0f);  // behind the fridge: unobserved
}

TEST(Inventory, PickupTakesTheClassUnderTheMaskOnlyWhenEmpty) {
  Inventory inventory;
  const Percept p = wall_percept(1.0f, class_index("Apple"));
  std::vector<std::uint8_t> mask(kW * kH, 1);
  inventory.pickup(p, mask);
  EXPECT_EQ(inventory.classes[class_index("Apple")], 1.0f);
  inventory.pickup(wall_percept(1.0f, class_index("Mug")), mask);
  EXPECT_EQ(inventory.classes[class_index("Mug")], 0.0f);
  inventory.put();
  EXPECT_TRUE(inventory.empty());
}

TEST(PoseTracker, DeadReckonsOnlySuccessfulActions) {
  PoseTracker t;
  EXPECT_EQ(t.pitch_degrees(), 30);
  t.update(ActionType::kMoveAhead, true);
  t.update(ActionType::kRotateLeft, true);
  t.update(ActionType::kMoveAhead, true);
  t.update(ActionType::kMoveAhead, false);  // blocked: no change
  t.update(ActionType::kLookDown, true);
  EXPECT_EQ(t.x_cells(), 1);
  EXPECT_EQ(t.y_cells(), 1);  // left of the start
  EXPECT_EQ(t.yaw_quarters(), 1);
  EXPECT_EQ(t.pitch_degrees(), 45);
  const CameraPose c = t.camera();
  EXPECT_TRUE(c.position.isApprox(Vec3(0.25, 0.25, 1.576)));
  EXPECT_NEAR(c.yaw, M_PI / 2, 1e-12);
  t.update(ActionType::kRotateRight, true);
  t.update(ActionType::kRotateRight, true);
  EXPECT_EQ(t.yaw_quarters(), 3);
}

TEST(CameraPose, AxesFollowTheMapFrame) {
  CameraPose c = level_camera();
  // Forward is +x, right is -y, down is -z.
  EXPECT_TRUE(c.to_map(Vec3(0, 0, 1)).isApprox(Vec3(1, 0, 1.576)));
  EXPECT_TRUE(c.to_map(Vec3(1, 0, 0)).isApprox(Vec3(0, -1, 1.576)));
  EXPECT_TRUE(c.to_map(Vec3(0, 1, 0)).isApprox(Vec3(0, 0, 0.576)));
  c.pitch = M_PI / 6;  // 30 degrees down
  const Vec3 f = c.to_map(Vec3(0, 0, 1)) - c.position;
  EXPECT_NEAR(f.z(), -0.5, 1e-12);
  EXPECT_TRUE(c.to_camera(c.to_map(Vec3(0.3, -0.2, 2.0))).isApprox(Vec3(0.3, -0.2, 2.0)));
}

}  // namespace
}  // namespace hlsm
