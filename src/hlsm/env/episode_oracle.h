#pragma once
// What the evaluation may know of the running episode beyond the agent's observations: the
// privileged facts of oracle subgoals and ALFRED's goal check. An environment that knows
// them implements this beside Env (the built-in simulator does; a bridge to AI2-THOR would
// take them from the agent's metadata, an expert replay and ALFRED's goal checker). Only
// the evaluation asks; the agent never sees it.

#include <string>
#include <vector>

#include "hlsm/alfred/goal_conditions.h"
#include "hlsm/alfred/trajectory.h"
#include "hlsm/core/geometry.h"
#include "hlsm/env/action.h"

namespace hlsm {

// The key Env::reset takes for the episode of `trajectory`'s annotation `repeat_idx`.
inline std::string episode_key(const Trajectory& trajectory, int repeat_idx) {
  return trajectory.split_key + "/" + std::to_string(repeat_idx);
}

// A pose in AI2-THOR's world frame: metres on the 0.25 m grid, y up.
struct ThorPose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  int rotation = 0;  // degrees: 0 faces +z, 90 faces +x
};

// One interaction of the expert plan, with its target where it was when the expert acted.
struct ExpertTarget {
  ActionType action = ActionType::kPickupObject;
  std::string object_type;  // ALFRED's object type ("Apple", "Fridge", ...)
  OrientedBox box;          // AI2-THOR frame
};

// Facts of the episode the environment last reset; every method throws hlsm::Error before
// the first reset.
class EpisodeOracle {
 public:
  virtual ~EpisodeOracle() = default;

  // The agent's pose when the episode started (the origin of HLSM's map frame).
  virtual ThorPose start_pose() const = 0;
  // The expert plan's interactions in order; throws for an episode without a plan.
  virtual std::vector<ExpertTarget> expert_targets() const = 0;
  // ALFRED's goal check of the current state; throws for an episode without a plan.
  virtual GoalProgress goal_progress() const = 0;
};

}  // namespace hlsm
