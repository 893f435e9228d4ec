#include "hlsm/mapping/subgoal_history.h"

#include <algorithm>

#include "hlsm/core/error.h"

namespace hlsm {

SubgoalHistory::SubgoalHistory()
    : cumulative_(static_cast<std::size_t>(kNumSubgoalTypes) * kNumVoxels, 0.0f),
      tensor_(static_cast<std::size_t>(kNumSubgoalTypes) * kMapX * kMapY, 0.0f) {}

void SubgoalHistory::add(SubgoalType type, const std::vector<float>& argument_mask) {
  ++count_;
  if (argument_mask.empty()) {
    return;
  }
  if (argument_mask.size() != static_cast<std::size_t>(kNumVoxels)) {
    throw Error("subgoal argument mask has " + std::to_string(argument_mask.size()) +
                " values, expected 61 x 61 x 10 = " + std::to_string(kNumVoxels));
  }
  const int t = static_cast<int>(type);
  float* sum = &cumulative_[static_cast<std::size_t>(t) * kNumVoxels];
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      float top = 0.0f;
      for (int z = 0; z < kMapZ; ++z) {
        const int v = VoxelMap::index(x, y, z);
        sum[v] += argument_mask[v];
        top = std::max(top, sum[v]);
      }
      tensor_[(static_cast<std::size_t>(t) * kMapX + x) * kMapY + y] = top;
    }
  }
}

void SubgoalHistory::clear() {
  std::fill(cumulative_.begin(), cumulative_.end(), 0.0f);
  std::fill(tensor_.begin(), tensor_.end(), 0.0f);
  count_ = 0;
}

}  // namespace hlsm
