#pragma once
// One example of the subgoal model's training set (reference §3, §6): the voxel map at the
// start of the subgoal's navigation segment, the inventory, the subgoals so far, and the
// target subgoal with its 3D argument mask. Maps are stored sparsely: a voxel map is mostly
// empty (a few thousand of its 37,210 voxels hold data), and the models need its per-class
// values (the state encoder max-pools them, the mask refiner's proposal takes the argument
// class's), its occupancy and observability (the affordances and the mask loss).

#include <cstdint>
#include <string>
#include <vector>

#include "hlsm/mapping/subgoal.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

static_assert(kNumVoxels <= 65536, "voxel indices are stored in 16 bits");
static_assert(kNumClasses <= 256, "classes are stored in 8 bits");

// A voxel map's state, sparse: the voxels with a non-zero class value or occupancy, with
// their non-zero class values (exact floats), and the observed voxels as run lengths.
struct SparseVoxelMap {
  std::vector<std::uint16_t> voxels;   // VoxelMap::index, ascending
  std::vector<std::uint8_t> occupied;  // per voxel, 0 or 1
  std::vector<std::uint32_t> offsets;  // voxel i's classes: [offsets[i], offsets[i + 1])
  std::vector<std::uint8_t> classes;
  std::vector<float> values;
  // Alternating runs over all voxels in index order, starting with unobserved ones.
  std::vector<std::uint16_t> observed_runs;

  static SparseVoxelMap capture(const VoxelMap& map);
  // Per voxel (VoxelMap::index order), 1 where observed.
  std::vector<std::uint8_t> observed() const;
  // The map as it was (class values, occupancy, observability).
  void restore(VoxelMap* map) const;
  // Per class, the max of its values over all voxels: the state encoder's input.
  std::vector<float> class_max() const;
  bool operator==(const SparseVoxelMap& o) const;
};

struct SubgoalExample {
  std::string trajectory;    // split key
  int subgoal_index = 0;     // 0-based, in the episode's order
  int low_action = 0;        // the interaction's index into low_actions; Stop: their count
  SparseVoxelMap map;        // at the start of the subgoal's navigation segment
  int inventory_class = -1;  // the held object's class, -1 for none
  // The subgoals so far (the history's input): their types and argument classes.
  std::vector<SubgoalType> history_types;
  std::vector<int> history_classes;
  SubgoalType type = SubgoalType::kStop;
  int argument_class = -1;  // -1 for Stop
  // The target's voxels (VoxelMap::index, ascending), as the map holds them when the expert
  // interacts; empty for Stop or where the map holds none. The history tensor H of example
  // k is rebuilt from the masks of the episode's examples before it.
  std::vector<std::uint16_t> argument_voxels;

  // The 3D argument mask, dense (kNumVoxels values, VoxelMap::index order).
  std::vector<float> argument_mask() const;
  bool operator==(const SubgoalExample& o) const;
};

}  // namespace hlsm
