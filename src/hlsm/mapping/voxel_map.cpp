#include "hlsm/mapping/voxel_map.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace hlsm {

namespace {

constexpr float kMinProjectionDepth = 0.7f;
constexpr double kObservabilityTolerance = kVoxelSize / 2.0;
constexpr float kObservedByData = 0.2f;

}  // namespace

Percept Percept::from_labels(const std::vector<float>& depth, const std::vector<int>& labels,
                             int width, int height) {
  Percept p;
  p.width = width;
  p.height = height;
  p.depth = depth;
  p.trusted.assign(depth.size(), 1);
  p.offsets.resize(labels.size() + 1);
  p.classes.reserve(labels.size());
  p.probabilities.reserve(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    p.offsets[i] = static_cast<int>(p.classes.size());
    if (labels[i] >= 0 && labels[i] < kNumClasses) {
      p.classes.push_back(static_cast<std::int16_t>(labels[i]));
      p.probabilities.push_back(1.0f);
    }
  }
  p.offsets[labels.size()] = static_cast<int>(p.classes.size());
  return p;
}

VoxelMap::VoxelMap()
    : data_(static_cast<std::size_t>(kNumVoxels) * kNumClasses, 0.0f),
      occupancy_(kNumVoxels, 0.0f),
      observed_(kNumVoxels, 0),
      has_data_(kNumVoxels, 0),
      slot_(kNumVoxels, -1) {}

void VoxelMap::set_voxel(int index, const float* values, float occupancy, bool observed) {
  float* data = &data_[static_cast<std::size_t>(index) * kNumClasses];
  if (values != nullptr) {
    std::memcpy(data, values, kNumClasses * sizeof(float));
  } else {
    std::memset(data, 0, kNumClasses * sizeof(float));
  }
  has_data_[index] = values != nullptr ? 1 : 0;
  occupancy_[index] = occupancy;
  observed_[index] = observed ? 1 : 0;
}

bool VoxelMap::voxel_of(const Vec3& p, int* x, int* y, int* z) {
  *x = static_cast<int>(std::floor((p.x() - kMapOriginX) / kVoxelSize));
  *y = static_cast<int>(std::floor((p.y() - kMapOriginY) / kVoxelSize));
  *z = static_cast<int>(std::floor((p.z() - kMapOriginZ) / kVoxelSize));
  return *x >= 0 && *x < kMapX && *y >= 0 && *y < kMapY && *z >= 0 && *z < kMapZ;
}

Vec3 VoxelMap::voxel_center(int x, int y, int z) {
  return {kMapOriginX + (x + 0.5) * kVoxelSize, kMapOriginY + (y + 0.5) * kVoxelSize,
          kMapOriginZ + (z + 0.5) * kVoxelSize};
}

void VoxelMap::update(const Percept& percept, const CameraPose& camera, const CameraIntrinsics& k) {
  project(percept, camera, k);
  integrate(percept, camera, k);
}

void VoxelMap::project(const Percept& percept, const CameraPose& camera,
                       const CameraIntrinsics& k) {
  // Projection: every trusted pixel deeper than 0.7 m lands in a voxel.
  const Mat3 r = camera.rotation();
  touched_.clear();
  new_values_.clear();
  counts_.clear();
  last_points_ = 0;
  const int w = percept.width;
  // Pixel rays in voxel units relative to the grid origin: p = eye + d * ray(u, v).
  const Vec3 eye = (camera.position - Vec3(kMapOriginX, kMapOriginY, kMapOriginZ)) / kVoxelSize;
  const Vec3 step_u = r.col(0) / (k.focal * kVoxelSize);
  for (int v = 0; v < percept.height; ++v) {
    const Vec3 row =
        (r.col(1) * ((v + 0.5 - k.cy) / k.focal) + r.col(2)) / kVoxelSize + step_u * (0.5 - k.cx);
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      const float d = percept.depth[i];
      if (percept.trusted[i] == 0 || d < kMinProjectionDepth) {
        continue;
      }
      const Vec3 p = eye + static_cast<double>(d) * (row + step_u * u);
      const int x = static_cast<int>(std::floor(p.x()));
      const int y = static_cast<int>(std::floor(p.y()));
      const int z = static_cast<int>(std::floor(p.z()));
      if (x < 0 || x >= kMapX || y < 0 || y >= kMapY || z < 0 || z >= kMapZ) {
        continue;
      }
      const int vi = index(x, y, z);
      int s = slot_[vi];
      if (s < 0) {
        s = static_cast<int>(touched_.size());
        slot_[vi] = s;
        touched_.push_back(vi);
        new_values_.resize(new_values_.size() + kNumClasses, 0.0f);
        counts_.push_back(0);
      }
      ++counts_[s];
      ++last_points_;
      float* values = &new_values_[static_cast<std::size_t>(s) * kNumClasses];
      for (int e = percept.offsets[i]; e < percept.offsets[i + 1]; ++e) {
        values[percept.classes[e]] += percept.probabilities[e];
      }
    }
  }
  for (float& value : new_values_) {
    value = std::min(value, 1.0f);
  }
}

