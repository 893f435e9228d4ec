// Shape calibration on the real data: the built library's calibration.json (from the scenes
// the scenes.build fixture compiled, or a temporary build when run by hand).

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hlsm/core/ontology.h"
#include "hlsm/core/paths.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/assets/shape_calibration.h"
#include "hlsm/sim/assets/slice_calibration.h"
#include "hlsm/sim/scene/scene_asset.h"

#include "test_support.h"

namespace hlsm {
namespace {

// On the real data: the built library's calibration turns butter knives a quarter, and
// the turn makes their boxes match ALFRED's bboxes far better; fitted slice rows (turned
// where a scene's model is cut along another axis) put the slice the expert picks nearest
// its recorded bbox far more often.
TEST(ShapeCalibrationIntegration, TurnsButterKnivesToMatchTheRecordedBboxes) {
  const auto shared = testing::shared_data();
  if (!shared) {
    GTEST_SKIP() << "shared data not found (set HLSM_SHARED): integration test skipped";
  }
  const testing::SceneCache cache;
  SceneLibrary::open(*shared, cache.path());
  const auto dir = cache.path() / "scenes" / scene_input_stamp(*shared);
  const auto calibration = nlohmann::json::parse(read_file(dir / "calibration.json"));
  const auto& knife = calibration.at("movable_shapes").at("ButterKnife");
  EXPECT_GE(knife.at("samples").get<int>(), 100);
  EXPECT_EQ(knife.at("quarter_turns").get<int>() % 2, 1);
  const auto iou = knife.at("mean_bbox_iou_by_quarter_turn").get<std::vector<double>>();
  EXPECT_GT(knife.at("mean_bbox_iou_turned_and_moved").get<double>(), iou[0] + 0.3);
  EXPECT_GT(calibration.at("placed_bbox_iou").at("Microwave").at("samples").get<int>(), 100);
  // Judged by the cylinder drawn in it, a salt shaker's box is slimmed: its model is
  // thinner than the box 5.0's metadata gives it.
  EXPECT_LT(calibration.at("movable_shapes").at("SaltShaker").at("girth").get<double>(), 1.0);
  // Basins' walls are lowered to where the recorded bboxes show their masks end.
  for (const char* type : {"SinkBasin", "BathtubBasin"}) {
    const auto& rim = calibration.at("basin_rims").at(type);
    EXPECT_GE(rim.at("samples").get<int>(), 100) << type;
    EXPECT_GT(rim.at("lowered").get<double>(), 0.5) << type;
    EXPECT_GT(rim.at("mean_bbox_iou").get<double>(),
              rim.at("mean_bbox_iou_before").get<double>() + 0.1)
        << type;
  }
  // Some scenes' butter knives lie half round from the others', and gain from the turn.
  int turned = 0;
  for (const auto& [plan, types] : calibration.at("scene_turns").items()) {
    if (types.contains("ButterKnife")) {
      ++turned;
      EXPECT_EQ(types.at("ButterKnife").at("quarter_turns").get<int>(), 2) << plan;
      EXPECT_GT(types.at("ButterKnife").at("mean_bbox_iou").get<double>(),
                types.at("ButterKnife").at("mean_bbox_iou_before").get<double>() + 0.05)
          << plan;
    }
  }
  EXPECT_GE(turned, 3);
  // Drop points per object type put what the expert left in a fridge where it shows.
  EXPECT_GT(calibration.at("typed_drop_points").get<int>(), 100);
  // and per pose on surfaces.
  EXPECT_GT(calibration.at("surface_drops").get<int>(), 20);
  EXPECT_GT(calibration.at("placed_bbox_iou").at("Fridge").at("mean_bbox_iou").get<double>(), 0.4);
  // Slices put in a fridge, located on the shelf they were put on, get points of their own
  // type in many fridges.
  int fridge_slice_points = 0;
  int floor_plan_18_slice_points = 0;
  std::set<std::string> floor_plan_27_slice_points;
  // Knives' 2.1 pivots stand above where their blades rest: the calibration brings them
  // down, by a fitted lift or by settling them onto what they lie on; apples do not float.
  const auto& floating = calibration.at("floating_types");
  const double knife_lift = calibration.at("movable_shapes").at("Knife").at("lift").get<double>();
  EXPECT_TRUE(floating.contains("Knife") || knife_lift < 0.0);
  EXPECT_FALSE(floating.contains("Apple"));
  // Every drop point lies in its receptacle (samples a misleading bbox puts outside are
  // left out).
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind("FloorPlan", 0) != 0) {
      continue;
    }
    const SceneAsset asset =
        scene_asset_from_json(read_file(entry.path()), entry.path().filename().string());
    for (const StaticObject& o : asset.objects) {
      std::vector<Vec3> points;
      if (o.drop_point) {
        points.push_back(*o.drop_point);
      }
      for (const auto& [type, p] : o.drop_points_by_type) {
        points.push_back(p);
      }
      if (o.object_type == "Fridge") {
        for (const auto& [type, p] : o.drop_points_by_type) {
          fridge_slice_points += unsliced_type(type) != type ? 1 : 0;
          floor_plan_18_slice_points +=
              asset.floor_plan == "FloorPlan18" && unsliced_type(type) != type ? 1 : 0;
          if (asset.floor_plan == "FloorPlan27" && unsliced_type(type) != type) {
            floor_plan_27_slice_points.insert(type);
          }
        }
      }
      for (const Vec3& p : points) {
        EXPECT_TRUE(((p.cwiseAbs() - o.box.half_extents).array() <= 0.05 + 1e-9).all())
            << asset.floor_plan << " " << o.object_id << ": " << p.transpose();
      }
    }
  }
  // Slices in fridges get points of their own (23 from one pass, 37 from two): FloorPlan18's
  // are seen at the horizon on its top shelf, which only the second pass places them on.
  EXPECT_GE(fridge_slice_points, 30);
  EXPECT_GE(floor_plan_18_slice_points, 2);
  // FloorPlan27's fridge shows its lettuce, potato and tomato slices as lines over a shelf's
  // edge: located by their tops and sides, they get points of their own.
  for (const char* type : {"LettuceSliced", "PotatoSliced", "TomatoSliced"}) {
    EXPECT_EQ(floor_plan_27_slice_points.count(type), 1U) << type;
  }
  // Slices lie in rows fitted to where the recorded bboxes show them.
  for (const char* type : {"Bread", "Potato", "Tomato"}) {
    const auto& fit = calibration.at("slice_rows").at(type);
    EXPECT_GE(fit.at("samples").get<int>(), 100) << type;
    EXPECT_FALSE(fit.at("row").is_null()) << type;
    EXPECT_GT(fit.at("nearest_slice_agreement").get<double>(),
              fit.at("nearest_slice_agreement_before").get<double>() + 0.3)
        << type;
  }
  // Some scenes' models are cut along another axis: their rows turn, each for a gain of
  // at least two fresh slice pickups.
  int rows_turned = 0;
  for (const auto& [plan, types] : calibration.at("scene_slice_turns").items()) {
    for (const auto& [type, fit] : types.items()) {
      ++rows_turned;
      const int samples = fit.at("samples").get<int>();
      EXPECT_GE(samples, kMinCalibrationSamples) << plan << " " << type;
      EXPECT_GE((fit.at("nearest_slice_agreement").get<double>() -
                 fit.at("nearest_slice_agreement_before").get<double>()) *
                    samples,
                kMinSliceTurnGain - 1e-9)
          << plan << " " << type;
    }
  }
  EXPECT_GE(rows_turned, 5);
}

}  // namespace
}  // namespace hlsm
