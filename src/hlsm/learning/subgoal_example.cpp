#include "hlsm/learning/subgoal_example.h"

#include <algorithm>
#include <array>

namespace hlsm {

SparseVoxelMap SparseVoxelMap::capture(const VoxelMap& map) {
  SparseVoxelMap s;
  s.offsets.push_back(0);
  bool observed = false;
  std::uint32_t run = 0;
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      for (int z = 0; z < kMapZ; ++z) {
        if (map.observed(x, y, z) != observed || run == 65535) {
          s.observed_runs.push_back(static_cast<std::uint16_t>(run));
          observed = !observed;
          run = 0;
        }
        ++run;
        const float* v = map.values(x, y, z);
        const std::size_t before = s.classes.size();
        for (int c = 0; c < kNumClasses; ++c) {
          if (v[c] != 0.0f) {
            s.classes.push_back(static_cast<std::uint8_t>(c));
            s.values.push_back(v[c]);
          }
        }
        const bool occupied = map.occupancy(x, y, z) > 0.0f;
        if (s.classes.size() > before || occupied) {
          s.voxels.push_back(static_cast<std::uint16_t>(VoxelMap::index(x, y, z)));
          s.occupied.push_back(occupied ? 1 : 0);
          s.offsets.push_back(static_cast<std::uint32_t>(s.classes.size()));
        }
      }
    }
  }
  s.observed_runs.push_back(static_cast<std::uint16_t>(run));
  return s;
}

std::vector<std::uint8_t> SparseVoxelMap::observed() const {
  std::vector<std::uint8_t> out(kNumVoxels, 0);
  std::size_t voxel = 0;
  for (std::size_t r = 0; r < observed_runs.size(); ++r) {
    const std::size_t end = std::min<std::size_t>(voxel + observed_runs[r], kNumVoxels);
    if (r % 2 == 1) {
      std::fill(out.begin() + static_cast<std::ptrdiff_t>(voxel),
                out.begin() + static_cast<std::ptrdiff_t>(end), 1);
    }
    voxel = end;
  }
  return out;
}

void SparseVoxelMap::restore(VoxelMap* map) const {
  *map = VoxelMap();
  const std::vector<std::uint8_t> seen = observed();
  for (int v = 0; v < kNumVoxels; ++v) {
    if (seen[v] != 0) {
      map->set_voxel(v, nullptr, 0.0f, true);
    }
  }
  std::array<float, kNumClasses> values{};
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    values.fill(0.0f);
    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      values[classes[k]] = this->values[k];
    }
    const bool any = offsets[i + 1] > offsets[i];
    map->set_voxel(voxels[i], any ? values.data() : nullptr, occupied[i] != 0 ? 1.0f : 0.0f,
                   seen[voxels[i]] != 0);
  }
}

std::vector<float> SparseVoxelMap::class_max() const {
  std::vector<float> out(kNumClasses, 0.0f);
  for (std::size_t k = 0; k < classes.size(); ++k) {
    out[classes[k]] = std::max(out[classes[k]], values[k]);
  }
  return out;
}

bool SparseVoxelMap::operator==(const SparseVoxelMap& o) const {
  return voxels == o.voxels && occupied == o.occupied && offsets == o.offsets &&
         classes == o.classes && values == o.values && observed_runs == o.observed_runs;
}

std::vector<float> SubgoalExample::argument_mask() const {
  std::vector<float> mask(kNumVoxels, 0.0f);
  for (const std::uint16_t v : argument_voxels) {
    mask[v] = 1.0f;
  }
  return mask;
}

bool SubgoalExample::operator==(const SubgoalExample& o) const {
  return trajectory == o.trajectory && subgoal_index == o.subgoal_index &&
         low_action == o.low_action && map == o.map && inventory_class == o.inventory_class &&
         history_types == o.history_types && history_classes == o.history_classes &&
         type == o.type && argument_class == o.argument_class &&
         argument_voxels == o.argument_voxels;
}

}  // namespace hlsm
