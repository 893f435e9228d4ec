// The interaction mask against a slow reference (CameraPose::to_map and VoxelMap::voxel_of
// at every bin depth) and hand-computed geometry.

#include "hlsm/lowlevel/interaction_mask.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include <gtest/gtest.h>

#include "hlsm/core/ontology.h"

#include "percept_fixtures.h"

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;

using testing::level_camera;

// Every pixel labelled `cls` where `has(u, v)`, nothing elsewhere; depth is irrelevant.
template <typename F>
Percept labelled(int cls, F has) {
  std::vector<int> labels(kW * kH, -1);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      if (has(u, v)) {
        labels[v * kW + u] = cls;
      }
    }
  }
  return Percept::from_labels(std::vector<float>(kW * kH, 2.0f), labels, kW, kH);
}

std::vector<float> one_voxel_mask(const Vec3& point, float value = 1.0f) {
  std::vector<float> mask(kNumVoxels, 0.0f);
  int x = 0;
  int y = 0;
  int z = 0;
  EXPECT_TRUE(VoxelMap::voxel_of(point, &x, &y, &z));
  mask[VoxelMap::index(x, y, z)] = value;
  return mask;
}

// The voxel part, summed over bin depths b * 0.1 m > 0.5 m, clamped: the slow way.
std::vector<float> reference_voxel_part(const std::vector<float>& mask, const CameraPose& camera) {
  const CameraIntrinsics k;
  std::vector<float> out(kW * kH, 0.0f);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      float sum = 0.0f;
      for (int b = 6; b < 50; ++b) {
        const double d = b * static_cast<double>(0.1f);
        const Vec3 p =
            camera.to_map(Vec3((u + 0.5 - k.cx) / k.focal * d, (v + 0.5 - k.cy) / k.focal * d, d));
        int x = 0;
        int y = 0;
        int z = 0;
        if (VoxelMap::voxel_of(p, &x, &y, &z)) {
          sum += mask[VoxelMap::index(x, y, z)];
        }
      }
      out[v * kW + u] = std::min(sum, 1.0f);
    }
  }
  return out;
}

int count(const std::vector<std::uint8_t>& m) {
  return static_cast<int>(std::count(m.begin(), m.end(), 1));
}

TEST(InteractionMask, OneVoxelAheadCoversItsPixelsWhereTheClassIs) {
  const int apple = class_index("Apple");
  const CameraPose camera = level_camera();
  // The voxel 2 m ahead at camera height: x 1.875..2.125, y -0.125..0.125, z 1.375..1.625.
  const auto mask = one_voxel_mask(camera.to_map(Vec3(0.0, 0.0, 2.0)));
  const auto all =
      interaction_mask(mask, labelled(apple, [](int, int) { return true; }), apple, camera);
  const auto reference = reference_voxel_part(mask, camera);
  int expected = 0;
  for (int i = 0; i < kW * kH; ++i) {
    // Every contributing pixel reaches 1 (a voxel value of 1), so the mask is exactly the
    // pixels whose ray meets the voxel at some bin depth.
    EXPECT_EQ(all[i], reference[i] > 0.3f ? 1 : 0) << i % kW << "," << i / kW;
    expected += reference[i] > 0.3f ? 1 : 0;
  }
  EXPECT_GT(expected, 100);
  EXPECT_EQ(count(all), expected);
  // By hand: the centre pixel meets it (bins 1.9, 2.0, 2.1 m); 25 px aside or up, the ray
  // is 25.5 / 259.8 * 1.9 = 0.19 m off axis even at the nearest of them: outside (the
  // voxel reaches 0.125 m either side, 0.05 m above the camera).
  EXPECT_EQ(all[150 * kW + 150], 1);
  EXPECT_EQ(all[150 * kW + 175], 0);
  EXPECT_EQ(all[150 * kW + 124], 0);
  EXPECT_EQ(all[124 * kW + 150], 0);
  EXPECT_EQ(all[150 * kW + 160], 1);
  EXPECT_EQ(all[0], 0);

  // Only the left half is segmented as the class: the right half of the voxel is dropped.
  const auto left =
      interaction_mask(mask, labelled(apple, [](int u, int) { return u < 150; }), apple, camera);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      EXPECT_EQ(left[v * kW + u], u < 150 ? all[v * kW + u] : 0) << u << "," << v;
    }
  }
  EXPECT_GT(count(left), 0);
  EXPECT_LT(count(left), count(all));
}