void VoxelMap::integrate(const Percept& percept, const CameraPose& camera,
                         const CameraIntrinsics& k) {
  const Mat3 r = camera.rotation();
  const int w = percept.width;

  // Observability: a voxel is observed if its centre projects into the image in front of
  // the camera no deeper than the depth there plus half a voxel, or if it got data > 0.2.
  // Camera coordinates of voxel centres are affine in the voxel indices: step them.
  const Mat3 rt = r.transpose();
  const Vec3 c000 = rt * (voxel_center(0, 0, 0) - camera.position);
  const Vec3 dx = rt.col(0) * kVoxelSize;
  const Vec3 dy = rt.col(1) * kVoxelSize;
  const Vec3 dz = rt.col(2) * kVoxelSize;
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      Vec3 c = c000 + x * dx + y * dy;
      for (int z = 0; z < kMapZ; ++z, c += dz) {
        const int vi = index(x, y, z);
        bool seen = false;
        if (c.z() > 1e-6) {
          const double inv = 1.0 / c.z();
          const double u = k.focal * c.x() * inv + k.cx;
          const double v = k.focal * c.y() * inv + k.cy;
          if (u >= 0.0 && u < k.width && v >= 0.0 && v < k.height) {
            const float d = percept.depth[static_cast<int>(v) * w + static_cast<int>(u)];
            seen = d > 0.0f && c.z() <= d + kObservabilityTolerance;
          }
        }
        const int s = slot_[vi];
        if (!seen && s >= 0) {
          const float* values = &new_values_[static_cast<std::size_t>(s) * kNumClasses];
          seen = *std::max_element(values, values + kNumClasses) > kObservedByData;
        }
        if (!seen) {
          continue;
        }
        // Accumulation (eq. 1): what is observed takes the new values.
        float* data = &data_[static_cast<std::size_t>(vi) * kNumClasses];
        if (s >= 0) {
          std::memcpy(data, &new_values_[static_cast<std::size_t>(s) * kNumClasses],
                      kNumClasses * sizeof(float));
          has_data_[vi] = 1;
          occupancy_[vi] = counts_[s] >= kPointsPerOccupiedVoxel ? 1.0f : 0.0f;
        } else {
          if (has_data_[vi] != 0) {
            std::memset(data, 0, kNumClasses * sizeof(float));
            has_data_[vi] = 0;
          }
          occupancy_[vi] = 0.0f;
        }
        observed_[vi] = 1;
      }
    }
  }
  for (int vi : touched_) {
    slot_[vi] = -1;
  }
}

std::vector<float> VoxelMap::affordances() const {
  const AffordanceClasses& a = affordance_classes();
  std::vector<float> out(static_cast<std::size_t>(kNumAffordances) * kMapX * kMapY, 0.0f);
  auto at = [&out](int channel, int x, int y) -> float& {
    return out[(static_cast<std::size_t>(channel) * kMapX + x) * kMapY + y];
  };
  std::array<float, kNumClasses> column_max{};
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      float observed = 0.0f;
      float occupied = 0.0f;
      float structure = 0.0f;
      column_max.fill(0.0f);
      bool any = false;
      for (int z = 0; z < kMapZ; ++z) {
        const int vi = index(x, y, z);
        if (z >= 1) {
          observed = std::max(observed, static_cast<float>(observed_[vi]));
          occupied = std::max(occupied, occupancy_[vi]);
        }
        if (has_data_[vi] == 0) {
          continue;
        }
        any = true;
        const float* v = &data_[static_cast<std::size_t>(vi) * kNumClasses];
        for (int c = 0; c < kNumClasses; ++c) {
          column_max[c] = std::max(column_max[c], v[c]);
        }
        if (z <= 7) {
          float s = 0.0f;
          for (int c : a.obstacle) {
            s += v[c];
          }
          structure = std::max(structure, s);
        }
      }
      at(0, x, y) = observed;
      at(1, x, y) = std::min(1.0f, occupied + structure);
      if (!any) {
        continue;
      }
      const std::vector<int>* lists[5] = {&a.pickable, &a.receptacle, &a.togglable, &a.openable,
                                          &a.ground};
      for (int k = 0; k < 5; ++k) {
        float s = 0.0f;
        for (int c : *lists[k]) {
          s += column_max[c];
        }
        at(2 + k, x, y) = s;
      }
    }
  }
  return out;
}

void Inventory::pickup(const Percept& percept, const std::vector<std::uint8_t>& mask) {
  if (!empty()) {
    return;
  }
  std::array<float, kNumClasses> mass{};
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i] == 0) {
      continue;
    }
    for (int e = percept.offsets[i]; e < percept.offsets[i + 1]; ++e) {
      mass[percept.classes[e]] += percept.probabilities[e];
    }
  }
  const auto best = std::max_element(mass.begin(), mass.end());
  if (*best > 0.0f) {
    classes[best - mass.begin()] = 1.0f;
  }
}

bool Inventory::empty() const {
  return std::all_of(classes.begin(), classes.end(), [](float v) { return v == 0.0f; });
}

}  // namespace hlsm
