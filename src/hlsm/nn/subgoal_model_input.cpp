// make_subgoal_input: a rollout of SubgoalExamples as the subgoal model's tensors.

#include <algorithm>

#include "hlsm/nn/subgoal_model.h"

namespace hlsm {

namespace {

constexpr int kCells = kMapX * kMapY;

int cell_of(int voxel) {
  return voxel / kMapZ;
}  // [x][y] of VoxelMap::index

// The argument class's voxel data, max over z, [61 x 61] (values are non-negative).
void argument_grid(const SparseVoxelMap& map, int cls, float* grid) {
  for (std::size_t i = 0; i < map.voxels.size(); ++i) {
    for (std::uint32_t j = map.offsets[i]; j < map.offsets[i + 1]; ++j) {
      if (map.classes[j] != cls) {
        continue;
      }
      float& cell = grid[cell_of(map.voxels[i])];
      cell = std::max(cell, map.values[j]);
    }
  }
}

// Target mask: the argument's cells (max over z) x observability, normalised to sum 1.
bool mask_target(const SubgoalExample& example, const float* observed, float* target) {
  for (std::uint16_t voxel : example.argument_voxels) {
    target[cell_of(voxel)] = 1.0f;
  }
  double sum = 0.0;
  for (int c = 0; c < kCells; ++c) {
    sum += target[c] *= observed[c];
  }
  if (sum <= 0.0) {
    return false;
  }
  for (int c = 0; c < kCells; ++c) {
    target[c] = static_cast<float>(target[c] / sum);
  }
  return true;
}

// Past masks per type, cumulated in 3D: `accumulated` [9][voxels], written max over z.
void history_planes(const std::vector<float>& accumulated, float* out) {
  for (int t = 0; t < kNumSubgoalTypes; ++t) {
    const float* a = &accumulated[static_cast<std::size_t>(t) * kNumVoxels];
    for (int c = 0; c < kCells; ++c) {
      out[t * kCells + c] =
          *std::max_element(a + std::ptrdiff_t{c} * kMapZ, a + std::ptrdiff_t{c + 1} * kMapZ);
    }
  }
}

}  // namespace

SubgoalModelInput make_subgoal_input(const std::vector<SubgoalExample>& rollout) {
  TORCH_CHECK(!rollout.empty(), "make_subgoal_input: an empty rollout");
  const auto k = static_cast<std::int64_t>(rollout.size());
  SubgoalModelInput in;
  in.state = torch::zeros({k, std::int64_t{2} * kNumClasses});
  in.history_tensor = torch::zeros({k, kNumSubgoalTypes, kMapX, kMapY});
  in.affordances = torch::zeros({k, kNumAffordances, kMapX, kMapY});
  in.argument_grid = torch::zeros({k, kMapX, kMapY});
  in.mask_target = torch::zeros({k, kMapX, kMapY});
  in.types = torch::zeros({k}, torch::kLong);
  in.args = torch::zeros({k}, torch::kLong);
  in.has_mask = torch::zeros({k}, torch::kBool);
  // The history: the subgoals before the first example, then every target but the last.
  std::vector<std::int64_t> types, args;
  for (std::size_t i = 0; i < rollout.front().history_types.size(); ++i) {
    types.push_back(static_cast<std::int64_t>(rollout.front().history_types[i]));
    args.push_back(rollout.front().history_classes[i] + 1);
  }
  in.first_position = static_cast<std::int64_t>(types.size());
  std::vector<float> accumulated(static_cast<std::size_t>(kNumSubgoalTypes) * kNumVoxels, 0.0f);
  VoxelMap map;
  for (std::int64_t j = 0; j < k; ++j) {
    const SubgoalExample& e = rollout[static_cast<std::size_t>(j)];
    const std::vector<float> class_max = e.map.class_max();
    float* state = in.state[j].data_ptr<float>();
    std::copy(class_max.begin(), class_max.end(), state);
    if (e.inventory_class >= 0) {
      state[kNumClasses + e.inventory_class] = 1.0f;
    }
    e.map.restore(&map);
    const std::vector<float> affordances = map.affordances();
    std::copy(affordances.begin(), affordances.end(), in.affordances[j].data_ptr<float>());
    history_planes(accumulated, in.history_tensor[j].data_ptr<float>());
    in.types[j] = static_cast<std::int64_t>(e.type);
    in.args[j] = e.argument_class + 1;
    if (e.argument_class >= 0) {
      argument_grid(e.map, e.argument_class, in.argument_grid[j].data_ptr<float>());
    }
    in.has_mask[j] = mask_target(e, affordances.data(), in.mask_target[j].data_ptr<float>());
    // Then this subgoal joins the history of the next.
    float* acc = &accumulated[static_cast<std::size_t>(e.type) * kNumVoxels];
    for (std::uint16_t voxel : e.argument_voxels) {
      acc[voxel] += 1.0f;
    }
    if (j + 1 < k) {
      types.push_back(static_cast<std::int64_t>(e.type));
      args.push_back(e.argument_class + 1);
    }
  }
  in.history_types = torch::tensor(types, torch::kLong);
  in.history_args = torch::tensor(args, torch::kLong);
  return in;
}

}  // namespace hlsm
