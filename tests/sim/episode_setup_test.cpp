#include "hlsm/sim/episode_setup.h"

#include <string>

#include <gtest/gtest.h>

#include "scene_fixture.h"

namespace hlsm {
namespace {

using testing::kApple;
using testing::kFridge;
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

// An apple that starts in the sink; the plan takes it from the sink, puts it in the fridge
// and takes it from the fridge again.
Trajectory apple_in_the_sink() {
  Trajectory t;
  t.scene.floor_plan = "FloorPlan7";
  t.scene.scene_num = 7;
  ObjectPose apple;
  apple.object_name = "Apple_0a1b2c3d";
  apple.position = {0.15, 0.95, 0.9};
  t.scene.object_poses.push_back(apple);
  t.high_pddl.push_back(pickup_from(kApple, "SinkBasin", Vec3(0.0, 0.9, -1.0)));
  t.high_pddl.push_back(pickup_from(kApple, "Fridge", Vec3(1.1, 0.0, 0.0)));
  return t;
}

// The plan's first pickup of an object says where it starts; a later one where the expert
// had put it, which must not move it there at the start.
TEST(EpisodeSetup, OnlyTheFirstPickupOfAnObjectSetsWhereItStarts) {
  const SceneAsset asset = testing::kitchen_asset();
  const World world = make_episode_world(asset, apple_in_the_sink());
  const int apple = world.find(kApple);
  ASSERT_GE(apple, 0);
  EXPECT_EQ(world.objects()[apple].parent, world.find(kSinkBasin));

  Trajectory from_the_fridge = apple_in_the_sink();
  std::swap(from_the_fridge.high_pddl[0], from_the_fridge.high_pddl[1]);
  const World other = make_episode_world(asset, from_the_fridge);
  EXPECT_EQ(other.objects()[other.find(kApple)].parent, other.find(kFridge));
}

}  // namespace
}  // namespace hlsm
