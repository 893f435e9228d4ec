// The hand-written interaction pose sampler on an open, observed floor around one object.

#include "hlsm/lowlevel/interaction_pose.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <gtest/gtest.h>

#include "hlsm/core/ontology.h"

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;

// The start's surroundings seen all around: looks at a far backdrop (5 m) in eight
// directions, level and down, mark everything up to it as observed.
VoxelMap open_room() {
  VoxelMap map;
  const Percept far = Percept::from_labels(std::vector<float>(kW * kH, 5.0f),
                                           std::vector<int>(kW * kH, class_index("Wall")), kW, kH);
  for (int yaw = 0; yaw < 8; ++yaw) {
    for (int pitch : {0, 45}) {
      CameraPose c;
      c.position = Vec3(0.0, 0.0, 1.576);
      c.yaw = yaw * M_PI / 4.0;
      c.pitch = pitch * M_PI / 180.0;
      map.update(far, c);
    }
  }
  return map;
}

const VoxelMap& room() {
  static const VoxelMap map = open_room();
  return map;
}

// One mask voxel: the object at (ox, oy, oz).
std::vector<float> object_at(int ox, int oy, int oz) {
  std::vector<float> mask(kNumVoxels, 0.0f);
  mask[VoxelMap::index(ox, oy, oz)] = 1.0f;
  return mask;
}

struct Fixture {
  std::vector<float> mask;
  std::vector<float> obstacle = std::vector<float>(kGridCells, 0.0f);
  TriedPoses tried;
  InteractionPoseQuery query() const {
    InteractionPoseQuery q;
    q.map = &room();
    q.argument_mask = &mask;
    q.type = SubgoalType::kPickup;
    q.agent = {kStartCell, kStartCell};
    q.obstacle = &obstacle;
    q.tried = &tried;
    return q;
  }
};

// The object: 1 m ahead of the start (+x), 0.75 m up (a counter top).
constexpr int kOx = kStartCell + 4;
constexpr int kOy = kStartCell;
constexpr int kOz = 3;

void expect_reaches_and_faces(const InteractionPose& pose) {
  const double dx = (kOx - pose.cell.x) * kVoxelSize;
  const double dy = (kOy - pose.cell.y) * kVoxelSize;
  const double distance = std::hypot(dx, dy);
  EXPECT_GE(distance, 0.25 - 1e-9);
  EXPECT_LE(distance, 1.25 + 1e-9);
  // Facing: within the +-30 degree horizontal field of view of the heading.
  const double off = std::remainder(std::atan2(dy, dx) - pose.yaw_quarters * M_PI / 2.0, 2 * M_PI);
  EXPECT_LE(std::abs(off), M_PI / 6.0 + 1e-9);
  // Pitch: toward the voxel centre (0.75 m up), to the nearest 15 degrees within the
  // -30..60 range, and the voxel inside the +-30 degree vertical field of view.
  const double down =
      std::atan2(1.576 - VoxelMap::voxel_center(kOx, kOy, kOz).z(), distance) * 180.0 / M_PI;
  EXPECT_EQ(pose.pitch_degrees % 15, 0);
  EXPECT_GE(pose.pitch_degrees, -30);
  EXPECT_LE(pose.pitch_degrees, 60);
  EXPECT_LE(std::abs(pose.pitch_degrees - std::clamp(down, -30.0, 60.0)), 7.5 + 1e-9);
  EXPECT_LE(std::abs(pose.pitch_degrees - down), 30.0);
}

TEST(InteractionPose, SampledPosesReachFaceAndLookAtTheObject) {
  Fixture f;
  f.mask = object_at(kOx, kOy, kOz);
  const InteractionPoseSampler sampler;
  std::map<int, int> by_yaw;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    const auto pose = sampler.sample(f.query(), rng);
    ASSERT_TRUE(pose.has_value());
    expect_reaches_and_faces(*pose);
    ++by_yaw[pose->yaw_quarters];
  }
  // The object is reachable from all sides of it, so every heading occurs.
  EXPECT_EQ(by_yaw.size(), 4u);
}

TEST(InteractionPose, AdjacentStandingCellLooksFarDown) {
  // From the cell right before the object (0.25 m), 0.826 m below the camera: 73 degrees,
  // clamped to 60. Block everything else so only that cell and heading remain.
  Fixture f;
  f.mask = object_at(kOx, kOy, kOz);
  std::fill(f.obstacle.begin(), f.obstacle.end(), 1.0f);
  f.obstacle[cell_index(kOx - 1, kOy)] = 0.0f;
  Rng rng(3);
  const auto pose = InteractionPoseSampler().sample(f.query(), rng);
  ASSERT_TRUE(pose.has_value());
  EXPECT_EQ(pose->cell, (Cell{kOx - 1, kOy}));
  EXPECT_EQ(pose->yaw_quarters, 0);
  EXPECT_EQ(pose->pitch_degrees, 60);
}

