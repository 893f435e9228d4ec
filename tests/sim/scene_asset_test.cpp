#include "hlsm/sim/scene/scene_asset.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hlsm/core/error.h"
#include "hlsm/sim/assets/scene_library.h"

#include "scene_fixture.h"
#include "test_support.h"

namespace hlsm {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

// The kitchen, with every kind of field set to something other than its default.
SceneAsset full_asset() {
  SceneAsset a = hlsm::testing::kitchen_asset();
  a.objects[0].match = IdMatch::kNearest;
  a.objects[1].match = IdMatch::kUnreferenced;
  a.objects[2].is_open = true;
  a.objects[3].match = IdMatch::kSynthesized;
  a.objects[3].source_id = "";
  a.objects[6].is_toggled = true;
  a.objects[6].match = IdMatch::kRenamed;
  a.objects[5].box.axes = yaw_rotation(30.0);
  a.objects[5].box.center = {0.1234567890123, 0.35, -1.000000001};
  a.objects[4].flags.sliceable = true;
  a.objects[4].flags.pickupable = true;
  a.objects[2].drop_point = Vec3(0.01, -0.7, 1.0 / 3.0);
  a.objects[2].drop_points_by_type = {{"Apple", Vec3(-0.1, -0.7, 0.2)}, {"Mug", Vec3(0, 0, 0)}};
  a.objects[0].surface_drops = {{0.25, -1.5, 90, 45, "Apple", Vec3(0.1, 0.0, -1.0 / 3.0)},
                                {-0.5, 0.75, 270, 30, "", Vec3(-0.2, 0.0, 0.05)}};
  a.objects[0].surface_levels = {0.84, 1.0 / 3.0};
  MovableReference& m = a.movables[0];
  m.local_axes = yaw_rotation(-45.0);
  m.is_open = true;
  m.is_toggled = true;
  m.slice_row = SliceRow{Vec3(0.1, -0.002, 1.0 / 7.0), Vec3(0.16, 0.0, -0.08)};
  m.settles = true;
  MovableReference knife;
  knife.object_type = "Knife";
  knife.position = {-1.0 / 3.0, 0.91, 0.85};
  knife.half_extents = {0.1, 0.01, 0.02};
  knife.flags.pickupable = true;
  a.movables.push_back(knife);
  return a;
}

void expect_flags_eq(const ObjectFlags& a, const ObjectFlags& b, const std::string& what) {
  EXPECT_EQ(a.pickupable, b.pickupable) << what;
  EXPECT_EQ(a.receptacle, b.receptacle) << what;
  EXPECT_EQ(a.openable, b.openable) << what;
  EXPECT_EQ(a.toggleable, b.toggleable) << what;
  EXPECT_EQ(a.sliceable, b.sliceable) << what;
}

void expect_box_eq(const OrientedBox& a, const OrientedBox& b, const std::string& what) {
  EXPECT_EQ(a.center, b.center) << what;
  EXPECT_EQ(a.axes, b.axes) << what;
  EXPECT_EQ(a.half_extents, b.half_extents) << what;
}

TEST(SceneAsset, JsonRoundTripIsExact) {
  const SceneAsset a = full_asset();
  const SceneAsset b = scene_asset_from_json(scene_asset_to_json(a), "FloorPlan7.json");
  EXPECT_EQ(b.floor_plan, a.floor_plan);
  EXPECT_EQ(b.scene_num, a.scene_num);
  EXPECT_EQ(b.room_type, a.room_type);
  EXPECT_EQ(b.input_stamp, a.input_stamp);
  EXPECT_EQ(b.floor_y, a.floor_y);
  EXPECT_EQ(b.ceiling_y, a.ceiling_y);
  ASSERT_EQ(b.objects.size(), a.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const StaticObject& x = a.objects[i];
    const StaticObject& y = b.objects[i];
    EXPECT_EQ(y.object_id, x.object_id);
    EXPECT_EQ(y.object_type, x.object_type) << x.object_id;
    EXPECT_EQ(y.source_id, x.source_id) << x.object_id;
    EXPECT_EQ(y.match, x.match) << x.object_id;
    expect_box_eq(y.box, x.box, x.object_id);
    expect_flags_eq(y.flags, x.flags, x.object_id);
    EXPECT_EQ(y.is_open, x.is_open) << x.object_id;
    EXPECT_EQ(y.is_toggled, x.is_toggled) << x.object_id;
    EXPECT_EQ(y.front, x.front) << x.object_id;
    EXPECT_EQ(y.drop_point, x.drop_point) << x.object_id;
    EXPECT_EQ(y.drop_points_by_type, x.drop_points_by_type) << x.object_id;
    EXPECT_EQ(y.surface_levels, x.surface_levels) << x.object_id;
    ASSERT_EQ(y.surface_drops.size(), x.surface_drops.size()) << x.object_id;
    for (std::size_t k = 0; k < x.surface_drops.size(); ++k) {
      const SurfaceDrop& p = x.surface_drops[k];
      const SurfaceDrop& q = y.surface_drops[k];
      EXPECT_EQ(q.x, p.x);
      EXPECT_EQ(q.z, p.z);
      EXPECT_EQ(q.rotation, p.rotation);
      EXPECT_EQ(q.horizon, p.horizon);
      EXPECT_EQ(q.object_type, p.object_type);
      EXPECT_EQ(q.point, p.point);
    }
  }
  ASSERT_EQ(b.movables.size(), a.movables.size());
  for (std::size_t i = 0; i < a.movables.size(); ++i) {
    const MovableReference& x = a.movables[i];
    const MovableReference& y = b.movables[i];
    EXPECT_EQ(y.object_type, x.object_type);
    EXPECT_EQ(y.position, x.position) << x.object_type;
    EXPECT_EQ(y.half_extents, x.half_extents) << x.object_type;
    EXPECT_EQ(y.pivot_to_center, x.pivot_to_center) << x.object_type;
    EXPECT_EQ(y.local_axes, x.local_axes) << x.object_type;
    expect_flags_eq(y.flags, x.flags, x.object_type);
    EXPECT_EQ(y.is_open, x.is_open) << x.object_type;
    EXPECT_EQ(y.is_toggled, x.is_toggled) << x.object_type;
    EXPECT_EQ(y.settles, x.settles) << x.object_type;
    ASSERT_EQ(y.slice_row.has_value(), x.slice_row.has_value()) << x.object_type;
    if (x.slice_row) {
      EXPECT_EQ(y.slice_row->first, x.slice_row->first) << x.object_type;
      EXPECT_EQ(y.slice_row->step, x.slice_row->step) << x.object_type;
    }
  }
  EXPECT_EQ(b.navigable, a.navigable);
  ASSERT_EQ(b.walls.size(), a.walls.size());
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    EXPECT_EQ(b.walls[i].x0, a.walls[i].x0);
    EXPECT_EQ(b.walls[i].z0, a.walls[i].z0);
    EXPECT_EQ(b.walls[i].x1, a.walls[i].x1);
    EXPECT_EQ(b.walls[i].z1, a.walls[i].z1);
  }
  // And the text is stable: writing the parsed asset gives the same text.
  EXPECT_EQ(scene_asset_to_json(b), scene_asset_to_json(a));
}

