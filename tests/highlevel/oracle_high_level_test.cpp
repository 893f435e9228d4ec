// The oracle high level: the expert's interaction steps in order, each repeated until it
// passes, then Stop; argument masks from the agent's own map near the target's box.

#include "hlsm/highlevel/oracle_high_level.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/ontology.h"

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;

// The agent starts at THOR (1, 0.901, -2) facing rotation 90 (THOR +x): the floor is at
// THOR y = 0.901 + 0.675 - 1.576 = 0, map +x is THOR +x and map +y (left) is THOR +z, so
// map (mx, my, mz) is THOR (1 + mx, mz, -2 + my).
const MapFrame kFrame(1.0, 0.901, -2.0, 90);

Vec3 thor_of_map(double mx, double my, double mz) {
  return {1.0 + mx, mz, -2.0 + my};
}

// A small box around the map point (2, 0, 1.5), the centre of voxel (38, 30, 6).
OrientedBox box_at_voxel_38_30_6() {
  return OrientedBox::axis_aligned(thor_of_map(2.0, 0.0, 1.5), Vec3(0.01, 0.01, 0.01));
}

// A level camera at the start looking along map +x at a plane 2 m ahead, every pixel of
// class `cls`: it fills voxels x = 38, y 25..35, z 2..9 with that class (see
// voxel_map_test.cpp).
VoxelMap map_with_plane_ahead(int cls) {
  VoxelMap map;
  CameraPose camera;
  camera.position = Vec3(0.0, 0.0, 1.576);
  camera.yaw = 0.0;
  camera.pitch = 0.0;
  map.update(Percept::from_labels(std::vector<float>(kW * kH, 2.0f), std::vector<int>(kW * kH, cls),
                                  kW, kH),
             camera);
  return map;
}

std::vector<OracleStep> two_steps() {
  OracleStep pickup;
  pickup.type = SubgoalType::kPickup;
  pickup.argument_class = class_index("Apple");
  pickup.target_box = box_at_voxel_38_30_6();
  OracleStep put;
  put.type = SubgoalType::kPut;
  put.argument_class = class_index("Fridge");
  put.target_box = OrientedBox::axis_aligned(thor_of_map(-3.0, 1.0, 0.5), Vec3(0.3, 0.5, 0.3));
  return {pickup, put};
}

TEST(OracleHighLevel, TheFrameConversionIsTheOneComputedByHand) {
  EXPECT_TRUE(kFrame.to_thor(Vec3(2.0, 0.0, 1.5)).isApprox(Vec3(3.0, 1.5, -2.0), 1e-12));
  EXPECT_TRUE(kFrame.to_map(Vec3(1.0, 0.0, -1.0)).isApprox(Vec3(0.0, 1.0, 0.0), 1e-12));
  EXPECT_TRUE(VoxelMap::voxel_center(38, 30, 6).isApprox(Vec3(2.0, 0.0, 1.5), 1e-12));
}

TEST(OracleHighLevel, GivesTheStepsInOrderEachUntilItPassesThenStop) {
  OracleHighLevel oracle(two_steps(), kFrame);
  VoxelMap map;
  HighLevelInput input{&map, nullptr, nullptr};
  Rng rng(1);
  EXPECT_EQ(oracle.steps_total(), 2);

  Subgoal s = oracle.next(input, rng);
  EXPECT_EQ(s.type, SubgoalType::kPickup);
  EXPECT_EQ(s.argument_class, class_index("Apple"));
  EXPECT_TRUE(s.argument_mask.empty());  // the map holds nothing yet
  // Asked again without an outcome, or after a failure: the same step.
  EXPECT_EQ(oracle.next(input, rng).type, SubgoalType::kPickup);
  oracle.finished(s, false);
  EXPECT_EQ(oracle.steps_done(), 0);
  s = oracle.next(input, rng);
  EXPECT_EQ(s.type, SubgoalType::kPickup);
  EXPECT_EQ(s.argument_class, class_index("Apple"));

  oracle.finished(s, true);
  EXPECT_EQ(oracle.steps_done(), 1);
  s = oracle.next(input, rng);
  EXPECT_EQ(s.type, SubgoalType::kPut);
  EXPECT_EQ(s.argument_class, class_index("Fridge"));
  oracle.finished(s, false);
  EXPECT_EQ(oracle.next(input, rng).type, SubgoalType::kPut);

  oracle.finished(s, true);
  EXPECT_EQ(oracle.steps_done(), 2);
  s = oracle.next(input, rng);
  EXPECT_EQ(s.type, SubgoalType::kStop);
  EXPECT_EQ(s.argument_class, -1);
  EXPECT_TRUE(s.argument_mask.empty());
  oracle.finished(s, true);  // nothing left to count
  EXPECT_EQ(oracle.steps_done(), 2);
  EXPECT_EQ(oracle.next(input, rng).type, SubgoalType::kStop);
}

