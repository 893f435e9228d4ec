// Shape calibration: the turns and moves applied to movable references (on the real data:
// shape_calibration_integration_test.cpp).

#include "hlsm/sim/assets/shape_calibration.h"

#include <gtest/gtest.h>

#include "hlsm/sim/scene/scene_asset.h"

namespace hlsm {
namespace {

SceneAsset one_knife_and_one_apple() {
  SceneAsset asset;
  MovableReference knife;
  knife.object_type = "Knife";
  knife.pivot_to_center = Vec3(0.1, 0.02, 0.0);
  asset.movables.push_back(knife);
  MovableReference apple;
  apple.object_type = "Apple";
  apple.pivot_to_center = Vec3(0.0, 0.04, 0.0);
  asset.movables.push_back(apple);
  return asset;
}

TEST(TurnMovables, TurnsOnlyTheNamedTypesAboutTheVertical) {
  SceneAsset asset = one_knife_and_one_apple();
  turn_movables(&asset, {{"Knife", 1}});
  const MovableReference& knife = asset.movables[0];
  // A quarter turn of yaw takes +x to -z (AI2-THOR: 90 faces +x, so +x turns to -z).
  EXPECT_NEAR(knife.pivot_to_center.x(), 0.0, 1e-12);
  EXPECT_NEAR(knife.pivot_to_center.y(), 0.02, 1e-12);
  EXPECT_NEAR(knife.pivot_to_center.z(), -0.1, 1e-12);
  EXPECT_TRUE(knife.local_axes.col(0).isApprox(Vec3(0.0, 0.0, -1.0)));
  EXPECT_TRUE(asset.movables[1].local_axes.isApprox(Mat3::Identity()));
}

TEST(MoveMovables, ScalesTheReachAndLifts) {
  SceneAsset asset = one_knife_and_one_apple();
  move_movables(&asset, {{"Knife", {-0.5, -0.01, 1.0, 1.0}}});
  EXPECT_TRUE(asset.movables[0].pivot_to_center.isApprox(Vec3(-0.05, 0.01, 0.0)));
  EXPECT_TRUE(asset.movables[1].pivot_to_center.isApprox(Vec3(0.0, 0.04, 0.0)));
}

TEST(MoveMovables, SlimsTheTwoSmallerHalfExtents) {
  EXPECT_TRUE(slimmed(Vec3(0.02, 0.15, 0.01), 0.5).isApprox(Vec3(0.01, 0.15, 0.005)));
  SceneAsset asset = one_knife_and_one_apple();
  asset.movables[0].half_extents = Vec3(0.12, 0.01, 0.02);
  move_movables(&asset, {{"Knife", {1.0, 0.0, 0.5, 1.0}}});
  EXPECT_TRUE(asset.movables[0].half_extents.isApprox(Vec3(0.12, 0.005, 0.01)));
}

TEST(MoveMovables, MakesItLowerWithItsBottomWhereItWas) {
  // A box standing on y = 0, 0.2 high, and the same lying with its height along its x axis.
  OrientedBox box = OrientedBox::axis_aligned(Vec3(0.0, 0.1, 0.0), Vec3(0.05, 0.1, 0.03));
  OrientedBox low = statured(box, 0.7);
  EXPECT_TRUE(low.half_extents.isApprox(Vec3(0.05, 0.07, 0.03)));
  EXPECT_NEAR(low.center.y() - low.half_extents.y(), 0.0, 1e-12);
  box.axes << 0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0;  // local x points down
  box.half_extents = Vec3(0.1, 0.05, 0.03);
  low = statured(box, 0.5);
  EXPECT_TRUE(low.half_extents.isApprox(Vec3(0.05, 0.05, 0.03)));
  EXPECT_NEAR(low.center.y(), 0.05, 1e-12);
  SceneAsset asset = one_knife_and_one_apple();
  asset.movables[1].half_extents = Vec3(0.04, 0.04, 0.04);
  move_movables(&asset, {{"Apple", {1.0, 0.0, 1.0, 0.5}}});
  EXPECT_TRUE(asset.movables[1].half_extents.isApprox(Vec3(0.04, 0.02, 0.04)));
  EXPECT_TRUE(asset.movables[1].pivot_to_center.isApprox(Vec3(0.0, 0.02, 0.0)));
}

TEST(LoweredTop, KeepsTheBottomAndTakesTheShareOffTheTop) {
  const OrientedBox box = OrientedBox::axis_aligned(Vec3(0.0, 0.8, 0.0), Vec3(0.2, 0.1, 0.3));
  const OrientedBox low = lowered_top(box, 0.8);
  EXPECT_NEAR(low.min_y(), 0.7, 1e-12);
  EXPECT_NEAR(low.max_y(), 0.74, 1e-12);
  EXPECT_EQ(low.half_extents.x(), 0.2);
  EXPECT_EQ(low.half_extents.z(), 0.3);
}

}  // namespace
}  // namespace hlsm
