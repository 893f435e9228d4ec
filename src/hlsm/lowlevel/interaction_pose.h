#pragma once
// GoFor's interaction pose: where to stand, which way to face and how far to tilt so the
// subgoal's 3D argument mask is within reach and in view. The interface is the one the
// learned navigation model (the original's NavModel) will implement; for now a
// hand-written sampler stands behind it.

#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "hlsm/core/random.h"
#include "hlsm/lowlevel/grid.h"
#include "hlsm/mapping/subgoal_history.h"

namespace hlsm {

struct InteractionPose {
  Cell cell;
  int yaw_quarters = 0;    // heading, grid.h
  int pitch_degrees = 30;  // positive looks down, a multiple of 15 in [-30, 60]

  bool operator<(const InteractionPose& o) const {
    return std::tie(cell, yaw_quarters) < std::tie(o.cell, o.yaw_quarters);
  }
};

// (cell, yaw) pairs already tried for the current subgoal, kept across its retries.
using TriedPoses = std::set<std::pair<Cell, int>>;

struct InteractionPoseQuery {
  const VoxelMap* map = nullptr;
  const std::vector<float>* argument_mask = nullptr;  // kNumVoxels, VoxelMap::index order
  SubgoalType type = SubgoalType::kPickup;
  Cell agent;
  const std::vector<float>* obstacle = nullptr;  // [x][y] obstacles (bumpers included)
  const TriedPoses* tried = nullptr;
};

class InteractionPoseModel {
 public:
  virtual ~InteractionPoseModel() = default;
  // A pose not yet tried, or nothing if none qualifies.
  virtual std::optional<InteractionPose> sample(const InteractionPoseQuery& query,
                                                Rng& rng) const = 0;
};

// The hand-written sampler: observed, obstacle-free floor cells from which some voxel of
// the argument mask lies within interaction reach (horizontal distance at most 1.25 m from
// the voxel centre, at least one cell away) and inside the field of view once the agent
// faces it and tilts toward it; among those, nearer the mask's voxels is likelier, then
// nearer the agent. Candidates are (cell, heading) pairs: a heading qualifies when mask
// voxels within reach lie within +-30 degrees of it, and the pitch aims at their centroid.
// Mask voxels are those of at least half the mask's peak value. `type` is not used.
class InteractionPoseSampler : public InteractionPoseModel {
 public:
  std::optional<InteractionPose> sample(const InteractionPoseQuery& query, Rng& rng) const override;
};

}  // namespace hlsm