TEST(InteractionMask, PixelsOfAnotherClassAreExcluded) {
  const int apple = class_index("Apple");
  const int mug = class_index("Mug");
  const CameraPose camera = level_camera();
  const auto mask = one_voxel_mask(camera.to_map(Vec3(0.0, 0.0, 2.0)));
  const auto m =
      interaction_mask(mask, labelled(mug, [](int, int) { return true; }), apple, camera);
  EXPECT_EQ(count(m), 0);
  // Out-of-range classes give nothing either.
  EXPECT_EQ(count(interaction_mask(mask, labelled(mug, [](int, int) { return true; }), -1, camera)),
            0);
}

TEST(InteractionMask, EmptyMaskGivesNothing) {
  const int apple = class_index("Apple");
  const auto m =
      interaction_mask(std::vector<float>(kNumVoxels, 0.0f),
                       labelled(apple, [](int, int) { return true; }), apple, level_camera());
  ASSERT_EQ(m.size(), static_cast<std::size_t>(kW * kH));
  EXPECT_EQ(count(m), 0);
}

TEST(InteractionMask, MaskBehindTheCameraOrNearerThanHalfAMetreGivesNothing) {
  const int apple = class_index("Apple");
  const CameraPose camera = level_camera();
  const Percept p = labelled(apple, [](int, int) { return true; });
  EXPECT_EQ(count(interaction_mask(one_voxel_mask(Vec3(-2.0, 0.0, 1.5)), p, apple, camera)), 0);
  // Voxel x 0.125..0.375 m: only depths up to 0.375 meet it, under the minimum.
  EXPECT_EQ(count(interaction_mask(one_voxel_mask(Vec3(0.25, 0.0, 1.5)), p, apple, camera)), 0);
  // Voxel x 0.375..0.625 m: the 0.6 m bin meets it.
  EXPECT_GT(count(interaction_mask(one_voxel_mask(Vec3(0.5, 0.0, 1.5)), p, apple, camera)), 0);
  // The same voxel from 5 cm further forward spans depths 0.325..0.575 m: only the 0.5 m
  // bin would meet it, and 0.5 m itself is excluded (bins at b * 0.1 m, b >= 6).
  CameraPose forward = camera;
  forward.position.x() = 0.05;
  EXPECT_EQ(count(interaction_mask(one_voxel_mask(Vec3(0.5, 0.0, 1.5)), p, apple, forward)), 0);
  // 5 cm back (0.425..0.675 m) the 0.6 m bin meets it again.
  CameraPose back = camera;
  back.position.x() = -0.05;
  EXPECT_GT(count(interaction_mask(one_voxel_mask(Vec3(0.5, 0.0, 1.5)), p, apple, back)), 0);
}

TEST(InteractionMask, MatchesTheReferenceFromATiltedTurnedCamera) {
  const int apple = class_index("Apple");
  CameraPose camera;
  camera.position = Vec3(0.75, -0.5, 1.576);
  camera.yaw = M_PI / 2.0;
  camera.pitch = M_PI / 6.0;
  // A soft blob on the floor ahead and a little left: several voxels and values.
  std::vector<float> mask(kNumVoxels, 0.0f);
  const Vec3 floor_point = camera.position + Vec3(-0.3, 1.6, -1.576);
  int x0 = 0;
  int y0 = 0;
  int z0 = 0;
  ASSERT_TRUE(VoxelMap::voxel_of(floor_point, &x0, &y0, &z0));
  for (int dx = 0; dx < 2; ++dx) {
    for (int dy = 0; dy < 3; ++dy) {
      for (int dz = 0; dz < 2; ++dz) {
        mask[VoxelMap::index(x0 + dx, y0 + dy, z0 + dz)] = 0.15f + 0.07f * (dx + 2 * dy + 3 * dz);
      }
    }
  }
  const Percept p = labelled(apple, [](int u, int v) { return (u + v) % 3 != 0; });
  const auto m = interaction_mask(mask, p, apple, camera);
  const auto reference = reference_voxel_part(mask, camera);
  const float peak = *std::max_element(reference.begin(), reference.end());
  ASSERT_GT(peak, 0.0f);
  const float scale = 1.0f / (peak + 1e-10f);
  int expected = 0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const int i = v * kW + u;
      const bool in = (u + v) % 3 != 0 && reference[i] * scale > 0.3f;
      expected += in ? 1 : 0;
      EXPECT_EQ(m[i], in ? 1 : 0) << u << "," << v;
    }
  }
  EXPECT_GT(expected, 100);
  // The blob is below the horizon: in the lower part of the image.
  for (int v = 0; v < kH / 2; ++v) {
    for (int u = 0; u < kW; ++u) {
      EXPECT_EQ(m[v * kW + u], 0);
    }
  }
}