TEST(InteractionPose, NearerTheObjectIsLikelier) {
  Fixture f;
  f.mask = object_at(kOx, kOy, kOz);
  const InteractionPoseSampler sampler;
  int near = 0;
  int far = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    Rng rng(seed);
    const auto pose = sampler.sample(f.query(), rng);
    ASSERT_TRUE(pose.has_value());
    const double d = std::hypot(kOx - pose->cell.x, kOy - pose->cell.y) * kVoxelSize;
    near += d <= 0.6 ? 1 : 0;
    far += d >= 0.9 ? 1 : 0;
  }
  // There are more far cells than near ones; the weighting still favours the near ones.
  EXPECT_GT(near, far);
}

TEST(InteractionPose, TriedPosesAreNotReturnedAgain) {
  Fixture f;
  f.mask = object_at(kOx, kOy, kOz);
  const InteractionPoseSampler sampler;
  Rng rng(7);
  int draws = 0;
  while (true) {
    const auto pose = sampler.sample(f.query(), rng);
    if (!pose) {
      break;
    }
    expect_reaches_and_faces(*pose);
    const bool fresh = f.tried.insert({pose->cell, pose->yaw_quarters}).second;
    ASSERT_TRUE(fresh) << pose->cell.x << "," << pose->cell.y << " yaw " << pose->yaw_quarters;
    ASSERT_LT(++draws, 1000);
  }
  // Every (cell, heading) within reach and view got its turn, then nothing is left.
  EXPECT_GT(draws, 10);
}

TEST(InteractionPose, SameSeedSamePose) {
  Fixture f;
  f.mask = object_at(kOx, kOy, kOz);
  const InteractionPoseSampler sampler;
  Rng a(42);
  Rng b(42);
  const auto pa = sampler.sample(f.query(), a);
  const auto pb = sampler.sample(f.query(), b);
  ASSERT_TRUE(pa && pb);
  EXPECT_EQ(pa->cell, pb->cell);
  EXPECT_EQ(pa->yaw_quarters, pb->yaw_quarters);
  EXPECT_EQ(pa->pitch_degrees, pb->pitch_degrees);
  // Different seeds spread over several poses.
  std::set<std::pair<Cell, int>> seen;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng(seed);
    const auto p = sampler.sample(f.query(), rng);
    seen.insert({p->cell, p->yaw_quarters});
  }
  EXPECT_GT(seen.size(), 5u);
}

TEST(InteractionPose, NoCandidateGivesNothing) {
  const InteractionPoseSampler sampler;
  Rng rng(1);
  Fixture f;
  // An empty mask.
  f.mask.assign(kNumVoxels, 0.0f);
  EXPECT_FALSE(sampler.sample(f.query(), rng).has_value());
  // All floor around the object blocked.
  f.mask = object_at(kOx, kOy, kOz);
  std::fill(f.obstacle.begin(), f.obstacle.end(), 1.0f);
  EXPECT_FALSE(sampler.sample(f.query(), rng).has_value());
  // Nothing observed: no floor to stand on.
  std::fill(f.obstacle.begin(), f.obstacle.end(), 0.0f);
  const VoxelMap unseen;
  InteractionPoseQuery q = f.query();
  q.map = &unseen;
  EXPECT_FALSE(sampler.sample(q, rng).has_value());
}

TEST(InteractionPose, OnlyObservedObstacleFreeCellsStand) {
  // The map only observed ahead of the start: standing cells lie ahead (x > start).
  VoxelMap ahead;
  CameraPose c;
  c.pitch = M_PI / 4.0;
  ahead.update(Percept::from_labels(std::vector<float>(kW * kH, 5.0f),
                                    std::vector<int>(kW * kH, class_index("Floor")), kW, kH),
               c);
  Fixture f;
  f.mask = object_at(kOx, kOy, kOz);
  // A line of obstacles right before the object.
  for (int y = 0; y < kMapY; ++y) {
    f.obstacle[cell_index(kOx - 1, y)] = 1.0f;
  }
  InteractionPoseQuery q = f.query();
  q.map = &ahead;
  const InteractionPoseSampler sampler;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Rng rng(seed);
    const auto pose = sampler.sample(q, rng);
    ASSERT_TRUE(pose.has_value());
    EXPECT_NE(pose->cell.x, kOx - 1);
    bool observed = false;
    for (int z = 0; z < kMapZ; ++z) {
      observed = observed || ahead.observed(pose->cell.x, pose->cell.y, z);
    }
    EXPECT_TRUE(observed);
    expect_reaches_and_faces(*pose);
  }
}

TEST(InteractionPose, RejectsAQueryWithoutMapOrMask) {
  const InteractionPoseSampler sampler;
  Rng rng(0);
  InteractionPoseQuery q;
  EXPECT_THROW(sampler.sample(q, rng), std::invalid_argument);
}

}  // namespace
}  // namespace hlsm
