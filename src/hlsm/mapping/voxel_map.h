#pragma once
// HLSM's persistent semantic voxel map and its observation model (paper §4.1-4.2,
// docs/mapping.md): a 61x61x10 grid of 0.25 m voxels over 124 classes, in the map frame,
// with the start's floor cell at the centre. Each frame's points are projected into
// voxels (features pooled and clamped to [0, 1]; occupied from 10 points), voxel centres
// are projected into the image to decide what is observed (half a voxel of tolerance), and
// observed voxels take the new values while the rest keep theirs (eq. 1). An update touches
// only voxels in view, and only their classes that are non-zero.

#include <array>
#include <cstdint>
#include <vector>

#include "hlsm/core/camera.h"
#include "hlsm/core/ontology.h"

namespace hlsm {

inline constexpr int kMapX = 61;
inline constexpr int kMapY = 61;
inline constexpr int kMapZ = 10;
inline constexpr int kNumVoxels = kMapX * kMapY * kMapZ;
inline constexpr double kVoxelSize = 0.25;
inline constexpr double kMapOriginX = -7.625;
inline constexpr double kMapOriginY = -7.625;
inline constexpr double kMapOriginZ = -0.125;
inline constexpr int kPointsPerOccupiedVoxel = 10;
inline constexpr int kNumAffordances = 7;

// One frame as the observation model takes it: per-pixel depth (metres along the camera
// axis) and a sparse class distribution (entries with probability > 0.3 after the filter).
struct Percept {
  int width = 300;
  int height = 300;
  std::vector<float> depth;           // the MLE depth, unfiltered (observability uses it)
  std::vector<std::uint8_t> trusted;  // 1 where the depth passed the confidence mask
  std::vector<int> offsets;           // pixel i's classes are [offsets[i], offsets[i + 1])
  std::vector<std::int16_t> classes;
  std::vector<float> probabilities;

  // A percept with one class per pixel (ground-truth segmentation), every depth trusted.
  static Percept from_labels(const std::vector<float>& depth, const std::vector<int>& labels,
                             int width, int height);
};

class VoxelMap {
 public:
  VoxelMap();

  // Projection, observability and accumulation of one frame.
  void update(const Percept& percept, const CameraPose& camera,
              const CameraIntrinsics& intrinsics = {});
  // The two stages of update, separately (for benchmarks): projecting the frame's points
  // into scratch voxels, then observability and accumulation, which consumes the scratch.
  void project(const Percept& percept, const CameraPose& camera,
               const CameraIntrinsics& intrinsics = {});
  void integrate(const Percept& percept, const CameraPose& camera,
                 const CameraIntrinsics& intrinsics = {});

  static int index(int x, int y, int z) { return (x * kMapY + y) * kMapZ + z; }
  // The voxel holding a map point; false if outside the grid.
  static bool voxel_of(const Vec3& p, int* x, int* y, int* z);
  static Vec3 voxel_center(int x, int y, int z);

  float value(int x, int y, int z, int cls) const {
    return data_[static_cast<std::size_t>(index(x, y, z)) * kNumClasses + cls];
  }
  const float* values(int x, int y, int z) const {
    return &data_[static_cast<std::size_t>(index(x, y, z)) * kNumClasses];
  }
  bool observed(int x, int y, int z) const { return observed_[index(x, y, z)] != 0; }
  float occupancy(int x, int y, int z) const { return occupancy_[index(x, y, z)]; }
  // Sets one voxel's state (a map restored from a dataset): its kNumClasses class values
  // (nullptr: all zero), occupancy and observed flag.
  void set_voxel(int index, const float* values, float occupancy, bool observed);

  // The 7 affordance channels over the 61x61 floor plan ([channel][x][y]): observed,
  // obstacle, pickable, receptacle, togglable, openable, ground.
  std::vector<float> affordances() const;

  // Points projected in the last update (for diagnostics and tests).
  int last_points() const { return last_points_; }

 private:
  std::vector<float> data_;       // [voxel][class]
  std::vector<float> occupancy_;  // [voxel]
  std::vector<std::uint8_t> observed_;
  std::vector<std::uint8_t> has_data_;  // some class of the voxel is non-zero
  // Scratch of one update: per touched voxel, its new class values and point count.
  std::vector<int> slot_;
  std::vector<int> touched_;
  std::vector<float> new_values_;
  std::vector<int> counts_;
  int last_points_ = 0;
};

// The inventory vector: a 124-dim multi-hot of the held object's class.
struct Inventory {
  std::array<float, kNumClasses> classes{};
  // On a successful PickupObject: the class with most mass under the interaction mask,
  // added only if the hand was empty. PutObject empties it.
  void pickup(const Percept& percept, const std::vector<std::uint8_t>& mask);
  void put() { classes.fill(0.0f); }
  bool empty() const;
};

}  // namespace hlsm
