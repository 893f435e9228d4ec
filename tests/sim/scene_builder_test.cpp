#include "hlsm/sim/assets/scene_builder.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

namespace hlsm {
namespace {

MetadataObject furniture(const std::string& id, const std::string& type, const Vec3& position,
                         const Vec3& half) {
  MetadataObject m;
  m.object_id = id;
  m.object_type = type;
  m.position = position;
  m.box = OrientedBox::axis_aligned(position + Vec3(0.0, half.y(), 0.0), half);
  return m;
}

// A floor plan with one trajectory that puts something on each of the given receptacles.
struct Plan {
  SceneSources sources;
  Trajectory trajectory;

  explicit Plan(const std::vector<std::string>& receptacles) {
    sources.floor_plan = "FloorPlan305";
    sources.scene_num = 305;
    sources.layout.floor_plan = "FloorPlan305";
    for (double x = -1.0; x <= 1.0; x += 0.25) {
      for (double z = -1.0; z <= 1.0; z += 0.25) {
        sources.layout.reachable.push_back({x, z});
      }
    }
    trajectory.scene.floor_plan = "FloorPlan305";
    trajectory.scene.scene_num = 305;
    for (const std::string& r : receptacles) {
      LowAction put;
      put.api_action.action = "PutObject";
      put.api_action.object_id = "AlarmClock|+00.50|+00.70|+00.50";
      put.api_action.receptacle_object_id = r;
      trajectory.low_actions.push_back(put);
    }
    sources.trajectories = {&trajectory};
  }

