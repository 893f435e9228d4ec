#include "hlsm/lowlevel/interaction_pose.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

// A hand-written stand-in for HLSM's learned NavModel, which predicts P(position), P(yaw |
// position) and a pitch regression from the affordance and argument features. What it keeps
// from the original's GoFor (valtsblukis/hlsm
// lgp/models/alfred/handcoded_skills/go_for.py): goals are sampled, not taken at the
// argmax, only on obstacle-free, observed floor, and never at a (position, yaw) already
// tried for this subgoal; yaw is one of the 4 quarter turns; pitch is clamped. Its
// hand-coded predecessor there (_construct_cost_function_manual) scored cells by distance
// (nominal 0.8 m) and axis alignment to the mask's argmax voxel; here cells are scored by
// distance to the mask within a reach window and by whether a heading sees it. "Observed
// floor" differs: the original takes cells whose floor level holds Floor/Rug semantics
// (get_observability_map_2d(floor_only=True), hlsm_state_repr.py); here a cell stands if
// any voxel of its column was observed and the obstacle map leaves it free, which does not
// depend on the floor's segmentation. There is no line-of-sight test: the reach is short
// (1.25 m) and the environment reports an interaction that fails.

namespace hlsm {

namespace {

constexpr double kCameraHeight = 1.576;
// Reach: horizontal distance from the standing cell's centre to a mask voxel's centre.
constexpr double kMinReach = kVoxelSize;  // at least one cell away
constexpr double kMaxReach = 1.25;
constexpr int kReachCells = 5;  // ceil(kMaxReach / kVoxelSize)
// Half the 60 degree field of view: a heading sees what lies within +-30 degrees of it.
constexpr double kHalfFov = M_PI / 6.0;
// Weight length scales: near the mask strongly, near the agent mildly.
constexpr double kMaskLength = 0.5;
constexpr double kAgentLength = 5.0;
// Mask voxels count from half the mask's peak value on: the high level's masks are soft.
constexpr float kMaskRelativeThreshold = 0.5f;
constexpr int kPitchStep = 15;
constexpr int kMinPitch = -30;
constexpr int kMaxPitch = 60;

// The argument mask summed per floor cell: mass and the mass-weighted voxel height.
struct MaskColumn {
  int x = 0;
  int y = 0;
  double mass = 0.0;
  double height_sum = 0.0;  // sum of value * voxel-centre height
};

// What one heading from one cell sees of the mask within reach.
struct HeadingView {
  double mass = 0.0;
  double x_sum = 0.0;
  double y_sum = 0.0;
  double height_sum = 0.0;
  double nearest = 1e9;
};

bool column_observed(const VoxelMap& map, int x, int y) {
  for (int z = 0; z < kMapZ; ++z) {
    if (map.observed(x, y, z)) {
      return true;
    }
  }
  return false;
}

}  // namespace

std::optional<InteractionPose> InteractionPoseSampler::sample(const InteractionPoseQuery& query,
                                                              Rng& rng) const {
  if (query.map == nullptr || query.argument_mask == nullptr) {
    throw std::invalid_argument("InteractionPoseSampler: the query needs a map and a mask");
  }
  const std::vector<float>& mask = *query.argument_mask;
  if (mask.size() != static_cast<std::size_t>(kNumVoxels)) {
    throw std::invalid_argument("InteractionPoseSampler: the argument mask must be 61x61x10");
  }
  std::vector<float> derived_obstacle;
  const std::vector<float>* obstacle = query.obstacle;
  if (obstacle == nullptr) {
    // Without an explicit obstacle map, the map's obstacle affordance (channel 1).
    const std::vector<float> a = query.map->affordances();
    derived_obstacle.assign(a.begin() + kGridCells, a.begin() + std::ptrdiff_t{2} * kGridCells);
    obstacle = &derived_obstacle;
  }
  if (obstacle->size() != static_cast<std::size_t>(kGridCells)) {
    throw std::invalid_argument("InteractionPoseSampler: the obstacle map must be 61x61");
  }

  // The mask's voxels, per column.
  const float peak = *std::max_element(mask.begin(), mask.end());
  if (peak <= 0.0f) {
    return std::nullopt;
  }
  const float threshold = kMaskRelativeThreshold * peak;
  std::vector<MaskColumn> columns;
  std::vector<std::uint8_t> in_mask(kGridCells, 0);
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      MaskColumn c{x, y, 0.0, 0.0};
      for (int z = 0; z < kMapZ; ++z) {
        const float value = mask[VoxelMap::index(x, y, z)];
        if (value >= threshold) {
          c.mass += value;
          c.height_sum += value * VoxelMap::voxel_center(x, y, z).z();
        }
      }
      if (c.mass > 0.0) {
        columns.push_back(c);
        in_mask[cell_index(x, y)] = 1;
      }
    }
  }
  // Columns by cell, for the neighbourhood scan.
  std::vector<int> column_at(kGridCells, -1);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    column_at[cell_index(columns[i].x, columns[i].y)] = static_cast<int>(i);
  }

  // Standing cells lie within reach of the mask's columns: their box, grown by the reach.
  int x_lo = kMapX;
  int x_hi = -1;
  int y_lo = kMapY;
  int y_hi = -1;
  for (const MaskColumn& c : columns) {
    x_lo = std::min(x_lo, c.x);
    x_hi = std::max(x_hi, c.x);
    y_lo = std::min(y_lo, c.y);
    y_hi = std::max(y_hi, c.y);
  }
  x_lo = std::max(0, x_lo - kReachCells);
  x_hi = std::min(kMapX - 1, x_hi + kReachCells);
  y_lo = std::max(0, y_lo - kReachCells);
  y_hi = std::min(kMapY - 1, y_hi + kReachCells);

  std::vector<InteractionPose> candidates;
  std::vector<float> weights;
  for (int x = x_lo; x <= x_hi; ++x) {
    for (int y = y_lo; y <= y_hi; ++y) {
      // Standing cells: obstacle-free, observed floor, not where the object itself is.
      if ((*obstacle)[cell_index(x, y)] > 0.5f || in_mask[cell_index(x, y)] != 0 ||
          !column_observed(*query.map, x, y)) {
        continue;
      }
      std::array<HeadingView, 4> views{};
      for (int dx = -kReachCells; dx <= kReachCells; ++dx) {
        for (int dy = -kReachCells; dy <= kReachCells; ++dy) {
          const int cx = x + dx;
          const int cy = y + dy;
          if (!in_grid(cx, cy) || column_at[cell_index(cx, cy)] < 0) {
            continue;
          }
          const double distance = std::hypot(dx, dy) * kVoxelSize;
          if (distance < kMinReach - 1e-9 || distance > kMaxReach + 1e-9) {
            continue;
          }
          const MaskColumn& c = columns[column_at[cell_index(cx, cy)]];
          const double azimuth = std::atan2(static_cast<double>(dy), static_cast<double>(dx));
          for (int yaw = 0; yaw < 4; ++yaw) {
            // Inside this heading's horizontal field of view?
            if (std::abs(std::remainder(azimuth - yaw * M_PI / 2.0, 2.0 * M_PI)) >
                kHalfFov + 1e-9) {
              continue;
            }
            HeadingView& view = views[yaw];
            view.mass += c.mass;
            view.x_sum += c.mass * dx * kVoxelSize;
            view.y_sum += c.mass * dy * kVoxelSize;
            view.height_sum += c.height_sum;
            view.nearest = std::min(view.nearest, distance);
          }
        }
      }
      const Cell cell{x, y};
      const int agent_steps = std::abs(x - query.agent.x) + std::abs(y - query.agent.y);
      for (int yaw = 0; yaw < 4; ++yaw) {
        const HeadingView& view = views[yaw];
        if (view.mass <= 0.0) {
          continue;
        }
        if (query.tried != nullptr && query.tried->count({cell, yaw}) != 0) {
          continue;
        }
        // Pitch toward the mass-weighted centroid of what this heading sees; the camera is
        // at the cell centre, 1.576 m above the floor. Rounded to the 15 degree steps that
        // LookUp/LookDown take. The +-30 degree vertical field of view covers the rounding
        // (7.5 degrees at most), and the clamp leaves the 60..90 degree band in view.
        const double forward = std::hypot(view.x_sum, view.y_sum) / view.mass;
        const double height = view.height_sum / view.mass;
        const double down = std::atan2(kCameraHeight - height, forward) * 180.0 / M_PI;
        const int pitch = std::clamp(static_cast<int>(std::lround(down / kPitchStep)) * kPitchStep,
                                     kMinPitch, kMaxPitch);
        candidates.push_back({cell, yaw, pitch});
        // Nearer the mask is likelier, and a heading that sees more of it; nearer the agent
        // mildly (fewer steps to walk and fewer chances to fail on the way).
        weights.push_back(static_cast<float>(std::exp(-view.nearest / kMaskLength) *
                                             std::exp(-agent_steps * kVoxelSize / kAgentLength) *
                                             std::min(1.0, view.mass / peak)));
      }
    }
  }
  const int chosen = rng.categorical(weights);
  if (chosen < 0) {
    return std::nullopt;
  }
  return candidates[chosen];
}

}  // namespace hlsm