TEST(InteractionMask, MatchesTheReferenceForADenseMaskAroundTheCamera) {
  // Faint values everywhere, the camera inside the mask's box near the grid's edge: rays
  // run their full length (no sum reaches the clamp early) and leave the grid.
  const int apple = class_index("Apple");
  CameraPose camera;
  camera.position = Vec3(-6.5, 5.0, 1.576);
  camera.yaw = -M_PI / 3.0;
  camera.pitch = M_PI / 12.0;
  std::vector<float> mask(kNumVoxels, 0.0f);
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      for (int z = 0; z < kMapZ; ++z) {
        mask[VoxelMap::index(x, y, z)] = 0.004f * static_cast<float>(1 + (x + 2 * y + 3 * z) % 7);
      }
    }
  }
  const auto m =
      interaction_mask(mask, labelled(apple, [](int, int) { return true; }), apple, camera);
  const auto reference = reference_voxel_part(mask, camera);
  const float scale = 1.0f / (*std::max_element(reference.begin(), reference.end()) + 1e-10f);
  int expected = 0;
  int mismatches = 0;
  for (int i = 0; i < kW * kH; ++i) {
    const bool in = reference[i] * scale > 0.3f;
    expected += in ? 1 : 0;
    mismatches += (m[i] != 0) != in ? 1 : 0;
  }
  EXPECT_GT(expected, 1000);
  EXPECT_LT(expected, kW * kH);
  EXPECT_EQ(mismatches, 0);
}

TEST(InteractionMask, BothPartsAreNormalisedByTheirMaximum) {
  const int apple = class_index("Apple");
  const CameraPose camera = level_camera();
  // A faint voxel (0.1): normalised, its pixels still pass.
  const auto faint = one_voxel_mask(camera.to_map(Vec3(0.0, 0.0, 2.0)), 0.1f);
  const Percept all = labelled(apple, [](int, int) { return true; });
  EXPECT_EQ(interaction_mask(faint, all, apple, camera)[150 * kW + 150], 1);

  // The voxel part's maximum is over the whole image, pixels of other classes included: a
  // full-strength voxel 1 m to the left, seen by pixels of another class, makes the faint
  // one's at most 3 x 0.1 = 0.3 of the maximum, not above the threshold.
  auto two = faint;
  int x = 0;
  int y = 0;
  int z = 0;
  ASSERT_TRUE(VoxelMap::voxel_of(camera.to_map(Vec3(-1.0, 0.0, 2.0)), &x, &y, &z));
  two[VoxelMap::index(x, y, z)] = 1.0f;
  const Percept centre_only = labelled(
      apple, [](int u, int v) { return std::abs(u - 150) < 40 && std::abs(v - 150) < 40; });
  EXPECT_EQ(count(interaction_mask(two, centre_only, apple, camera)), 0);
  EXPECT_GT(count(interaction_mask(faint, centre_only, apple, camera)), 0);

  // Soft segmentation: probability 0.25 at the centre. Alone it is the maximum and passes;
  // beside a 1.0 elsewhere it normalises to 0.25 and fails the 0.3 threshold.
  const auto mask = one_voxel_mask(camera.to_map(Vec3(0.0, 0.0, 2.0)));
  auto soft = [&](float elsewhere) {
    Percept p = Percept::from_labels(std::vector<float>(kW * kH, 2.0f),
                                     std::vector<int>(kW * kH, -1), kW, kH);
    p.offsets.assign(kW * kH + 1, 0);
    p.classes.clear();
    p.probabilities.clear();
    for (int i = 0; i < kW * kH; ++i) {
      p.offsets[i] = static_cast<int>(p.classes.size());
      if (i == 150 * kW + 150) {
        p.classes.push_back(static_cast<std::int16_t>(apple));
        p.probabilities.push_back(0.25f);
      } else if (i == 10 * kW + 10 && elsewhere > 0.0f) {
        p.classes.push_back(static_cast<std::int16_t>(apple));
        p.probabilities.push_back(elsewhere);
      }
    }
    p.offsets[kW * kH] = static_cast<int>(p.classes.size());
    return p;
  };
  EXPECT_EQ(interaction_mask(mask, soft(0.0f), apple, camera)[150 * kW + 150], 1);
  EXPECT_EQ(interaction_mask(mask, soft(1.0f), apple, camera)[150 * kW + 150], 0);
  EXPECT_EQ(interaction_mask(mask, soft(0.5f), apple, camera)[150 * kW + 150], 1);
}

TEST(InteractionMask, RejectsMalformedInputs) {
  const int apple = class_index("Apple");
  const Percept p = labelled(apple, [](int, int) { return true; });
  EXPECT_THROW(interaction_mask(std::vector<float>(10, 0.0f), p, apple, level_camera()),
               std::invalid_argument);
  Percept small = p;
  small.offsets.resize(100);
  EXPECT_THROW(interaction_mask(std::vector<float>(kNumVoxels, 0.0f), small, apple, level_camera()),
               std::invalid_argument);
}

}  // namespace
}  // namespace hlsm