TEST(OracleHighLevel, ArgumentMaskIsEmptyWhileTheMapHoldsNothingOfTheClassNearTheBox) {
  OracleHighLevel oracle(two_steps(), kFrame);
  Subgoal pickup;
  pickup.type = SubgoalType::kPickup;
  pickup.argument_class = class_index("Apple");
  // An empty map; a map with another class at the box; the class, but far from the box.
  EXPECT_TRUE(oracle.argument_mask(pickup, VoxelMap()).empty());
  EXPECT_TRUE(oracle.argument_mask(pickup, map_with_plane_ahead(class_index("Mug"))).empty());
  std::vector<OracleStep> far = two_steps();
  far[0].target_box = OrientedBox::axis_aligned(thor_of_map(-2.0, 0.0, 1.5), Vec3(0.2, 0.2, 0.2));
  OracleHighLevel far_oracle(far, kFrame);
  EXPECT_TRUE(far_oracle.argument_mask(pickup, map_with_plane_ahead(class_index("Apple"))).empty());
  // Stop has no mask, whatever the map holds.
  Subgoal stop;
  EXPECT_TRUE(oracle.argument_mask(stop, map_with_plane_ahead(class_index("Apple"))).empty());
}

TEST(OracleHighLevel, ArgumentMaskIsOneOnTheBoxAndLessWithinHalfAMetre) {
  const int apple = class_index("Apple");
  const VoxelMap map = map_with_plane_ahead(apple);
  ASSERT_FLOAT_EQ(map.value(38, 30, 6, apple), 1.0f);
  OracleHighLevel oracle(two_steps(), kFrame);
  Subgoal pickup;
  pickup.type = SubgoalType::kPickup;
  pickup.argument_class = apple;
  const std::vector<float> mask = oracle.argument_mask(pickup, map);
  ASSERT_EQ(mask.size(), static_cast<std::size_t>(kNumVoxels));

  // The box (half extent 0.01 m) sits at the centre of voxel (38, 30, 6), in the plane of
  // Apple voxels x = 38. A neighbour in the plane, (dy, dz) cells away, is
  // hypot(max(0, 0.25|dy| - 0.01), max(0, 0.25|dz| - 0.01)) from the box:
  //   (0, 0): 0 -> overlapping (<= 0.22): 1.0
  //   (1, 0): 0.24, (1, 1): 0.34, (2, 0): 0.49 -> near (<= 0.5): 0.4
  //   (2, 1): 0.55, (3, 0): 0.74 -> outside: 0
  auto at = [&mask](int y, int z) { return mask[VoxelMap::index(38, y, z)]; };
  EXPECT_EQ(at(30, 6), 1.0f);
  const float near = OracleHighLevel::kNearVoxelWeight;
  for (const auto& [dy, dz] : std::vector<std::pair<int, int>>{{1, 0},
                                                               {-1, 0},
                                                               {0, 1},
                                                               {0, -1},
                                                               {1, 1},
                                                               {1, -1},
                                                               {-1, 1},
                                                               {-1, -1},
                                                               {2, 0},
                                                               {-2, 0},
                                                               {0, 2},
                                                               {0, -2}}) {
    EXPECT_EQ(at(30 + dy, 6 + dz), near) << dy << "," << dz;
  }
  EXPECT_EQ(at(32, 7), 0.0f);
  EXPECT_EQ(at(31, 8), 0.0f);
  EXPECT_EQ(at(33, 6), 0.0f);
  EXPECT_EQ(at(30, 9), 0.0f);
  // Nothing else anywhere: 1 voxel at 1.0 and 12 at kNearVoxelWeight.
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1.0f), 1);
  EXPECT_EQ(std::count(mask.begin(), mask.end(), near), 12);
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 0.0f), kNumVoxels - 13);

  // next() carries the same mask.
  HighLevelInput input{&map, nullptr, nullptr};
  Rng rng(1);
  EXPECT_EQ(oracle.next(input, rng).argument_mask, mask);
}

TEST(OracleHighLevel, AFullSizeBoxGetsFullWeightOnEveryVoxelItOverlaps) {
  // A box 0.1 m thick along map x (THOR x), 0.5 m wide along map y (THOR z) and 0.5 m high,
  // centred on voxel (38, 30, 6): it contains the voxel centres y -0.25..0.25 and heights
  // 1.25..1.75, 3 x 3 voxels of the plane.
  const int apple = class_index("Apple");
  const VoxelMap map = map_with_plane_ahead(apple);
  std::vector<OracleStep> steps = two_steps();
  steps[0].target_box =
      OrientedBox::axis_aligned(thor_of_map(2.0, 0.0, 1.5), Vec3(0.05, 0.25, 0.25));
  OracleHighLevel oracle(steps, kFrame);
  Subgoal pickup;
  pickup.type = SubgoalType::kPickup;
  pickup.argument_class = apple;
  const std::vector<float> mask = oracle.argument_mask(pickup, map);
  ASSERT_EQ(mask.size(), static_cast<std::size_t>(kNumVoxels));
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dz = -1; dz <= 1; ++dz) {
      EXPECT_EQ(mask[VoxelMap::index(38, 30 + dy, 6 + dz)], 1.0f) << dy << "," << dz;
    }
  }
  // One cell beyond the box's edge: 0.25 m from it; 0.22 m is the overlap reach.
  EXPECT_EQ(mask[VoxelMap::index(38, 32, 6)], OracleHighLevel::kNearVoxelWeight);
  EXPECT_EQ(mask[VoxelMap::index(38, 30, 8)], OracleHighLevel::kNearVoxelWeight);
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1.0f), 9);
}

}  // namespace
}  // namespace hlsm