  const StaticObject* find(const SceneAsset& asset, const std::string& type) const {
    const auto it = std::find_if(asset.objects.begin(), asset.objects.end(),
                                 [&](const StaticObject& o) { return o.object_type == type; });
    return it == asset.objects.end() ? nullptr : &*it;
  }
};

// AI2-THOR renamed some furniture after 2.1.0: ALFRED's Dresser is 5.0's SideTable at the
// same place. The id takes that object's shape, and the SideTable is not drawn twice.
TEST(SceneBuilder, AnIdOfRenamedFurnitureTakesTheObjectStandingThere) {
  Plan plan({"Dresser|-00.09|+00.02|-00.72"});
  plan.sources.metadata.push_back(furniture("SideTable|-00.10|00.00|-00.69", "SideTable",
                                            Vec3(-0.10, 0.0, -0.69), Vec3(0.47, 0.33, 0.18)));
  const SceneAsset asset = build_scene_asset(plan.sources);
  const StaticObject* dresser = plan.find(asset, "Dresser");
  ASSERT_NE(dresser, nullptr);
  EXPECT_EQ(dresser->object_id, "Dresser|-00.09|+00.02|-00.72");
  EXPECT_EQ(dresser->match, IdMatch::kRenamed);
  EXPECT_EQ(dresser->source_id, "SideTable|-00.10|00.00|-00.69");
  EXPECT_EQ(dresser->box.half_extents, Vec3(0.47, 0.33, 0.18));
  // Moved horizontally to where the id puts it; ALFRED puts things on it.
  EXPECT_NEAR(dresser->box.center.x(), -0.09, 1e-9);
  EXPECT_NEAR(dresser->box.center.z(), -0.72, 1e-9);
  EXPECT_NEAR(dresser->box.center.y(), 0.33, 1e-9);
  EXPECT_TRUE(dresser->flags.receptacle);
  EXPECT_EQ(plan.find(asset, "SideTable"), nullptr);
}

// Only furniture of the same kind is taken for a renamed one: an armchair where ALFRED
// names a dining table stays an armchair, and the table is synthesized.
TEST(SceneBuilder, FurnitureOfAnotherKindIsNotTakenForARenamedOne) {
  Plan plan({"DiningTable|+00.50|-00.02|+00.27"});
  plan.sources.metadata.push_back(furniture("ArmChair|+00.50|+00.00|+00.27", "ArmChair",
                                            Vec3(0.5, 0.0, 0.27), Vec3(0.4, 0.45, 0.4)));
  const SceneAsset asset = build_scene_asset(plan.sources);
  const StaticObject* table = plan.find(asset, "DiningTable");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->match, IdMatch::kSynthesized);
  const StaticObject* chair = plan.find(asset, "ArmChair");
  ASSERT_NE(chair, nullptr);
  EXPECT_EQ(chair->match, IdMatch::kUnreferenced);
}

// Renamed furniture must stand at the id's place: 0.1 m away at most.
TEST(SceneBuilder, RenamedFurnitureStandsWhereTheIdSays) {
  Plan plan({"Dresser|-00.09|+00.02|-00.72"});
  plan.sources.metadata.push_back(furniture("SideTable|+00.30|00.00|-00.69", "SideTable",
                                            Vec3(0.30, 0.0, -0.69), Vec3(0.47, 0.33, 0.18)));
  const SceneAsset asset = build_scene_asset(plan.sources);
  ASSERT_NE(plan.find(asset, "Dresser"), nullptr);
  EXPECT_EQ(plan.find(asset, "Dresser")->match, IdMatch::kSynthesized);
  ASSERT_NE(plan.find(asset, "SideTable"), nullptr);
  EXPECT_EQ(plan.find(asset, "SideTable")->match, IdMatch::kUnreferenced);
}

// A drawer faces where the agent stands to open it, through the face the line to that pose
// leaves its box by: this wide, shallow one (FloorPlan13's, seen from off its end) faces +z.
TEST(SceneBuilder, AnOpenableFacesTheFaceTowardsItsOpeningPose) {
  const std::string id = "Drawer|-01.86|+00.78|+01.96";
  Plan plan({id});
  MetadataObject drawer = furniture(id, "Drawer", Vec3(-1.86, 0.72, 1.96), Vec3(0.32, 0.07, 0.14));
  drawer.flags.openable = true;
  drawer.flags.receptacle = true;
  plan.sources.metadata.push_back(drawer);
  plan.sources.layout.openable[id] = OpenablePose{-1.25, 2.25, 270, 30};
  const SceneAsset asset = build_scene_asset(plan.sources);
  const StaticObject* built = plan.find(asset, "Drawer");
  ASSERT_NE(built, nullptr);
  EXPECT_TRUE(built->front.isApprox(Vec3(0.0, 0.0, 1.0))) << built->front.transpose();
}

// Where the line to the opening pose leaves through a face with no free floor in front of
// it (FloorPlan8's drawer beside a sink, the pose off its end), the drawer faces the floor.
TEST(SceneBuilder, AnOpenableFacesFreeFloor) {
  const std::string id = "Drawer|+00.58|+00.75|-01.52";
  Plan plan({id});
  MetadataObject drawer =
      furniture(id, "Drawer", Vec3(0.584, 0.75, -1.52), Vec3(0.243, 0.043, 0.157));
  drawer.flags.openable = true;
  drawer.flags.receptacle = true;
  plan.sources.metadata.push_back(drawer);
  plan.sources.layout.openable[id] = OpenablePose{-0.25, -1.0, 90, 45};
  const SceneAsset asset = build_scene_asset(plan.sources);
  const StaticObject* built = plan.find(asset, "Drawer");
  ASSERT_NE(built, nullptr);
  EXPECT_TRUE(built->front.isApprox(Vec3(0.0, 0.0, 1.0))) << built->front.transpose();
}

// The walls stand behind where movable objects start, not only behind free floor and
// furniture: a cloth on the floor 0.65 m beyond the last free cell (FloorPlan303's) is
// inside the room.
TEST(SceneBuilder, WallsStandBehindWhereMovablesStart) {
  Plan plan({});
  // No wall crosses the line z = 0 between the last free cell and x.
  const auto beyond_walls = [](const SceneAsset& asset, double x) {
    return std::none_of(asset.walls.begin(), asset.walls.end(), [&](const WallSegment& w) {
      return w.x0 == w.x1 && w.x0 > 1.0 && w.x0 < x && std::min(w.z0, w.z1) < 0.0 &&
             std::max(w.z0, w.z1) > 0.0;
    });
  };
  EXPECT_FALSE(beyond_walls(build_scene_asset(plan.sources), 1.65));
  ObjectPose cloth;
  cloth.object_name = "Cloth_1a2b3c4d";
  cloth.position = {1.65, 0.0, 0.0};
  plan.trajectory.scene.object_poses.push_back(cloth);
  EXPECT_TRUE(beyond_walls(build_scene_asset(plan.sources), 1.65 + 0.1));
}

// A desk whose box takes in its hutch: where the scene's trajectories start ten or more
// objects well below its top, and in nothing else, is a lower surface; what starts in a
// drawer inside the desk's box is the drawer's.
TEST(SceneBuilder, ADesksBoxKeepsTheLowerSurfaceItsObjectsRestOn) {
  Plan plan({"Desk|+00.50|+00.00|+00.50"});
  plan.sources.metadata.push_back(
      furniture("Desk|+00.50|+00.00|+00.50", "Desk", Vec3(0.5, 0.0, 0.5), Vec3(0.6, 0.9, 0.3)));
  MetadataObject drawer = furniture("Drawer|+00.50|+00.40|+00.50", "Drawer", Vec3(0.5, 0.35, 0.5),
                                    Vec3(0.2, 0.05, 0.2));
  drawer.flags.openable = true;
  drawer.flags.receptacle = true;
  plan.sources.metadata.push_back(drawer);
  MetadataObject pen =
      furniture("Pen|+02.00|+00.00|+02.00", "Pen", Vec3(2.0, 0.0, 2.0), Vec3(0.005, 0.005, 0.07));
  pen.flags.pickupable = true;
  plan.sources.metadata.push_back(pen);
  for (int k = 0; k < 12; ++k) {
    ObjectPose on_desk;
    on_desk.object_name = "Pen_" + std::to_string(k);
    on_desk.position = {0.78 + 0.025 * k, 0.80 + 0.001 * k, 0.5};
    plan.trajectory.scene.object_poses.push_back(on_desk);
    ObjectPose in_drawer = on_desk;
    in_drawer.position = {0.4 + 0.01 * k, 0.36, 0.5};
    plan.trajectory.scene.object_poses.push_back(in_drawer);
  }
  const SceneAsset asset = build_scene_asset(plan.sources);
  const StaticObject* desk = plan.find(asset, "Desk");
  ASSERT_NE(desk, nullptr);
  ASSERT_EQ(desk->surface_levels.size(), 1u);
  // 1 cm under the lowest pen's bottom.
  EXPECT_NEAR(desk->surface_levels[0], 0.79, 1e-9);
  EXPECT_TRUE(plan.find(asset, "Drawer")->surface_levels.empty());
}

// A cabinet door turns on the edge its pivot (the id's position) lies at, whatever side the
// agent opens it from; a pivot near the middle leaves the agent-side rule.
TEST(SceneBuilder, ACabinetDoorIsHingedAtItsPivot) {
  const auto hinge_of = [](const std::string& id, const Vec3& pivot) {
    Plan plan({id});
    MetadataObject cabinet = furniture(id, "Cabinet", pivot, Vec3(0.24, 0.34, 0.02));
    cabinet.box.center.x() = -1.294;
    cabinet.flags.openable = true;
    cabinet.flags.receptacle = true;
    plan.sources.metadata.push_back(cabinet);
    plan.sources.layout.openable[id] = OpenablePose{-0.75, -0.5, 180, 30};
    const SceneAsset asset = build_scene_asset(plan.sources);
    return plan.find(asset, "Cabinet")->hinge;
  };
  EXPECT_TRUE(hinge_of("Cabinet|-01.05|+00.00|-01.33", Vec3(-1.053, 0.0, -1.334))
                  .isApprox(Vec3(1.0, 0.0, 0.0)));
  EXPECT_TRUE(hinge_of("Cabinet|-01.29|+00.00|-01.33", Vec3(-1.294, 0.0, -1.334))
                  .isApprox(Vec3(-1.0, 0.0, 0.0)));
}

// A corner window's metadata box spans both its walls and the room's corner between; it is
// flattened to a panel against the face its id stands at. A thin window is left alone.
TEST(SceneBuilder, ACornerWindowsBoxIsFlattenedAgainstItsWall) {
  Plan plan({});
  plan.sources.metadata.push_back(furniture("Window|+00.48|+01.41|-01.93", "Window",
                                            Vec3(0.48, 0.82, -1.93), Vec3(1.38, 0.59, 1.38)));
  plan.sources.metadata.back().box.center = Vec3(0.59, 1.41, -0.58);
  plan.sources.metadata.push_back(furniture("Window|+01.93|+01.41|+02.00", "Window",
                                            Vec3(1.93, 0.82, 2.0), Vec3(0.05, 0.59, 0.8)));
  const SceneAsset asset = build_scene_asset(plan.sources);
  ASSERT_EQ(asset.objects.size(), 2u);
  const OrientedBox& corner = asset.objects[0].box;
  EXPECT_NEAR(corner.half_extents.z(), 0.025, 1e-12);
  EXPECT_NEAR(corner.center.z(), -0.58 - 1.38 + 0.025, 1e-9);
  EXPECT_EQ(corner.half_extents.x(), 1.38);
  EXPECT_EQ(asset.objects[1].box.half_extents, Vec3(0.05, 0.59, 0.8));
}

// A shelf's box is the space above its board: it becomes the board under it, its top at
// the box's bottom, where the pivot is. A shelf whose pivot lies far from its box is left
// alone.
TEST(SceneBuilder, AShelfsBoxBecomesTheBoardUnderIt) {
  Plan plan({});
  plan.sources.metadata.push_back(furniture("Shelf|+03.69|+00.16|+01.64", "Shelf",
                                            Vec3(3.69, 0.16, 1.64), Vec3(0.08, 0.15, 0.4)));
  plan.sources.metadata.push_back(furniture("Shelf|+01.55|+01.40|+00.38", "Shelf",
                                            Vec3(1.55, 0.40, 0.38), Vec3(0.08, 0.09, 0.4)));
  const SceneAsset asset = build_scene_asset(plan.sources);
  ASSERT_EQ(asset.objects.size(), 2u);
  const OrientedBox& board = asset.objects[0].box;
  EXPECT_NEAR(board.min_y(), 0.14, 1e-9);
  EXPECT_NEAR(board.max_y(), 0.16, 1e-9);
  EXPECT_EQ(board.half_extents.x(), 0.08);
  EXPECT_EQ(asset.objects[1].box.half_extents, Vec3(0.08, 0.09, 0.4));
}

// A cabinet under a sink whose box reaches up into the basin stops at the basin's bottom,
// so what lies in the basin shows; a cabinet beside it keeps its box.
TEST(SceneBuilder, ACabinetUnderASinkStopsBelowItsBasin) {
  Plan plan({});
  plan.sources.metadata.push_back(furniture("Sink|-01.90|+00.97|-01.50|SinkBasin", "SinkBasin",
                                            Vec3(-1.9, 0.75, -1.5), Vec3(0.2, 0.07, 0.35)));
  plan.sources.metadata.push_back(furniture("Cabinet|-01.55|+00.50|-01.97", "Cabinet",
                                            Vec3(-1.74, 0.12, -1.5), Vec3(0.22, 0.375, 0.47)));
  plan.sources.metadata.push_back(furniture("Cabinet|-00.55|+00.50|-01.97", "Cabinet",
                                            Vec3(-0.74, 0.12, -1.5), Vec3(0.22, 0.375, 0.47)));
  const SceneAsset asset = build_scene_asset(plan.sources);
  ASSERT_EQ(asset.objects.size(), 3u);
  EXPECT_NEAR(asset.objects[1].box.max_y(), 0.74, 1e-9);
  EXPECT_NEAR(asset.objects[1].box.min_y(), 0.12, 1e-9);
  EXPECT_NEAR(asset.objects[2].box.max_y(), 0.87, 1e-9);
}

// A loft bed's box over the desk standing under it starts above the desk; a bed with
// nothing under it keeps its box.
TEST(SceneBuilder, ALoftBedStartsAboveTheFurnitureUnderIt) {
  Plan plan({});
  plan.sources.metadata.push_back(
      furniture("Bed|-00.88|+01.65|+02.17", "Bed", Vec3(-0.88, 0.0, 2.08), Vec3(0.6, 0.98, 1.2)));
  plan.sources.metadata.push_back(
      furniture("Desk|-00.80|+00.00|+01.60", "Desk", Vec3(-0.8, 0.0, 1.6), Vec3(0.3, 0.51, 0.5)));
  plan.sources.metadata.push_back(
      furniture("Bed|+01.50|+00.00|-00.90", "Bed", Vec3(1.5, 0.0, -0.9), Vec3(0.9, 0.3, 1.0)));
  const SceneAsset asset = build_scene_asset(plan.sources);
  ASSERT_EQ(asset.objects.size(), 3u);
  EXPECT_NEAR(asset.objects[0].box.min_y(), 1.02, 1e-9);
  EXPECT_NEAR(asset.objects[0].box.max_y(), 1.96, 1e-9);
  EXPECT_NEAR(asset.objects[2].box.min_y(), 0.0, 1e-9);
}

// A basin box reaching far past its bathtub's (FloorPlan419's runs from the world's origin)
// is cut to the bathtub's; a sink basin a little over its sink's keeps its box.
TEST(SceneBuilder, ABasinBoxFarPastItsBathtubIsCutToIt) {
  Plan plan({});
  plan.sources.metadata.push_back(furniture("Bathtub|-00.98|-00.72|-02.93", "Bathtub",
                                            Vec3(-1.2, -0.17, -2.98), Vec3(1.22, 0.32, 0.5)));
  MetadataObject basin = furniture("Bathtub|-00.98|-00.72|-02.93|BathtubBasin", "BathtubBasin",
                                   Vec3(-1.23, 0.05, -2.99), Vec3(1.08, 0.2, 1.6));
  basin.box.center = Vec3(-1.08, 0.2, -1.6);
  plan.sources.metadata.push_back(basin);
  plan.sources.metadata.push_back(
      furniture("Sink|+00.50|+00.90|+01.00", "Sink", Vec3(0.5, 0.0, 1.0), Vec3(0.3, 0.45, 0.2)));
  plan.sources.metadata.push_back(furniture("Sink|+00.50|+00.90|+01.00|SinkBasin", "SinkBasin",
                                            Vec3(0.5, 0.75, 0.9), Vec3(0.25, 0.07, 0.2)));
  const SceneAsset asset = build_scene_asset(plan.sources);
  const auto find = [&](const std::string& id) {
    const auto it = std::find_if(asset.objects.begin(), asset.objects.end(),
                                 [&](const StaticObject& o) { return o.object_id == id; });
    EXPECT_NE(it, asset.objects.end()) << id;
    return it->box.bounds();
  };
  const auto tub = find("Bathtub|-00.98|-00.72|-02.93|BathtubBasin");
  EXPECT_NEAR(tub[0].z(), -3.2, 1e-9);
  EXPECT_NEAR(tub[1].z(), -2.48, 1e-9);
  EXPECT_NEAR(tub[0].x(), -2.16, 1e-9);
  EXPECT_NEAR(tub[1].x(), 0.0, 1e-9);
  const auto sink = find("Sink|+00.50|+00.90|+01.00|SinkBasin");
  EXPECT_NEAR(sink[0].z(), 0.7, 1e-9);
}

}  // namespace
}  // namespace hlsm