TEST(SceneAsset, FindsStaticObjectsById) {
  const SceneAsset a = hlsm::testing::kitchen_asset();
  const StaticObject* fridge = a.find(hlsm::testing::kFridge);
  ASSERT_NE(fridge, nullptr);
  EXPECT_EQ(fridge->object_type, "Fridge");
  EXPECT_EQ(a.find("Fridge|+09.00|+00.00|+00.00"), nullptr);
}

TEST(SceneAsset, RoomTypeIsDerivedFromTheSceneNumber) {
  SceneAsset a = hlsm::testing::kitchen_asset();
  a.floor_plan = "FloorPlan412";
  a.scene_num = 412;
  a.room_type = RoomType::kKitchen;  // inconsistent on purpose: the number decides
  EXPECT_EQ(scene_asset_from_json(scene_asset_to_json(a), "a").room_type, RoomType::kBathroom);
}

// Parses `text` expecting a DataError on `field`; returns its message.
std::string data_error(const std::string& text, const std::string& field) {
  try {
    scene_asset_from_json(text, "FloorPlan7.json");
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), "FloorPlan7.json");
    EXPECT_EQ(e.field(), field) << e.what();
    if (!field.empty()) {
      EXPECT_THAT(e.what(), HasSubstr(field));
    }
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a DataError, got: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected a DataError on " << field;
  return "";
}

TEST(SceneAsset, WrongFormatVersionThrows) {
  json j = json::parse(scene_asset_to_json(full_asset()));
  j["format_version"] = SceneAsset::kFormatVersion + 1;
  EXPECT_THAT(data_error(j.dump(), "format_version"), HasSubstr("rebuild"));
  j["format_version"] = "1";
  data_error(j.dump(), "format_version");
}

