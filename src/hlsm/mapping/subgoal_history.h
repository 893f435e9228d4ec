#pragma once
// The subgoal-history tensor H (paper eq. 2): for the subgoals
// completed so far, the cumulative sum of (type one-hot x 3D argument mask), max over z:
// 9 channels over the 61x61 floor plan. In training it lags one step, so the subgoal being
// predicted is not in it.

#include <array>
#include <string_view>
#include <vector>

#include "hlsm/mapping/subgoal.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

class SubgoalHistory {
 public:
  SubgoalHistory();

  // Adds a subgoal with its 3D argument mask (61x61x10 values in [0, 1], VoxelMap::index
  // order; empty for none).
  void add(SubgoalType type, const std::vector<float>& argument_mask);
  // Drops everything (a new episode).
  void clear();

  int size() const { return count_; }
  // H: [channel][x][y], 9 x 61 x 61.
  const std::vector<float>& tensor() const { return tensor_; }

 private:
  // Per type, the cumulative 3D sum; H is its max over z.
  std::vector<float> cumulative_;  // [type][voxel]
  std::vector<float> tensor_;
  int count_ = 0;
};

}  // namespace hlsm
