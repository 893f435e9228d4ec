#include "hlsm/sim/world/episode_setup.h"

#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "hlsm/core/object_id.h"

#include "scene_fixture.h"

namespace hlsm {
namespace {

using testing::kSinkBasin;

// A PickupObject of the expert plan, its receptacle given at `at` (metres).
HighPddl pickup_from(const std::string& object, const std::string& type, const Vec3& at) {
  HighPddl h;
  h.planner_action.action = "PickupObject";
  h.planner_action.object_id = object;
  CoordinateObject c;
  c.type = type;
  c.box = {at.x() / 0.25, at.x() / 0.25, at.z() / 0.25,
           at.z() / 0.25, at.y() / 0.25, at.y() / 0.25};
  h.planner_action.coordinate_receptacle_object = c;
  return h;
}

// An apple posed in the sink's basin; the plan claims it is taken from the fridge.
const std::string kAppleInTheSink = format_object_id("Apple", 0.0, 0.72, -1.0);

Trajectory apple_in_the_sink() {
  Trajectory t;
  t.scene.floor_plan = "FloorPlan7";
  t.scene.scene_num = 7;
  ObjectPose apple;
  apple.object_name = "Apple_0a1b2c3d";
  apple.position = {0.0, 0.72, -1.0};
  t.scene.object_poses.push_back(apple);
  t.high_pddl.push_back(pickup_from(kAppleInTheSink, "Fridge", Vec3(1.1, 0.0, 0.0)));
  LowAction pickup;
  pickup.api_action.action = "PickupObject";
  pickup.api_action.object_id = kAppleInTheSink;
  t.low_actions.push_back(pickup);
  return t;
}

// What an object starts in comes from its pose and the receptacles' geometry, whatever the
// plan records: the initial world is the same with the plan removed.
TEST(EpisodeSetup, TheInitialWorldComesFromTheSceneRecordAlone) {
  const SceneAsset asset = testing::kitchen_asset();
  const Trajectory with_plan = apple_in_the_sink();
  const World world = make_episode_world(asset, with_plan);
  const int apple = world.find(kAppleInTheSink);
  ASSERT_GE(apple, 0);
  EXPECT_EQ(world.objects()[apple].parent, world.find(kSinkBasin));

  Trajectory without_plan = with_plan;
  without_plan.high_pddl.clear();
  without_plan.low_actions.clear();
  EXPECT_EQ(make_episode_world(asset, without_plan).to_json(), world.to_json());
  EXPECT_EQ(make_episode_world(asset, with_plan.scene).to_json(), world.to_json());
}

// The plan's ids resolve to the world's objects when the actions are taken: an id a few
// millimetres from the one formatted from the pose names the same apple.
TEST(EpisodeSetup, APlansIdResolvesToTheObjectOfItsTypeNearestIt) {
  const SceneAsset asset = testing::kitchen_asset();
  const World world = make_episode_world(asset, apple_in_the_sink());
  const int apple = world.find(kAppleInTheSink);
  ASSERT_GE(apple, 0);
  const std::string near = format_object_id("Apple", 0.012, 0.72, -1.0);
  EXPECT_EQ(world.find(near), -1);
  EXPECT_EQ(world.resolve(near), apple);
  EXPECT_EQ(world.resolve(format_object_id("Apple", 5.0, 0.72, -1.0)), -1);   // beyond reach
  EXPECT_EQ(world.resolve(format_object_id("Tomato", 0.0, 0.72, -1.0)), -1);  // no tomato
}

// A closed container holds what lies inside it: an apple sunk 2 cm into the top of the
// fridge's box (its bottom inside, its centre above) is not in the fridge, and one inside
// is.
TEST(EpisodeSetup, AClosedContainerHoldsWhatLiesInsideItNotWhatDipsIntoIt) {
  const SceneAsset asset = testing::kitchen_asset();
  const auto parent_at = [&](double y) {
    Trajectory t;
    t.scene.floor_plan = "FloorPlan7";
    t.scene.scene_num = 7;
    ObjectPose apple;
    apple.object_name = "Apple_0a1b2c3d";
    apple.position = {1.1, y, 0.0};
    t.scene.object_poses.push_back(apple);
    const World world = make_episode_world(asset, t);
    const int index = world.find(format_object_id("Apple", 1.1, y, 0.0));
    return world.objects()[index].parent;
  };
  const World world(asset);
  EXPECT_EQ(parent_at(1.78), -1);  // the fridge's top is at 1.8 m
  EXPECT_EQ(parent_at(1.0), world.find(testing::kFridge));
}

// Knives posed a few centimetres over the counter (top at 0.9 m): a type whose reference
// settles comes down onto it; one that does not, or one floating higher (on something
// else), stays where its pose puts it.
TEST(EpisodeSetup, ASettlingTypeComesDownOntoWhatItStartsOn) {
  SceneAsset asset = testing::kitchen_asset();
  MovableReference knife;
  knife.object_type = "Knife";
  knife.position = {0.3, 0.93, 0.9};
  knife.half_extents = {0.1, 0.01, 0.02};
  knife.pivot_to_center = {0.0, 0.0, 0.0};
  knife.flags.pickupable = true;
  asset.movables.push_back(knife);
  Trajectory t;
  t.scene.floor_plan = "FloorPlan7";
  t.scene.scene_num = 7;
  ObjectPose low;
  low.object_name = "Knife_0a1b2c3d";
  low.position = {0.3, 0.93, 0.9};  // its box's bottom 2 cm over the counter
  ObjectPose high = low;
  high.position = {-0.3, 0.99, 0.9};  // 8 cm over it
  t.scene.object_poses = {low, high};
  const auto bottoms = [&](bool settles) {
    asset.movables.back().settles = settles;
    const World world = make_episode_world(asset, t);
    const auto bottom = [&](double x) {
      for (const SimObject& o : world.objects()) {
        if (o.type == "Knife" && std::abs(o.box.center.x() - x) < 1e-9) {
          return o.box.min_y();
        }
      }
      return -1.0;
    };
    return std::pair<double, double>{bottom(0.3), bottom(-0.3)};
  };
  const auto [settled_low, settled_high] = bottoms(true);
  EXPECT_NEAR(settled_low, 0.9, 0.002);
  EXPECT_NEAR(settled_high, 0.98, 1e-9);
  const auto [unsettled_low, unsettled_high] = bottoms(false);
  EXPECT_NEAR(unsettled_low, 0.92, 1e-9);
  EXPECT_NEAR(unsettled_high, 0.98, 1e-9);
}

}  // namespace
}  // namespace hlsm