TEST(SceneAsset, MissingFieldsThrowNamingTheField) {
  const json full = json::parse(scene_asset_to_json(full_asset()));
  {
    json j = full;
    j.erase("format_version");
    EXPECT_THAT(data_error(j.dump(), "format_version"), HasSubstr("missing"));
  }
  {
    json j = full;
    j.erase("floor_y");
    EXPECT_THAT(data_error(j.dump(), "floor_y"), HasSubstr("missing"));
  }
  {
    json j = full;
    j.erase("navigable");
    data_error(j.dump(), "navigable");
  }
  {
    json j = full;
    j["objects"][2].erase("box");
    EXPECT_THAT(data_error(j.dump(), "objects[2].box"), HasSubstr("missing"));
  }
  {
    json j = full;
    j["objects"][1]["flags"].erase("sliceable");
    data_error(j.dump(), "objects[1].flags.sliceable");
  }
  {
    json j = full;
    j["objects"][0]["box"].erase("half_extents");
    data_error(j.dump(), "objects[0].box.half_extents");
  }
  {
    json j = full;
    j["movables"][1].erase("local_axes");
    data_error(j.dump(), "movables[1].local_axes");
  }
}

TEST(SceneAsset, MistypedFieldsThrowNamingTheField) {
  const json full = json::parse(scene_asset_to_json(full_asset()));
  {
    json j = full;
    j["scene_num"] = "seven";
    data_error(j.dump(), "scene_num");
  }
  {
    json j = full;
    j["objects"][0]["front"] = json::array({1, 2});
    data_error(j.dump(), "objects[0].front");
  }
  {
    json j = full;
    j["objects"][2]["drop_point"] = "middle";
    data_error(j.dump(), "objects[2].drop_point");
  }
  {
    json j = full;
    j["objects"][2]["drop_points_by_type"]["Apple"] = json::array({1, 2});
    data_error(j.dump(), "objects[2].drop_points_by_type.Apple");
  }
  {
    json j = full;
    j["objects"][0]["surface_drops"][1]["rotation"] = 90.5;
    data_error(j.dump(), "objects[0].surface_drops[1].rotation");
  }
  {
    json j = full;
    j["objects"][0].erase("surface_drops");
    data_error(j.dump(), "objects[0].surface_drops");
  }
  {
    json j = full;
    j["objects"][0]["surface_levels"][1] = "low";
    data_error(j.dump(), "objects[0].surface_levels[1]");
  }
  {
    json j = full;
    j["movables"][0]["slice_row"]["step"] = "along";
    data_error(j.dump(), "movables[0].slice_row.step");
  }
  {
    json j = full;
    j["movables"][1].erase("settles");
    data_error(j.dump(), "movables[1].settles");
  }
  {
    json j = full;
    j["objects"][0]["match"] = "roughly";
    EXPECT_THAT(data_error(j.dump(), "objects[0].match"), HasSubstr("roughly"));
  }
  {
    json j = full;
    j["navigable"][3] = json::array({1});
    data_error(j.dump(), "navigable[3]");
  }
  {
    json j = full;
    j["walls"][1] = json::array({1.0, 2.0});
    data_error(j.dump(), "walls[1]");
  }
  {
    json j = full;
    j["objects"][0]["box"]["axes"][1] = json::array({0.0, 1.0});
    data_error(j.dump(), "objects[0].box.axes");
  }
}

// Disabled: fails today. scene_asset_from_json checks a wall's size but not its entries'
// types, so ["a", 0, 1, 0] escapes as nlohmann's type_error instead of a DataError on
// walls[1]. Enable once the reader validates them.
TEST(SceneAsset, NonNumericWallThrowsNamingTheField) {
  json j = json::parse(scene_asset_to_json(full_asset()));
  j["walls"][1] = json::array({"a", 0.0, 1.0, 0.0});
  data_error(j.dump(), "walls[1]");
}

TEST(SceneAsset, TruncatedTextThrows) {
  const std::string text = scene_asset_to_json(full_asset());
  EXPECT_THAT(data_error(text.substr(0, text.size() / 2), ""), HasSubstr("malformed JSON"));
  EXPECT_THAT(data_error("", ""), HasSubstr("malformed JSON"));
  data_error("[]", "");  // not an object
}

TEST(SceneAsset, RoomTypeOfSceneNumbers) {
  EXPECT_EQ(room_type_of(1), RoomType::kKitchen);
  EXPECT_EQ(room_type_of(30), RoomType::kKitchen);
  EXPECT_EQ(room_type_of(201), RoomType::kLivingRoom);
  EXPECT_EQ(room_type_of(230), RoomType::kLivingRoom);
  EXPECT_EQ(room_type_of(301), RoomType::kBedroom);
  EXPECT_EQ(room_type_of(330), RoomType::kBedroom);
  EXPECT_EQ(room_type_of(401), RoomType::kBathroom);
  EXPECT_EQ(room_type_of(430), RoomType::kBathroom);
  EXPECT_EQ(room_type_name(RoomType::kKitchen), "kitchen");
  EXPECT_EQ(room_type_name(RoomType::kLivingRoom), "living_room");
  EXPECT_EQ(room_type_name(RoomType::kBedroom), "bedroom");
  EXPECT_EQ(room_type_name(RoomType::kBathroom), "bathroom");
  EXPECT_EQ(id_match_name(IdMatch::kExact), "exact");
  EXPECT_EQ(id_match_name(IdMatch::kSynthesized), "synthesized");
  EXPECT_EQ(id_match_name(IdMatch::kRenamed), "renamed");
}

