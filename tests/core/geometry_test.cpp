#include "hlsm/core/geometry.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hlsm {
namespace {

// A 0.4 × 0.1 × 0.2 box turned a quarter about the vertical takes up 0.2 along x and 0.4
// along z of the world, and its own size in its own frame.
TEST(OrientedBox, ExtentAlongAFrameIsWhatItTakesUpThere) {
  OrientedBox box = OrientedBox::axis_aligned(Vec3(1.0, 0.5, -2.0), Vec3(0.2, 0.05, 0.1));
  box.axes = yaw_rotation(90.0);
  EXPECT_TRUE(box.extent_along(Mat3::Identity()).isApprox(Vec3(0.1, 0.05, 0.2), 1e-12));
  EXPECT_TRUE(box.extent_along(box.axes).isApprox(Vec3(0.2, 0.05, 0.1), 1e-12));
  const auto b = box.bounds();
  EXPECT_TRUE((b[1] - b[0]).isApprox(2.0 * box.extent_along(Mat3::Identity()), 1e-12));
}

// Along one direction: the half extent along each axis of a frame is that frame's column.
TEST(OrientedBox, HalfExtentAlongADirection) {
  OrientedBox box = OrientedBox::axis_aligned(Vec3(1.0, 0.5, -2.0), Vec3(0.2, 0.05, 0.1));
  box.axes = yaw_rotation(90.0);
  EXPECT_NEAR(box.half_extent_along(Vec3::UnitX()), 0.1, 1e-12);
  EXPECT_NEAR(box.half_extent_along(Vec3::UnitY()), 0.05, 1e-12);
  const Vec3 diagonal = Vec3(1.0, 0.0, 1.0).normalized();
  EXPECT_NEAR(box.half_extent_along(diagonal), (0.2 + 0.1) / std::sqrt(2.0), 1e-12);
}

// Footprints overlap whatever the heights: a cabinet under a basin, not one beside it.
TEST(OrientedBox, FootprintsOverlapInXAndZAlone) {
  const OrientedBox basin = OrientedBox::axis_aligned(Vec3(0.0, 0.9, 0.0), Vec3(0.2, 0.01, 0.2));
  const OrientedBox under = OrientedBox::axis_aligned(Vec3(0.3, 0.4, 0.1), Vec3(0.15, 0.4, 0.3));
  const OrientedBox beside = OrientedBox::axis_aligned(Vec3(0.5, 0.4, 0.0), Vec3(0.2, 0.4, 0.2));
  EXPECT_TRUE(footprints_overlap(basin, under));
  EXPECT_TRUE(footprints_overlap(under, basin));
  EXPECT_FALSE(footprints_overlap(basin, beside));
}

// Turned about the vertical (or upside down) a box stands upright; tipped over it does not.
TEST(OrientedBox, UprightWhenItsSecondAxisIsVertical) {
  OrientedBox box;
  box.axes = yaw_rotation(37.0);
  EXPECT_TRUE(box.upright());
  box.axes = euler_rotation(Vec3(180.0, 0.0, 0.0));
  EXPECT_TRUE(box.upright());
  box.axes = euler_rotation(Vec3(0.0, 0.0, 30.0));
  EXPECT_FALSE(box.upright());
}

}  // namespace
}  // namespace hlsm
