// Slice calibration: rows turned in metres, and only the named types' rows.

#include "hlsm/sim/assets/slice_calibration.h"

#include <gtest/gtest.h>

namespace hlsm {
namespace {

TEST(TurnedRow, TurnsTheRowInMetresNotInFractions) {
  // Slices 2 cm apart along x in a box twice as long along x as along z.
  const Vec3 half(0.1, 0.05, 0.05);
  SliceRow row;
  row.first = Vec3(-0.3, 0.0, 0.0);
  row.step = Vec3(0.2, 0.0, 0.0);
  const SliceRow turned = turned_row(row, half, 1);
  // A quarter turn takes +x to -z: the first slice 3 cm along +z, then 2 cm steps to -z.
  EXPECT_TRUE(turned.first.cwiseProduct(half).isApprox(Vec3(0.0, 0.0, 0.03)));
  EXPECT_TRUE(turned.step.cwiseProduct(half).isApprox(Vec3(0.0, 0.0, -0.02)));
  const SliceRow round = turned_row(turned, half, 3);
  EXPECT_TRUE(round.first.isApprox(row.first));
  EXPECT_TRUE(round.step.isApprox(row.step));
}

TEST(TurnSliceRows, TurnsOnlyTheNamedTypesRows) {
  SceneAsset asset;
  for (const char* type : {"Knife", "Apple"}) {
    asset.movables.emplace_back().object_type = type;
  }
  asset.movables[1].half_extents = Vec3(0.05, 0.05, 0.05);
  SliceRow row;
  row.first = Vec3(-0.6, 0.0, 0.0);
  row.step = Vec3(0.2, 0.0, 0.0);
  asset.movables[1].slice_row = row;
  turn_slice_rows(&asset, {{"Apple", 2}, {"Knife", 1}});
  ASSERT_TRUE(asset.movables[1].slice_row);
  EXPECT_TRUE(asset.movables[1].slice_row->first.isApprox(Vec3(0.6, 0.0, 0.0)));
  EXPECT_TRUE(asset.movables[1].slice_row->step.isApprox(Vec3(-0.2, 0.0, 0.0)));
  // The knife has no row to turn.
  EXPECT_FALSE(asset.movables[0].slice_row);
}

}  // namespace
}  // namespace hlsm