// --- SceneLibrary ----------------------------------------------------------------------

SceneAsset plan(int number, const std::string& stamp) {
  SceneAsset a = hlsm::testing::kitchen_asset();
  a.floor_plan = "FloorPlan" + std::to_string(number);
  a.scene_num = number;
  a.room_type = room_type_of(number);
  a.input_stamp = stamp;
  return a;
}

TEST(SceneLibrary, LoadsAssetsFromADirectory) {
  hlsm::testing::TempDir dir;
  dir.write("FloorPlan7.json", scene_asset_to_json(plan(7, "s1")));
  dir.write("FloorPlan10.json", scene_asset_to_json(plan(10, "s1")));
  dir.write("FloorPlan2.json", scene_asset_to_json(plan(2, "s1")));
  dir.write("FloorPlan301.json", scene_asset_to_json(plan(301, "s1")));
  dir.write("index.json", R"({"input_stamp": "s1", "floor_plans": []})");
  const SceneLibrary library = SceneLibrary::from_directory(dir.path(), "s1");
  EXPECT_EQ(library.stamp(), "s1");
  EXPECT_EQ(library.directory(), dir.path());
  EXPECT_EQ(library.floor_plans(),
            (std::vector<std::string>{"FloorPlan2", "FloorPlan7", "FloorPlan10", "FloorPlan301"}));
  const SceneAsset& a = library.scene("FloorPlan301");
  EXPECT_EQ(a.floor_plan, "FloorPlan301");
  EXPECT_EQ(a.room_type, RoomType::kBedroom);
  EXPECT_EQ(a.objects.size(), hlsm::testing::kitchen_asset().objects.size());
  // Cached: the same object the second time.
  EXPECT_EQ(&library.scene("FloorPlan301"), &a);
}

TEST(SceneLibrary, UnknownFloorPlanThrows) {
  hlsm::testing::TempDir dir;
  dir.write("FloorPlan7.json", scene_asset_to_json(plan(7, "s1")));
  const SceneLibrary library = SceneLibrary::from_directory(dir.path(), "s1");
  try {
    library.scene("FloorPlan8");
    ADD_FAILURE() << "expected an hlsm::Error";
  } catch (const DataError& e) {
    ADD_FAILURE() << "expected a plain hlsm::Error, got a DataError: " << e.what();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown scene"));
    EXPECT_THAT(e.what(), HasSubstr("FloorPlan8"));
  }
}

TEST(SceneLibrary, StaleAssetThrows) {
  hlsm::testing::TempDir dir;
  dir.write("FloorPlan7.json", scene_asset_to_json(plan(7, "old-stamp")));
  const SceneLibrary library = SceneLibrary::from_directory(dir.path(), "new-stamp");
  try {
    library.scene("FloorPlan7");
    ADD_FAILURE() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("stale"));
    EXPECT_EQ(e.field(), "input_stamp");
    EXPECT_THAT(e.file(), HasSubstr("FloorPlan7.json"));
  }
  // With no stamp to check against, the asset loads as it is.
  const SceneLibrary any = SceneLibrary::from_directory(dir.path(), "");
  EXPECT_EQ(any.scene("FloorPlan7").input_stamp, "old-stamp");
}

TEST(SceneLibrary, AssetOfAnotherFloorPlanThrows) {
  hlsm::testing::TempDir dir;
  dir.write("FloorPlan8.json", scene_asset_to_json(plan(7, "s1")));
  const SceneLibrary library = SceneLibrary::from_directory(dir.path(), "s1");
  try {
    library.scene("FloorPlan8");
    ADD_FAILURE() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_EQ(e.field(), "floor_plan");
    EXPECT_THAT(e.what(), HasSubstr("FloorPlan7"));
  }
}

TEST(SceneLibrary, MalformedAssetThrowsDataError) {
  hlsm::testing::TempDir dir;
  const std::string text = scene_asset_to_json(plan(7, "s1"));
  dir.write("FloorPlan7.json", text.substr(0, text.size() - 10));
  const SceneLibrary library = SceneLibrary::from_directory(dir.path(), "s1");
  try {
    library.scene("FloorPlan7");
    ADD_FAILURE() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_THAT(e.file(), HasSubstr("FloorPlan7.json"));
    EXPECT_THAT(e.what(), HasSubstr("malformed JSON"));
  }
}

TEST(SceneLibrary, CacheDirectoryPrefersTheFlag) {
  EXPECT_EQ(cache_directory("/tmp/somewhere"), std::filesystem::path("/tmp/somewhere"));
  EXPECT_FALSE(cache_directory().empty());
}

}  // namespace
}  // namespace hlsm
