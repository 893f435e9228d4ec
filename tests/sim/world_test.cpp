#include "hlsm/sim/world/world.h"

#include <algorithm>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hlsm/alfred/goal_conditions.h"
#include "hlsm/sim/scene/receptacle_rules.h"

#include "scene_fixture.h"

namespace hlsm {
namespace {

using ::testing::HasSubstr;
using namespace hlsm::testing;  // NOLINT: the kitchen's ids

bool has(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

#define EXPECT_FAILS(result, expected_reason)                              \
  do {                                                                     \
    const StepResult r_ = (result);                                        \
    EXPECT_FALSE(r_.success);                                              \
    EXPECT_EQ(r_.reason, (expected_reason))                                \
        << "got " << failure_reason_name(r_.reason) << ": " << r_.message; \
    EXPECT_FALSE(r_.message.empty());                                      \
  } while (false)

#define EXPECT_OK(result)                                                            \
  do {                                                                               \
    const StepResult r_ = (result);                                                  \
    EXPECT_TRUE(r_.success) << failure_reason_name(r_.reason) << ": " << r_.message; \
    EXPECT_EQ(r_.reason, FailureReason::kNone);                                      \
  } while (false)

class WorldTest : public ::testing::Test {
 protected:
  WorldTest() : world_(kitchen_asset()) {
    add_kitchen_movables(&world_);
    world_.set_agent(agent_at());
  }

  int index(const std::string& id) const {
    const int i = world_.find(id);
    EXPECT_GE(i, 0) << id;
    return i;
  }
  const SimObject& object(const std::string& id) const { return world_.objects()[index(id)]; }
  bool visible(const std::string& id) const { return world_.is_visible(index(id)); }

  StepResult act(ActionType type, const std::string& id) {
    return world_.step(Action::with_object(type, id));
  }
  StepResult nav(ActionType type) { return world_.step(Action::navigation(type)); }
  // Turns the agent in place (rotation is tested on its own).
  void face(int rotation) {
    AgentState agent = world_.agent();
    agent.rotation = rotation;
    world_.set_agent(agent);
  }
  // Picks up the apple, turns to `container`, opens it and puts the apple in.
  void put_apple_into(const std::string& container, int rotation) {
    EXPECT_OK(act(ActionType::kPickupObject, kApple));
    face(rotation);
    EXPECT_OK(act(ActionType::kOpenObject, container));
    EXPECT_OK(act(ActionType::kPutObject, container));
  }

  // Picks up `id` (from the counter the agent faces), puts it into the sink basin behind
  // and turns back.
  void put_into_the_sink(const std::string& id) {
    const int start = world_.agent().rotation;
    EXPECT_OK(act(ActionType::kPickupObject, id));
    face(180);
    EXPECT_OK(act(ActionType::kPutObject, kSinkBasin));
    face(start);
  }

  // Slices the apple, made longer along z so that its slices' faces look along z, puts the
  // knife down and gives the id of its `k`-th slice.
  std::string slice_a_long_apple(int k) {
    world_.mutable_object(index(kApple)).box.half_extents = Vec3(0.04, 0.05, 0.06);
    EXPECT_OK(act(ActionType::kPickupObject, kKnife));
    EXPECT_OK(act(ActionType::kSliceObject, kApple));
    EXPECT_OK(act(ActionType::kPutObject, kCounter));
    return kApple + "|AppleSliced_" + std::to_string(k);
  }

  const WorldObject& snapshot_object(const WorldSnapshot& s, const std::string& id) const {
    const auto it = std::find_if(s.objects.begin(), s.objects.end(),
                                 [&](const WorldObject& o) { return o.object_id == id; });
    EXPECT_NE(it, s.objects.end()) << id;
    return *it;
  }

  World world_;
};

// --- set-up ----------------------------------------------------------------------------

TEST_F(WorldTest, BuildsStaticsFromTheAssetAndFindsById) {
  const SimObject& fridge = object(kFridge);
  EXPECT_TRUE(fridge.is_static);
  EXPECT_EQ(fridge.type, "Fridge");
  EXPECT_FALSE(fridge.is_open);
  EXPECT_TRUE(fridge.flags.openable);
  EXPECT_EQ(object(kSinkBasin).type, "SinkBasin");
  EXPECT_FALSE(object(kApple).is_static);
  EXPECT_EQ(world_.find("Apple|+09.00|+00.00|+00.00"), -1);
  EXPECT_TRUE(world_.navigable(0, 0));
  EXPECT_TRUE(world_.navigable(1, 0));
  EXPECT_FALSE(world_.navigable(0, 2));
  EXPECT_EQ(world_.held(), -1);
  EXPECT_TRUE(world_.heated().empty());
  EXPECT_TRUE(world_.cooled().empty());
  EXPECT_TRUE(world_.cleaned().empty());
}

TEST_F(WorldTest, SetParentRefusesCycles) {
  const int plate = index(kPlate);
  const int potato = index(kPotato);
  EXPECT_FALSE(world_.set_parent(plate, potato));
  EXPECT_FALSE(world_.set_parent(plate, plate));
  EXPECT_EQ(object(kPlate).parent, index(kCounter));
  EXPECT_EQ(world_.ancestors(potato), (std::vector<int>{plate, index(kCounter)}));
  const std::vector<int> on_counter = world_.contents(index(kCounter));
  EXPECT_NE(std::find(on_counter.begin(), on_counter.end(), potato), on_counter.end());
}

TEST_F(WorldTest, SeesWhatTheKitchenLayoutPromises) {
  for (const std::string& id :
       {kCounter, kApple, kPlate, kPotato, kKnife, kButterKnife, kPot, kStoveBurner}) {
    EXPECT_TRUE(visible(id)) << id << ": " << world_.explain_visibility(index(id));
  }
  EXPECT_FALSE(visible(kFridge));
  EXPECT_FALSE(visible(kMicrowave));
  face(90);
  EXPECT_TRUE(visible(kFridge)) << world_.explain_visibility(index(kFridge));
  EXPECT_FALSE(visible(kApple));
  face(180);
  for (const std::string& id : {kSinkBasin, kFaucet, kCup, kCabinet}) {
    EXPECT_TRUE(visible(id)) << id << ": " << world_.explain_visibility(index(id));
  }
  face(270);
  EXPECT_TRUE(visible(kMicrowave)) << world_.explain_visibility(index(kMicrowave));
}

// --- navigation ------------------------------------------------------------------------

TEST_F(WorldTest, MoveAheadStepsAQuarterMetreAlongTheFacingAxis) {
  EXPECT_OK(nav(ActionType::kMoveAhead));
  EXPECT_DOUBLE_EQ(world_.agent().x, 0.0);
  EXPECT_DOUBLE_EQ(world_.agent().z, 0.25);
  EXPECT_DOUBLE_EQ(world_.agent().y, 0.9);
  // (0, 2) is not navigable.
  EXPECT_FAILS(nav(ActionType::kMoveAhead), FailureReason::kBlocked);
  EXPECT_DOUBLE_EQ(world_.agent().z, 0.25);

  const struct {
    int rotation;
    double x;
    double z;
  } cases[] = {{90, 0.25, 0.0}, {180, 0.0, -0.25}, {270, -0.25, 0.0}};
  for (const auto& c : cases) {
    world_.set_agent(agent_at(c.rotation));
    EXPECT_OK(nav(ActionType::kMoveAhead));
    EXPECT_DOUBLE_EQ(world_.agent().x, c.x) << c.rotation;
    EXPECT_DOUBLE_EQ(world_.agent().z, c.z) << c.rotation;
    EXPECT_EQ(world_.agent().cell_x(), static_cast<int>(c.x / 0.25));
    EXPECT_FAILS(nav(ActionType::kMoveAhead), FailureReason::kBlocked);
    EXPECT_DOUBLE_EQ(world_.agent().x, c.x) << c.rotation;
    EXPECT_DOUBLE_EQ(world_.agent().z, c.z) << c.rotation;
  }
}

TEST_F(WorldTest, RotateTurnsByNinetyDegrees) {
  EXPECT_OK(nav(ActionType::kRotateRight));
  EXPECT_EQ(world_.agent().rotation, 90);
  EXPECT_OK(nav(ActionType::kRotateRight));
  EXPECT_EQ(world_.agent().rotation, 180);
  EXPECT_OK(nav(ActionType::kRotateRight));
  EXPECT_EQ(world_.agent().rotation, 270);
  EXPECT_OK(nav(ActionType::kRotateRight));
  EXPECT_EQ(world_.agent().rotation, 0);
  EXPECT_OK(nav(ActionType::kRotateLeft));
  EXPECT_EQ(world_.agent().rotation, 270);
  EXPECT_OK(nav(ActionType::kRotateLeft));
  EXPECT_EQ(world_.agent().rotation, 180);
  EXPECT_DOUBLE_EQ(world_.agent().x, 0.0);
  EXPECT_DOUBLE_EQ(world_.agent().z, 0.0);
  EXPECT_EQ(world_.agent().horizon, 30);
}

TEST_F(WorldTest, LookChangesHorizonByFifteenWithinLimits) {
  for (int expected : {15, 0, -15, -30}) {
    EXPECT_OK(nav(ActionType::kLookUp));
    EXPECT_EQ(world_.agent().horizon, expected);
  }
  EXPECT_FAILS(nav(ActionType::kLookUp), FailureReason::kHorizonLimit);
  EXPECT_EQ(world_.agent().horizon, -30);
  world_.set_agent(agent_at(0, 30));
  for (int expected : {45, 60}) {
    EXPECT_OK(nav(ActionType::kLookDown));
    EXPECT_EQ(world_.agent().horizon, expected);
  }
  EXPECT_FAILS(nav(ActionType::kLookDown), FailureReason::kHorizonLimit);
  EXPECT_EQ(world_.agent().horizon, 60);
  EXPECT_EQ(world_.agent().rotation, 0);
}

TEST(AgentState, CameraAxesFollowThorConventions) {
  AgentState agent = agent_at(0, 0);
  EXPECT_TRUE(agent.camera_position().isApprox(Vec3(0.0, 0.9 + kCameraHeight, 0.0)));
  EXPECT_TRUE(agent.camera_axes().col(2).isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE(agent.camera_axes().col(0).isApprox(Vec3(1, 0, 0)));
  agent.rotation = 90;
  EXPECT_TRUE(agent.camera_axes().col(2).isApprox(Vec3(1, 0, 0)));
  EXPECT_LT((agent.camera_axes().col(0) - Vec3(0, 0, -1)).norm(), 1e-9);
  agent.rotation = 0;
  agent.horizon = 30;  // looks down
  EXPECT_LT(agent.camera_axes().col(2).y(), 0.0);
  EXPECT_NEAR(agent.camera_axes().col(2).y(), -0.5, 1e-12);
}

// --- PickupObject ----------------------------------------------------------------------

TEST_F(WorldTest, PickupTakesAVisibleObject) {
  const StepResult r = act(ActionType::kPickupObject, kApple);
  EXPECT_OK(r);
  EXPECT_EQ(r.object_id, kApple);
  EXPECT_EQ(world_.held(), index(kApple));
  EXPECT_EQ(object(kApple).parent, -1);
  EXPECT_FALSE(visible(kApple));  // nothing held is visible
  const WorldSnapshot s = world_.snapshot();
  EXPECT_EQ(s.inventory, std::vector<std::string>{kApple});
  EXPECT_FALSE(has(snapshot_object(s, kCounter).receptacle_object_ids, kApple));
  EXPECT_TRUE(snapshot_object(s, kApple).parent_receptacles.empty());
}

TEST_F(WorldTest, PickupWithAFullHandFails) {
  EXPECT_OK(act(ActionType::kPickupObject, kApple));
  EXPECT_FAILS(act(ActionType::kPickupObject, kKnife), FailureReason::kHandFull);
  EXPECT_EQ(world_.held(), index(kApple));
  EXPECT_EQ(object(kKnife).parent, index(kCounter));
}

TEST_F(WorldTest, PickupOfAStaticFails) {
  EXPECT_FAILS(act(ActionType::kPickupObject, kCounter), FailureReason::kNotPickupable);
  face(90);
  EXPECT_FAILS(act(ActionType::kPickupObject, kFridge), FailureReason::kNotPickupable);
  EXPECT_EQ(world_.held(), -1);
}

TEST_F(WorldTest, PickupBeyondReachIsNotVisible) {
  // 1.65 m away horizontally, well inside the image.
  world_.set_agent(agent_at(0, 30, 0.0, -0.75));
  EXPECT_FALSE(visible(kApple));
  const StepResult r = act(ActionType::kPickupObject, kApple);
  EXPECT_FAILS(r, FailureReason::kNotVisible);
  EXPECT_THAT(r.message, HasSubstr(" 0 within 1.5 m"));
  EXPECT_EQ(world_.held(), -1);
}

TEST_F(WorldTest, ReachIsMeasuredHorizontally) {
  // A box on the floor 1.4 m ahead: its points are 1.4 m away horizontally (and farther
  // than 1.5 m from the camera), so it is within reach.
  const std::string id = thor_id("Book", 0.0, 0.05, 1.45);
  const int book = world_.add_object(
      make_movable(id, {0.0, 0.05, 1.45}, {0.05, 0.05, 0.02}, pickupable_flags()));
  AgentState agent = agent_at(0, 45);
  world_.set_agent(agent);
  const Vec3 to_camera = world_.objects()[book].box.center - agent.camera_position();
  ASSERT_GT(to_camera.norm(), 1.5);
  EXPECT_TRUE(world_.is_visible(book)) << world_.explain_visibility(book);
  EXPECT_OK(act(ActionType::kPickupObject, id));
}

TEST_F(WorldTest, PickupBehindTheAgentIsNotVisible) {
  face(180);
  EXPECT_FAILS(act(ActionType::kPickupObject, kApple), FailureReason::kNotVisible);
  EXPECT_EQ(world_.held(), -1);
}

TEST_F(WorldTest, PickupInsideAClosedFridgeNeedsItOpen) {
  face(90);
  EXPECT_TRUE(visible(kFridge));
  EXPECT_FALSE(visible(kTomato));
  const StepResult r = act(ActionType::kPickupObject, kTomato);
  EXPECT_FAILS(r, FailureReason::kNotVisible);
  EXPECT_THAT(r.message, HasSubstr("closed"));
  EXPECT_OK(act(ActionType::kOpenObject, kFridge));
  EXPECT_TRUE(object(kFridge).is_open);
  EXPECT_TRUE(visible(kTomato)) << world_.explain_visibility(index(kTomato));
  EXPECT_OK(act(ActionType::kPickupObject, kTomato));
  EXPECT_EQ(world_.held(), index(kTomato));
}

TEST_F(WorldTest, WhatRestsOnAPickedUpPlateComesAlong) {
  const int plate = index(kPlate);
  const int potato = index(kPotato);
  EXPECT_OK(act(ActionType::kPickupObject, kPlate));
  EXPECT_EQ(world_.held(), plate);
  EXPECT_EQ(object(kPlate).parent, -1);
  EXPECT_EQ(object(kPotato).parent, plate);
  EXPECT_EQ(world_.ancestors(potato), std::vector<int>{plate});
  EXPECT_EQ(world_.contents(plate), std::vector<int>{potato});
  EXPECT_FALSE(visible(kPotato));
  EXPECT_FAILS(act(ActionType::kSliceObject, kPotato), FailureReason::kNoKnife);
  const WorldSnapshot held = world_.snapshot();
  EXPECT_EQ(held.inventory, std::vector<std::string>{kPlate});
  EXPECT_FALSE(snapshot_object(held, kPotato).visible);
  EXPECT_FALSE(has(snapshot_object(held, kCounter).receptacle_object_ids, kPotato));
  EXPECT_TRUE(has(snapshot_object(held, kPlate).receptacle_object_ids, kPotato));

  // Put back down, the potato moves with the plate and is on the counter again.
  const Vec3 offset = object(kPotato).box.center - object(kPlate).box.center;
  EXPECT_OK(act(ActionType::kPutObject, kCounter));
  EXPECT_EQ(object(kPlate).parent, index(kCounter));
  EXPECT_TRUE((object(kPotato).box.center - object(kPlate).box.center).isApprox(offset));
  EXPECT_NEAR(object(kPlate).box.min_y(), object(kCounter).box.max_y(), 1e-9);
  EXPECT_TRUE(visible(kPotato));
  const WorldSnapshot put = world_.snapshot();
  EXPECT_TRUE(has(snapshot_object(put, kCounter).receptacle_object_ids, kPotato));
  EXPECT_EQ(snapshot_object(put, kPotato).parent_receptacles,
            (std::vector<std::string>{kPlate, kCounter}));
}

// --- PutObject -------------------------------------------------------------------------

TEST_F(WorldTest, PutWithAnEmptyHandFails) {
  EXPECT_FAILS(act(ActionType::kPutObject, kCounter), FailureReason::kHandEmpty);
}

TEST_F(WorldTest, PutOnANonReceptacleFails) {
  EXPECT_OK(act(ActionType::kPickupObject, kApple));
  EXPECT_FAILS(act(ActionType::kPutObject, kKnife), FailureReason::kNotReceptacle);
  EXPECT_EQ(world_.held(), index(kApple));
}

TEST_F(WorldTest, PutIntoAClosedFridgeFails) {
  EXPECT_OK(act(ActionType::kPickupObject, kApple));
  face(90);
  EXPECT_FAILS(act(ActionType::kPutObject, kFridge), FailureReason::kReceptacleClosed);
  EXPECT_EQ(world_.held(), index(kApple));
  EXPECT_OK(act(ActionType::kOpenObject, kFridge));
  EXPECT_OK(act(ActionType::kPutObject, kFridge));
  EXPECT_EQ(world_.held(), -1);
  EXPECT_EQ(object(kApple).parent, index(kFridge));
  EXPECT_TRUE(object(kFridge).box.contains(object(kApple).box.center));
  EXPECT_TRUE(visible(kApple));
  EXPECT_OK(act(ActionType::kCloseObject, kFridge));
  EXPECT_FALSE(visible(kApple));
}

TEST_F(WorldTest, WhatIsPutInAContainerSitsInItsMiddleOnTheCalibratedFloor) {
  // The mug the microwave holds goes first: what lies there moves the apple aside.
  face(270);
  EXPECT_OK(act(ActionType::kOpenObject, kMicrowave));
  EXPECT_OK(act(ActionType::kPickupObject, kMug));
  face(0);
  EXPECT_OK(act(ActionType::kPutObject, kCounter));
  EXPECT_OK(act(ActionType::kPickupObject, kApple));
  face(270);
  EXPECT_OK(act(ActionType::kPutObject, kMicrowave));
  const OrientedBox& m = object(kMicrowave).box;
  const OrientedBox& a = object(kApple).box;
  const Vec3 local = m.to_local(a.center);
  EXPECT_NEAR(local.x(), 0.0, 1e-9);
  EXPECT_NEAR(local.z(), 0.0, 1e-9);
  // The apple's bottom on the floor 0.10 m above the bottom of the microwave's box.
  EXPECT_NEAR(a.min_y(), m.min_y() + 0.10, 1e-9);
}

TEST_F(WorldTest, WhatIsPutWhereSomethingLiesGoesBesideItAtTheSameDepth) {
  // The microwave's mug stands in its middle, where the apple would go.
  put_apple_into(kMicrowave, 270);
  const OrientedBox& m = object(kMicrowave).box;
  const Vec3 apple = m.to_local(object(kApple).box.center);
  const Vec3 mug = m.to_local(object(kMug).box.center);
  // The agent faces -x: the apple keeps the mug's depth along x and moves along z, clear
  // of the mug's box but for the slack the box shapes allow.
  EXPECT_NEAR(apple.x(), mug.x(), 0.02);
  EXPECT_GE(std::abs(apple.z() - mug.z()), 0.05 + 0.04 - 0.02 - 1e-9);
  EXPECT_LE(std::abs(apple.z() - mug.z()), 0.05 + 0.04 + 0.02);
  EXPECT_TRUE(world_.in_camera_view(object(kApple).box.center));
}

TEST_F(WorldTest, WhatIsPutInAFridgeSitsOnAShelfBelowTheAgentInView) {
  put_apple_into(kFridge, 90);
  const OrientedBox& a = object(kApple).box;
  EXPECT_NEAR(a.min_y(), world_.agent().y - 0.18, 1e-9);
  EXPECT_TRUE(world_.in_camera_view(a.center));
}

TEST_F(WorldTest, WhatIsPutInACabinetRestsOnItsBottom) {
  put_apple_into(kCabinet, 180);
  EXPECT_NEAR(object(kApple).box.min_y(), object(kCabinet).box.min_y(), 1e-9);
}

// Where `id` comes to rest (its bottom centre, in the microwave's box frame) when put in
// the open microwave whose calibration `calibrate` sets.
Vec3 rest_in_microwave(const std::string& id, const std::function<void(StaticObject*)>& calibrate) {
  SceneAsset asset = hlsm::testing::kitchen_asset();
  const auto microwave =
      std::find_if(asset.objects.begin(), asset.objects.end(),
                   [](const StaticObject& o) { return o.object_id == kMicrowave; });
  EXPECT_NE(microwave, asset.objects.end());
  microwave->is_open = true;
  calibrate(&*microwave);
  World world(asset);
  hlsm::testing::add_kitchen_movables(&world);
  EXPECT_TRUE(world.step(Action::with_object(ActionType::kPickupObject, id)).success);
  AgentState agent = world.agent();
  agent.rotation = 270;
  world.set_agent(agent);
  EXPECT_TRUE(world.step(Action::with_object(ActionType::kPutObject, kMicrowave)).success);
  const SimObject& m = world.objects()[world.find(kMicrowave)];
  const SimObject& a = world.objects()[world.find(id)];
  return m.box.to_local(a.box.center - Vec3(0.0, a.box.center.y() - a.box.min_y(), 0.0));
}

TEST(WorldDropPoint, ACalibratedDropPointDecidesWhereThingsComeToRest) {
  const Vec3 bottom =
      rest_in_microwave(kApple, [](StaticObject* m) { m->drop_point = Vec3(0.05, -0.02, -0.04); });
  EXPECT_TRUE(bottom.isApprox(Vec3(0.05, -0.02, -0.04), 1e-9)) << bottom.transpose();
}

TEST(WorldDropPoint, AnObjectTypesOwnDropPointWinsForThatType) {
  const auto calibrate = [](StaticObject* m) {
    m->drop_point = Vec3(0.05, -0.02, -0.04);
    m->drop_points_by_type["Apple"] = Vec3(-0.06, 0.01, 0.03);
  };
  const Vec3 apple = rest_in_microwave(kApple, calibrate);
  EXPECT_TRUE(apple.isApprox(Vec3(-0.06, 0.01, 0.03), 1e-9)) << apple.transpose();
  const Vec3 plate = rest_in_microwave(kPlate, calibrate);
  EXPECT_NEAR(plate.x(), 0.05, 1e-9);
  EXPECT_NEAR(plate.z(), -0.04, 1e-9);
}

// Where the knife comes to rest on the counter (its centre, in the counter's box frame)
// when the counter's calibration is `drops` and the agent stands at the origin facing it.
Vec3 rest_on_counter(const std::vector<SurfaceDrop>& drops) {
  SceneAsset asset = hlsm::testing::kitchen_asset();
  asset.objects[0].surface_drops = drops;
  World world(asset);
  hlsm::testing::add_kitchen_movables(&world);
  EXPECT_TRUE(world.step(Action::with_object(ActionType::kPickupObject, kKnife)).success);
  EXPECT_TRUE(world.step(Action::with_object(ActionType::kPutObject, kCounter)).success);
  // The middle of the knife's edge nearest the agent, in the counter's frame.
  const OrientedBox& knife = world.objects()[world.find(kKnife)].box;
  const Vec3 facing = world.agent().forward();
  return world.objects()[world.find(kCounter)].box.to_local(
      knife.center - facing * knife.half_extent_along(facing));
}

// On a surface, the point calibrated for the pose the agent puts from and the object's
// type wins, then the pose's for any type; another pose or type leaves the rule's point.
// The point is where the object's edge nearest the agent lands, so a larger object's
// centre lies farther from the agent.
TEST(WorldDropPoint, ASurfacesDropPointForThePoseAndTypeDecidesWhereThingsLand) {
  const Vec3 rule = rest_on_counter({});
  const SurfaceDrop knife{0.0, 0.0, 0, 30, "Knife", Vec3(0.3, 0.0, 0.1)};
  const SurfaceDrop any{0.0, 0.0, 0, 30, "", Vec3(-0.2, 0.0, -0.1)};
  const Vec3 typed = rest_on_counter({any, knife});
  EXPECT_NEAR(typed.x(), 0.3, 1e-9);
  EXPECT_NEAR(typed.z(), 0.1, 1e-9);
  const Vec3 untyped = rest_on_counter({any});
  EXPECT_NEAR(untyped.x(), -0.2, 1e-9);
  EXPECT_NEAR(untyped.z(), -0.1, 1e-9);
  const SurfaceDrop elsewhere{0.25, 0.0, 0, 30, "Knife", Vec3(0.3, 0.0, 0.1)};
  const SurfaceDrop looking_down{0.0, 0.0, 0, 45, "Knife", Vec3(0.3, 0.0, 0.1)};
  const SurfaceDrop apple{0.0, 0.0, 0, 30, "Apple", Vec3(0.3, 0.0, 0.1)};
  EXPECT_TRUE(rest_on_counter({elsewhere, looking_down, apple}).isApprox(rule, 1e-12));
  EXPECT_GT(std::abs(rule.x() - 0.3), 0.05);
}

// A surface whose box takes in a hutch above its top: what is put on it goes on the level
// nearest the agent's height (0.9 m), the desk's working surface, not the hutch's top.
TEST(WorldSurfaceLevels, PutsGoOnTheLevelNearestTheAgentsHeight) {
  const auto put_knife = [](double box_top, const std::vector<double>& levels) {
    SceneAsset asset = hlsm::testing::kitchen_asset();
    OrientedBox& counter = asset.objects[0].box;
    counter.half_extents.y() = box_top / 2.0;
    counter.center.y() = box_top / 2.0;
    asset.objects[0].surface_levels = levels;
    World world(asset);
    hlsm::testing::add_kitchen_movables(&world);
    EXPECT_TRUE(world.step(Action::with_object(ActionType::kPickupObject, kKnife)).success);
    EXPECT_TRUE(world.step(Action::with_object(ActionType::kPutObject, kCounter)).success);
    return world.objects()[world.find(kKnife)].box.min_y();
  };
  EXPECT_NEAR(put_knife(0.9, {}), 0.9, 1e-9);
  EXPECT_NEAR(put_knife(1.8, {0.85, 1.35}), 0.85, 1e-9);
  EXPECT_NEAR(put_knife(1.0, {0.3}), 1.0, 1e-9);
}

TEST(WorldCamera, InViewIsStrictlyInsideTheImage) {
  const SceneAsset empty;
  World world(empty);
  AgentState agent;
  agent.horizon = 0;
  world.set_agent(agent);
  const Vec3 eye = agent.camera_position();
  EXPECT_TRUE(world.in_camera_view(eye + Vec3(0.0, 0.0, 1.0)));
  // 60 degrees of view: 29 degrees off the axis is in, 31 is out; behind is out.
  EXPECT_TRUE(world.in_camera_view(eye + Vec3(std::tan(29.0 * kDegToRad), 0.0, 1.0)));
  EXPECT_FALSE(world.in_camera_view(eye + Vec3(std::tan(31.0 * kDegToRad), 0.0, 1.0)));
  EXPECT_FALSE(world.in_camera_view(eye + Vec3(0.0, std::tan(31.0 * kDegToRad), 1.0)));
  EXPECT_FALSE(world.in_camera_view(eye - Vec3(0.0, 0.0, 1.0)));
}

TEST_F(WorldTest, AHeldObjectTurnsWithTheAgent) {
  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  const Mat3 before = object(kKnife).box.axes;
  EXPECT_OK(nav(ActionType::kRotateRight));
  EXPECT_TRUE(object(kKnife).box.axes.isApprox(yaw_rotation(90.0) * before, 1e-12));
  EXPECT_OK(nav(ActionType::kRotateLeft));
  EXPECT_OK(nav(ActionType::kRotateLeft));
  EXPECT_TRUE(object(kKnife).box.axes.isApprox(yaw_rotation(-90.0) * before, 1e-12));
}

TEST_F(WorldTest, PutOutOfViewFails) {
  EXPECT_OK(act(ActionType::kPickupObject, kApple));
  face(180);
  EXPECT_FAILS(act(ActionType::kPutObject, kCounter), FailureReason::kNotVisible);
  EXPECT_EQ(world_.held(), index(kApple));
}

TEST_F(WorldTest, StoveBurnerAcceptsAPotButNotAnApple) {
  ASSERT_TRUE(receptacle_accepts("StoveBurner", "Pot"));
  ASSERT_FALSE(receptacle_accepts("StoveBurner", "Apple"));
  EXPECT_OK(act(ActionType::kPickupObject, kApple));
  EXPECT_FAILS(act(ActionType::kPutObject, kStoveBurner), FailureReason::kNotAccepted);
  EXPECT_EQ(world_.held(), index(kApple));
  EXPECT_OK(act(ActionType::kPutObject, kCounter));
  EXPECT_OK(act(ActionType::kPickupObject, kPot));
  const StepResult r = act(ActionType::kPutObject, kStoveBurner);
  EXPECT_OK(r);
  EXPECT_EQ(r.object_id, kStoveBurner);
  EXPECT_EQ(object(kPot).parent, index(kStoveBurner));
  // Snapped onto the burner's attach point: centred on its top.
  const OrientedBox& burner = object(kStoveBurner).box;
  const OrientedBox& pot = object(kPot).box;
  EXPECT_NEAR(pot.center.x(), burner.center.x(), 1e-9);
  EXPECT_NEAR(pot.center.z(), burner.center.z(), 1e-9);
  EXPECT_NEAR(pot.min_y(), burner.max_y(), 1e-9);
  const WorldSnapshot s = world_.snapshot();
  EXPECT_EQ(snapshot_object(s, kStoveBurner).receptacle_object_ids, std::vector<std::string>{kPot});
  EXPECT_EQ(snapshot_object(s, kPot).parent_receptacles, std::vector<std::string>{kStoveBurner});
  EXPECT_TRUE(s.inventory.empty());
}

TEST_F(WorldTest, PutOnTheCounterRecordsTheReceptacle) {
  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  const StepResult r = act(ActionType::kPutObject, kCounter);
  EXPECT_OK(r);
  EXPECT_EQ(r.object_id, kCounter);
  EXPECT_EQ(world_.held(), -1);
  EXPECT_EQ(object(kKnife).parent, index(kCounter));
  EXPECT_NEAR(object(kKnife).box.min_y(), object(kCounter).box.max_y(), 1e-9);
  EXPECT_TRUE(visible(kKnife));
  const WorldSnapshot s = world_.snapshot();
  EXPECT_TRUE(has(snapshot_object(s, kCounter).receptacle_object_ids, kKnife));
  EXPECT_EQ(snapshot_object(s, kKnife).parent_receptacles, std::vector<std::string>{kCounter});
}

TEST_F(WorldTest, PutIntoTheSinkBasinRestsOnItsBottom) {
  put_into_the_sink(kApple);
  EXPECT_EQ(object(kApple).parent, index(kSinkBasin));
  EXPECT_NEAR(object(kApple).box.min_y(), object(kSinkBasin).box.min_y(), 1e-9);
}

// In a basin things rest on its curved bottom a few centimetres apart in height: what is
// put where something lies goes beside it even where their boxes do not meet vertically.
TEST_F(WorldTest, WhatIsPutInABasinWhereSomethingLiesGoesBesideIt) {
  put_into_the_sink(kApple);
  world_.mutable_object(index(kApple)).box.center.y() += 0.05;
  put_into_the_sink(kKnife);
  const OrientedBox& sink = object(kSinkBasin).box;
  const OrientedBox& knife = object(kKnife).box;
  const OrientedBox& apple = object(kApple).box;
  EXPECT_LT(knife.max_y(), apple.min_y());
  const Vec3 gap = (sink.to_local(knife.center) - sink.to_local(apple.center)).cwiseAbs() -
                   (knife.extent_along(sink.axes) + apple.extent_along(sink.axes));
  EXPECT_GE(std::max(gap.x(), gap.z()), -0.02 - 1e-9) << gap.transpose();
  EXPECT_NEAR(knife.min_y(), sink.min_y(), 1e-9);
}

// What lies flat in a basin (a knife 1 cm high) does not push what is put over it aside:
// that rests on it, where the basin's middle is (FloorPlan30's butter knife on a spoon).
TEST_F(WorldTest, WhatIsPutInABasinOverCutleryRestsOnIt) {
  const int start = world_.agent().rotation;
  face(180);
  EXPECT_OK(act(ActionType::kPickupObject, kCup));
  face(start);
  EXPECT_OK(act(ActionType::kPutObject, kCounter));
  world_.mutable_object(index(kKnife)).box.half_extents.y() = 0.005;
  put_into_the_sink(kKnife);
  put_into_the_sink(kApple);
  const OrientedBox& sink = object(kSinkBasin).box;
  const OrientedBox& knife = object(kKnife).box;
  const OrientedBox& apple = object(kApple).box;
  EXPECT_NEAR(knife.min_y(), sink.min_y(), 1e-9);
  EXPECT_NEAR(apple.min_y(), knife.max_y(), 1e-9);
  EXPECT_NEAR(apple.center.x(), knife.center.x(), 1e-9);
  EXPECT_NEAR(apple.center.z(), knife.center.z(), 1e-9);
}

// What goes beside an occupant rests on the cutlery it lands over there, as at the
// preferred point: the cup in the basin's middle sends the knife and then the apple aside,
// to the same place.
TEST_F(WorldTest, WhatGoesBesideInABasinRestsOnTheCutleryThere) {
  world_.mutable_object(index(kKnife)).box.half_extents.y() = 0.005;
  put_into_the_sink(kKnife);
  put_into_the_sink(kApple);
  const OrientedBox& knife = object(kKnife).box;
  const OrientedBox& apple = object(kApple).box;
  ASSERT_TRUE(footprints_overlap(knife, apple));
  EXPECT_NEAR(knife.min_y(), object(kSinkBasin).box.min_y(), 1e-9);
  EXPECT_NEAR(apple.min_y(), knife.max_y(), 1e-9);
}

// The sink basin is 0.6 m wide and 0.5 m deep: a 0.56 m knife held pointing into it is
// turned a quarter to lie across it; one held across it stays as it is.
TEST_F(WorldTest, WhatDoesNotFitABasinLengthwiseIsTurnedAQuarter) {
  world_.mutable_object(index(kKnife)).box.half_extents = Vec3(0.02, 0.01, 0.28);
  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  face(180);
  EXPECT_OK(act(ActionType::kPutObject, kSinkBasin));
  const OrientedBox& turned = object(kKnife).box;
  EXPECT_NEAR(std::abs(turned.axes.col(2).x()), 1.0, 1e-9) << turned.axes;

  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  EXPECT_OK(act(ActionType::kPutObject, kSinkBasin));
  EXPECT_NEAR(std::abs(object(kKnife).box.axes.col(2).x()), 1.0, 1e-9);
}

TEST_F(WorldTest, PutIntoAContainerSmallerThanTheObjectFails) {
  const std::string id = thor_id("Box", 0.0, 1.2, 0.9);
  const int box = world_.add_object(
      make_movable(id, {0.0, 1.2, 0.9}, {0.3, 0.3, 0.3}, Flags{true, true, true}));
  ASSERT_TRUE(world_.set_parent(box, index(kCounter)));
  EXPECT_OK(act(ActionType::kPickupObject, id));
  face(270);
  EXPECT_OK(act(ActionType::kOpenObject, kMicrowave));
  EXPECT_FAILS(act(ActionType::kPutObject, kMicrowave), FailureReason::kDoesNotFit);
  EXPECT_EQ(world_.held(), box);
  // Surfaces take anything.
  face(0);
  EXPECT_OK(act(ActionType::kPutObject, kCounter));
}

// --- OpenObject / CloseObject ----------------------------------------------------------

TEST_F(WorldTest, OpenAndCloseAFridge) {
  face(90);
  EXPECT_FAILS(act(ActionType::kCloseObject, kFridge), FailureReason::kAlreadyClosed);
  const StepResult open = act(ActionType::kOpenObject, kFridge);
  EXPECT_OK(open);
  EXPECT_EQ(open.object_id, kFridge);
  EXPECT_TRUE(object(kFridge).is_open);
  EXPECT_FAILS(act(ActionType::kOpenObject, kFridge), FailureReason::kAlreadyOpen);
  EXPECT_TRUE(world_.cooled().empty());
  EXPECT_OK(act(ActionType::kCloseObject, kFridge));
  EXPECT_FALSE(object(kFridge).is_open);
  EXPECT_FAILS(act(ActionType::kCloseObject, kFridge), FailureReason::kAlreadyClosed);
  // Closing the Fridge cooled what it holds.
  EXPECT_EQ(world_.cooled(), std::set<std::string>{kTomato});
  EXPECT_EQ(world_.snapshot().cooled, std::set<std::string>{kTomato});
}

TEST_F(WorldTest, CloseNeedsNoVisibility) {
  face(90);
  EXPECT_OK(act(ActionType::kOpenObject, kFridge));
  face(270);
  ASSERT_FALSE(visible(kFridge));
  EXPECT_OK(act(ActionType::kCloseObject, kFridge));
  EXPECT_FALSE(object(kFridge).is_open);
  EXPECT_EQ(world_.cooled(), std::set<std::string>{kTomato});
}

TEST(WorldDrawer, ADrawerSlidesOutWithItsContents) {
  SceneAsset asset = kitchen_asset();
  const std::string drawer = thor_id("Drawer", -1.0, 0.3, 0.0);
  asset.objects.push_back(make_static(drawer, {-1.0, 0.3, 0.0}, {0.2, 0.1, 0.25},
                                      openable_receptacle_flags(), {1.0, 0.0, 0.0}));
  World world(asset);
  const std::string spoon = thor_id("Spoon", -1.0, 0.25, 0.0);
  const int s = world.add_object(
      make_movable(spoon, {-1.0, 0.25, 0.0}, {0.08, 0.01, 0.02}, pickupable_flags()));
  ASSERT_TRUE(world.set_parent(s, world.find(drawer)));
  world.set_agent(agent_at(270));
  EXPECT_FALSE(world.is_visible(s));
  EXPECT_OK(world.step(Action::with_object(ActionType::kOpenObject, drawer)));
  // Out by 0.8 of its depth (0.4 m) along its front.
  EXPECT_NEAR(world.objects()[world.find(drawer)].box.center.x(), -1.0 + 0.32, 1e-9);
  EXPECT_NEAR(world.objects()[s].box.center.x(), -1.0 + 0.32, 1e-9);
  EXPECT_NEAR(world.objects()[s].box.center.z(), 0.0, 1e-9);
  EXPECT_OK(world.step(Action::navigation(ActionType::kLookDown)));
  EXPECT_TRUE(world.is_visible(s)) << world.explain_visibility(s);
  EXPECT_OK(world.step(Action::with_object(ActionType::kCloseObject, drawer)));
  EXPECT_NEAR(world.objects()[world.find(drawer)].box.center.x(), -1.0, 1e-9);
  EXPECT_NEAR(world.objects()[s].box.center.x(), -1.0, 1e-9);
  EXPECT_FALSE(world.is_visible(s));
}

TEST_F(WorldTest, OpenNeedsTheObjectInView) {
  EXPECT_FAILS(act(ActionType::kOpenObject, kFridge), FailureReason::kNotVisible);
  EXPECT_FALSE(object(kFridge).is_open);
}

TEST_F(WorldTest, OpenAndCloseACabinet) {
  face(180);
  EXPECT_OK(act(ActionType::kOpenObject, kCabinet));
  EXPECT_TRUE(object(kCabinet).is_open);
  EXPECT_OK(act(ActionType::kCloseObject, kCabinet));
  EXPECT_FALSE(object(kCabinet).is_open);
  EXPECT_TRUE(world_.cooled().empty());
}

TEST_F(WorldTest, OpenOfANonOpenableFails) {
  EXPECT_FAILS(act(ActionType::kOpenObject, kCounter), FailureReason::kNotOpenable);
  EXPECT_FAILS(act(ActionType::kCloseObject, kCounter), FailureReason::kNotOpenable);
  EXPECT_FAILS(act(ActionType::kOpenObject, kApple), FailureReason::kNotOpenable);
}

TEST_F(WorldTest, AMicrowaveThatIsOnCannotBeOpened) {
  face(270);
  EXPECT_OK(act(ActionType::kToggleObjectOn, kMicrowave));
  EXPECT_TRUE(object(kMicrowave).is_toggled);
  EXPECT_FAILS(act(ActionType::kOpenObject, kMicrowave), FailureReason::kMustBeOff);
  EXPECT_FALSE(object(kMicrowave).is_open);
  EXPECT_OK(act(ActionType::kToggleObjectOff, kMicrowave));
  EXPECT_OK(act(ActionType::kOpenObject, kMicrowave));
}

TEST_F(WorldTest, AnOpenMicrowaveCannotBeTurnedOn) {
  face(270);
  EXPECT_OK(act(ActionType::kOpenObject, kMicrowave));
  EXPECT_FAILS(act(ActionType::kToggleObjectOn, kMicrowave), FailureReason::kMustBeClosed);
  EXPECT_FALSE(object(kMicrowave).is_toggled);
  EXPECT_TRUE(world_.heated().empty());
}

TEST_F(WorldTest, TogglingAClosedMicrowaveOnHeatsItsContents) {
  face(270);
  const StepResult r = act(ActionType::kToggleObjectOn, kMicrowave);
  EXPECT_OK(r);
  EXPECT_EQ(r.object_id, kMicrowave);
  EXPECT_EQ(world_.heated(), std::set<std::string>{kMug});
  EXPECT_FAILS(act(ActionType::kToggleObjectOn, kMicrowave), FailureReason::kAlreadyOn);
  EXPECT_OK(act(ActionType::kToggleObjectOff, kMicrowave));
  EXPECT_FALSE(object(kMicrowave).is_toggled);
  EXPECT_FAILS(act(ActionType::kToggleObjectOff, kMicrowave), FailureReason::kAlreadyOff);
  EXPECT_EQ(world_.heated(), std::set<std::string>{kMug});
}

TEST_F(WorldTest, TogglingTheFaucetOnCleansTheSinkBasinsContents) {
  face(180);
  EXPECT_OK(act(ActionType::kToggleObjectOn, kFaucet));
  EXPECT_TRUE(object(kFaucet).is_toggled);
  EXPECT_EQ(world_.cleaned(), std::set<std::string>{kCup});
  EXPECT_FAILS(act(ActionType::kToggleObjectOn, kFaucet), FailureReason::kAlreadyOn);
  EXPECT_TRUE(world_.heated().empty());
  EXPECT_TRUE(world_.cooled().empty());
}

TEST_F(WorldTest, AFaucetWithNoVisibleSinkBasinFails) {
  // The basin moved out of reach; the faucet is still in view.
  world_.mutable_object(index(kSinkBasin)).box.center = Vec3(0.0, 0.8, -3.0);
  face(180);
  ASSERT_TRUE(visible(kFaucet));
  ASSERT_FALSE(visible(kSinkBasin));
  const StepResult r = act(ActionType::kToggleObjectOn, kFaucet);
  EXPECT_FAILS(r, FailureReason::kNotVisible);
  EXPECT_THAT(r.message, HasSubstr("SinkBasin"));
  EXPECT_TRUE(world_.cleaned().empty());
}

TEST_F(WorldTest, ToggleOfANonToggleableOrUnseenObjectFails) {
  EXPECT_FAILS(act(ActionType::kToggleObjectOn, kCounter), FailureReason::kNotToggleable);
  EXPECT_FAILS(act(ActionType::kToggleObjectOn, kFaucet), FailureReason::kNotVisible);
  EXPECT_FALSE(object(kFaucet).is_toggled);
  EXPECT_TRUE(world_.cleaned().empty());
}

// --- SliceObject -----------------------------------------------------------------------

TEST_F(WorldTest, SliceNeedsAKnifeInHand) {
  EXPECT_FAILS(act(ActionType::kSliceObject, kApple), FailureReason::kNoKnife);
  EXPECT_OK(act(ActionType::kPickupObject, kPlate));
  EXPECT_FAILS(act(ActionType::kSliceObject, kApple), FailureReason::kNoKnife);
  EXPECT_FALSE(object(kApple).is_sliced);
}

void expect_apple_sliced(const World& world, int counter) {
  const int apple = world.find(kApple);
  ASSERT_GE(apple, 0);
  EXPECT_TRUE(world.objects()[apple].is_sliced);
  EXPECT_FALSE(world.is_visible(apple));
  const int count = slice_count("Apple");
  ASSERT_EQ(count, 2);
  for (int k = 1; k <= count; ++k) {
    const std::string id = kApple + "|AppleSliced_" + std::to_string(k);
    const int slice = world.find(id);
    ASSERT_GE(slice, 0) << id;
    const SimObject& s = world.objects()[slice];
    EXPECT_EQ(s.type, "AppleSliced");
    EXPECT_TRUE(s.flags.pickupable);
    EXPECT_FALSE(s.flags.sliceable);
    EXPECT_EQ(s.parent, counter) << id;
    EXPECT_TRUE(world.is_visible(slice)) << world.explain_visibility(slice);
  }
  EXPECT_EQ(world.find(kApple + "|AppleSliced_0"), -1);
  EXPECT_EQ(world.find(kApple + "|AppleSliced_3"), -1);
  const WorldSnapshot snap = world.snapshot();
  const auto it = std::find_if(snap.objects.begin(), snap.objects.end(),
                               [](const WorldObject& o) { return o.object_id == kCounter; });
  ASSERT_NE(it, snap.objects.end());
  EXPECT_FALSE(has(it->receptacle_object_ids, kApple));
  EXPECT_TRUE(has(it->receptacle_object_ids, kApple + "|AppleSliced_1"));
  EXPECT_TRUE(has(it->receptacle_object_ids, kApple + "|AppleSliced_2"));
}

TEST_F(WorldTest, SliceWithAKnife) {
  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  const StepResult r = act(ActionType::kSliceObject, kApple);
  EXPECT_OK(r);
  EXPECT_EQ(r.object_id, kApple);
  expect_apple_sliced(world_, index(kCounter));
  EXPECT_EQ(world_.held(), index(kKnife));
  EXPECT_FAILS(act(ActionType::kSliceObject, kApple), FailureReason::kAlreadySliced);
  EXPECT_FAILS(act(ActionType::kSliceObject, kApple + "|AppleSliced_1"),
               FailureReason::kNotSliceable);
  EXPECT_FAILS(act(ActionType::kSliceObject, kKnife), FailureReason::kNotVisible);
  EXPECT_OK(act(ActionType::kPutObject, kCounter));
  // The whole is no longer physical; its slices can be picked up.
  EXPECT_FAILS(act(ActionType::kPickupObject, kApple), FailureReason::kNotPickupable);
  EXPECT_OK(act(ActionType::kPickupObject, kApple + "|AppleSliced_2"));
}

TEST_F(WorldTest, SliceWithAButterKnife) {
  EXPECT_OK(act(ActionType::kPickupObject, kButterKnife));
  EXPECT_OK(act(ActionType::kSliceObject, kApple));
  expect_apple_sliced(world_, index(kCounter));
}

TEST_F(WorldTest, SlicesDefaultToACutAlongTheLongerAxis) {
  SimObject& potato = world_.mutable_object(index(kPotato));
  potato.box.half_extents = Vec3(0.04, 0.03, 0.02);
  const OrientedBox whole = potato.box;
  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  EXPECT_OK(act(ActionType::kSliceObject, kPotato));
  const int count = slice_count("Potato");
  for (int k = 1; k <= count; ++k) {
    const OrientedBox& s = object(kPotato + "|PotatoSliced_" + std::to_string(k)).box;
    EXPECT_NEAR(s.half_extents.x(), 0.04 / count, 1e-12);
    EXPECT_EQ(s.half_extents.z(), 0.02);
    EXPECT_TRUE(s.center.isApprox(whole.center + Vec3(-0.04 + (2 * k - 1) * 0.04 / count, 0, 0)))
        << k;
  }
}

TEST_F(WorldTest, SlicesLieInTheirCalibratedRow) {
  SimObject& potato = world_.mutable_object(index(kPotato));
  potato.box.half_extents = Vec3(0.06, 0.03, 0.05);
  potato.box.axes = yaw_rotation(90.0);
  potato.slice_row = SliceRow{Vec3(0.1, 0.0, 0.05), Vec3(0.0, 0.0, 0.25)};
  const OrientedBox whole = potato.box;
  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  EXPECT_OK(act(ActionType::kSliceObject, kPotato));
  for (int k = 1; k <= slice_count("Potato"); ++k) {
    const OrientedBox& s = object(kPotato + "|PotatoSliced_" + std::to_string(k)).box;
    // Along the row's axis (z, the shorter one here), a step thick; the rest as the whole.
    EXPECT_NEAR(s.half_extents.z(), 0.25 * 0.05 / 2.0, 1e-12) << k;
    EXPECT_EQ(s.half_extents.x(), 0.06) << k;
    const Vec3 local(0.1 * 0.06, 0.0, (0.05 + (k - 1) * 0.25) * 0.05);
    EXPECT_TRUE(s.center.isApprox(whole.to_world(local))) << k;
    EXPECT_EQ(s.axes, whole.axes) << k;
  }
}

// The axis a slice is thinnest along: across its cut faces.
Vec3 thin_axis(const OrientedBox& b) {
  int thin = 0;
  b.half_extents.minCoeff(&thin);
  return b.axes.col(thin);
}

TEST_F(WorldTest, ASlicePutInAFridgeFacesItsFront) {
  const std::string slice = slice_a_long_apple(1);
  EXPECT_NEAR(std::fabs(thin_axis(object(slice).box).z()), 1.0, 1e-9);
  EXPECT_OK(act(ActionType::kPickupObject, slice));
  face(90);
  EXPECT_OK(act(ActionType::kOpenObject, kFridge));
  EXPECT_OK(act(ActionType::kPutObject, kFridge));
  // Turned about the vertical onto the fridge's front (-x), still standing.
  const OrientedBox& b = object(slice).box;
  EXPECT_NEAR(std::fabs(thin_axis(b).x()), 1.0, 1e-9);
  EXPECT_NEAR(std::fabs(b.axes.col(1).y()), 1.0, 1e-9);
  EXPECT_EQ(object(slice).parent, index(kFridge));
}

TEST_F(WorldTest, ASlicePutOnACounterKeepsItsTurn) {
  const std::string slice = slice_a_long_apple(2);
  EXPECT_OK(act(ActionType::kPickupObject, slice));
  EXPECT_OK(act(ActionType::kPutObject, kCounter));
  EXPECT_NEAR(std::fabs(thin_axis(object(slice).box).z()), 1.0, 1e-9);
}

TEST_F(WorldTest, SliceOfANonSliceableFails) {
  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  EXPECT_FAILS(act(ActionType::kSliceObject, kPlate), FailureReason::kNotSliceable);
  EXPECT_FAILS(act(ActionType::kSliceObject, kCounter), FailureReason::kNotSliceable);
}

TEST_F(WorldTest, SlicesOfAHeatedAppleAreNotHeated) {
  put_apple_into(kMicrowave, 270);
  EXPECT_EQ(object(kApple).parent, index(kMicrowave));
  EXPECT_OK(act(ActionType::kCloseObject, kMicrowave));
  EXPECT_OK(act(ActionType::kToggleObjectOn, kMicrowave));
  EXPECT_OK(act(ActionType::kToggleObjectOff, kMicrowave));
  EXPECT_EQ(world_.heated(), (std::set<std::string>{kApple, kMug}));
  face(0);
  EXPECT_OK(act(ActionType::kPickupObject, kKnife));
  face(270);
  EXPECT_OK(act(ActionType::kOpenObject, kMicrowave));
  EXPECT_OK(act(ActionType::kSliceObject, kApple));
  const std::string slice1 = kApple + "|AppleSliced_1";
  const std::string slice2 = kApple + "|AppleSliced_2";
  EXPECT_EQ(object(slice1).parent, index(kMicrowave));
  EXPECT_EQ(object(slice2).parent, index(kMicrowave));
  EXPECT_EQ(world_.heated().count(slice1), 0u);
  EXPECT_EQ(world_.heated().count(slice2), 0u);
  EXPECT_EQ(world_.heated(), (std::set<std::string>{kApple, kMug}));
  // ALFRED's goal check then finds the slices in place but not heated.
  GoalTargets targets;
  targets.object = "AppleSliced";
  targets.parent = "Microwave";
  targets.sliced = true;
  const GoalProgress g =
      goal_conditions_met(TaskType::kPickHeatThenPlaceInRecep, targets, world_.snapshot());
  EXPECT_EQ(g.met, 2);
  EXPECT_EQ(g.total, 4);
}

// --- occlusion -------------------------------------------------------------------------

TEST(WorldOcclusion, AClosedCabinetHidesWhatIsBehindIt) {
  // A wall cabinet hung between the camera and the Apple on the counter.
  const std::string cabinet = thor_id("Cabinet", 0.15, 1.2, 0.5);
  const auto world_with_cabinet_at = [&](const Vec3& center) {
    SceneAsset asset = kitchen_asset();
    asset.objects.push_back(make_static(cabinet, center, {0.3, 0.3, 0.1},
                                        openable_receptacle_flags(), {0.0, 0.0, -1.0}));
    World world(asset);
    add_kitchen_movables(&world);
    world.set_agent(agent_at());
    return world;
  };
  World blocked = world_with_cabinet_at({0.15, 1.2, 0.5});
  const int apple = blocked.find(kApple);
  EXPECT_FALSE(blocked.is_visible(apple));
  EXPECT_THAT(blocked.explain_visibility(apple), HasSubstr("hidden by " + cabinet));
  const StepResult r = blocked.step(Action::with_object(ActionType::kPickupObject, kApple));
  EXPECT_FAILS(r, FailureReason::kNotVisible);
  EXPECT_THAT(r.message, HasSubstr(cabinet));

  // The same cabinet moved away, out of the line of sight.
  World clear = world_with_cabinet_at({2.15, 1.2, 0.5});
  EXPECT_TRUE(clear.is_visible(clear.find(kApple))) << clear.explain_visibility(apple);
  EXPECT_OK(clear.step(Action::with_object(ActionType::kPickupObject, kApple)));

  // And moved in place in the first world.
  blocked.mutable_object(blocked.find(cabinet)).box.center = Vec3(2.15, 1.2, 0.5);
  EXPECT_TRUE(blocked.is_visible(apple)) << blocked.explain_visibility(apple);
}

TEST_F(WorldTest, MovablesDoNotOcclude) {
  // A Pot put between the camera and the Apple does not hide it (only static boxes do).
  const int pot = index(kPot);
  world_.mutable_object(pot).box.center = Vec3(0.08, 1.26, 0.45);
  EXPECT_TRUE(visible(kApple)) << world_.explain_visibility(index(kApple));
}

// --- bad actions -----------------------------------------------------------------------

TEST_F(WorldTest, InteractionWithoutATargetFails) {
  for (ActionType type :
       {ActionType::kPickupObject, ActionType::kPutObject, ActionType::kOpenObject,
        ActionType::kCloseObject, ActionType::kToggleObjectOn, ActionType::kToggleObjectOff,
        ActionType::kSliceObject}) {
    EXPECT_FAILS(act(type, ""), FailureReason::kNoTarget);
    EXPECT_FAILS(act(type, "Apple|+09.00|+00.00|+00.00"), FailureReason::kUnknownObject);
    BinaryMask mask;
    mask.pixels.assign(mask.width * mask.height, 0);
    mask.pixels[150 * mask.width + 150] = 1;
    EXPECT_FAILS(world_.step(Action::with_mask(type, mask)), FailureReason::kBadMask);
  }
  const StepResult r = act(ActionType::kPickupObject, "Apple|+09.00|+00.00|+00.00");
  EXPECT_THAT(r.message, HasSubstr("Apple|+09.00|+00.00|+00.00"));
  EXPECT_TRUE(r.object_id.empty());
  EXPECT_EQ(world_.held(), -1);
}

TEST_F(WorldTest, StopIsNotAnEnvironmentAction) {
  EXPECT_FAILS(world_.step(Action::navigation(ActionType::kStop)), FailureReason::kInvalidAction);
  EXPECT_FAILS(world_.step(Action{}), FailureReason::kInvalidAction);
}

TEST(FailureReason, NamesAreDistinct) {
  std::set<std::string> names;
  const int count = static_cast<int>(FailureReason::kInvalidAction) + 1;
  for (int i = 0; i < count; ++i) {
    names.insert(std::string(failure_reason_name(static_cast<FailureReason>(i))));
  }
  EXPECT_EQ(static_cast<int>(names.size()), count);
  EXPECT_EQ(failure_reason_name(FailureReason::kNone), "none");
  EXPECT_EQ(failure_reason_name(FailureReason::kNotVisible), "not_visible");
  EXPECT_EQ(failure_reason_name(FailureReason::kInvalidAction), "invalid_action");
}

// --- snapshot, goals, JSON -------------------------------------------------------------

TEST(WorldGoal, PickAndPlaceSimpleAppleIntoFridge) {
  World world(kitchen_asset());
  const int apple = world.add_object(make_movable(kApple, {0.15, 0.95, 0.9}, {0.05, 0.05, 0.05},
                                                  Flags{true, false, false, false, true}));
  ASSERT_TRUE(world.set_parent(apple, world.find(kCounter)));
  world.set_agent(agent_at());
  PddlParams params;
  params.object_target = "Apple";
  params.parent_target = "Fridge";
  const GoalTargets targets = GoalTargets::from(params);
  EXPECT_EQ(goal_conditions_met(TaskType::kPickAndPlaceSimple, targets, world.snapshot()).met, 0);

  EXPECT_OK(world.step(Action::with_object(ActionType::kPickupObject, kApple)));
  EXPECT_OK(world.step(Action::navigation(ActionType::kRotateRight)));
  EXPECT_OK(world.step(Action::with_object(ActionType::kOpenObject, kFridge)));
  EXPECT_EQ(goal_conditions_met(TaskType::kPickAndPlaceSimple, targets, world.snapshot()).met, 0);
  EXPECT_OK(world.step(Action::with_object(ActionType::kPutObject, kFridge)));
  const WorldSnapshot s = world.snapshot();
  const GoalProgress g = goal_conditions_met(TaskType::kPickAndPlaceSimple, targets, s);
  EXPECT_EQ(g.met, 1);
  EXPECT_EQ(g.total, 1);
  EXPECT_TRUE(g.satisfied());
  const auto fridge = std::find_if(s.objects.begin(), s.objects.end(),
                                   [](const WorldObject& o) { return o.object_id == kFridge; });
  ASSERT_NE(fridge, s.objects.end());
  EXPECT_EQ(fridge->receptacle_object_ids, std::vector<std::string>{kApple});
  EXPECT_TRUE(fridge->is_open);
  EXPECT_TRUE(fridge->openable);
  EXPECT_TRUE(fridge->receptacle);
  EXPECT_TRUE(fridge->visible);
}

TEST(WorldGoal, PickAndPlaceSimpleOnCounterTop) {
  World world(kitchen_asset());
  world.add_object(make_movable(kApple, {0.15, 0.95, 0.9}, {0.05, 0.05, 0.05},
                                Flags{true, false, false, false, true}));
  world.set_agent(agent_at());
  GoalTargets targets;
  targets.object = "Apple";
  targets.parent = "CounterTop";
  // An apple with no parent (floating) is not on the counter yet.
  EXPECT_EQ(goal_conditions_met(TaskType::kPickAndPlaceSimple, targets, world.snapshot()).met, 0);
  EXPECT_OK(world.step(Action::with_object(ActionType::kPickupObject, kApple)));
  EXPECT_OK(world.step(Action::with_object(ActionType::kPutObject, kCounter)));
  const GoalProgress g =
      goal_conditions_met(TaskType::kPickAndPlaceSimple, targets, world.snapshot());
  EXPECT_EQ(g.met, 1);
  EXPECT_EQ(g.total, 1);
}

TEST_F(WorldTest, SnapshotReportsFlagsStatesAndVisibility) {
  face(270);
  EXPECT_OK(act(ActionType::kToggleObjectOn, kMicrowave));
  const WorldSnapshot s = world_.snapshot();
  EXPECT_EQ(s.objects.size(), world_.objects().size());
  const WorldObject& microwave = snapshot_object(s, kMicrowave);
  EXPECT_EQ(microwave.object_type, "Microwave");
  EXPECT_TRUE(microwave.toggleable);
  EXPECT_TRUE(microwave.is_toggled);
  EXPECT_TRUE(microwave.visible);
  EXPECT_FALSE(microwave.is_open);
  EXPECT_EQ(microwave.receptacle_object_ids, std::vector<std::string>{kMug});
  const WorldObject& apple = snapshot_object(s, kApple);
  EXPECT_TRUE(apple.pickupable);
  EXPECT_TRUE(apple.sliceable);
  EXPECT_FALSE(apple.visible);  // behind the agent now
  EXPECT_EQ(apple.parent_receptacles, std::vector<std::string>{kCounter});
  EXPECT_FALSE(snapshot_object(s, kMug).visible);  // in a closed Microwave
  EXPECT_EQ(s.heated, std::set<std::string>{kMug});
}

TEST_F(WorldTest, ToJsonHoldsAgentInventoryAndObjects) {
  EXPECT_OK(act(ActionType::kPickupObject, kApple));
  const std::string text = world_.to_json();
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.front(), '{');
  const nlohmann::json j = nlohmann::json::parse(text);
  ASSERT_TRUE(j.contains("agent"));
  EXPECT_DOUBLE_EQ(j["agent"]["x"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["agent"]["y"].get<double>(), 0.9);
  EXPECT_EQ(j["agent"]["rotation"].get<int>(), 0);
  EXPECT_EQ(j["agent"]["horizon"].get<int>(), 30);
  ASSERT_TRUE(j.contains("inventory"));
  EXPECT_EQ(j["inventory"], nlohmann::json::array({kApple}));
  ASSERT_TRUE(j["objects"].is_array());
  EXPECT_EQ(j["objects"].size(), world_.objects().size());
  bool found_apple = false;
  bool found_potato = false;
  for (const auto& o : j["objects"]) {
    if (o["objectId"] == kApple) {
      found_apple = true;
      EXPECT_EQ(o["objectType"], "Apple");
      EXPECT_TRUE(o["parentReceptacle"].is_null());
      EXPECT_FALSE(o["visible"].get<bool>());
    }
    if (o["objectId"] == kPotato) {
      found_potato = true;
      EXPECT_EQ(o["parentReceptacle"], kPlate);
    }
  }
  EXPECT_TRUE(found_apple);
  EXPECT_TRUE(found_potato);
  EXPECT_TRUE(j["heated"].is_array());
}

}  // namespace
}  // namespace hlsm
