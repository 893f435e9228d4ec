#pragma once
// The expert plan's interactions with their targets where they were when the expert acted:
// what the oracle high level gives the agent (subgoal type and argument class), and the one
// privileged fact it uses to pick the argument voxels from the agent's own map.

#include <string>
#include <vector>

#include "hlsm/alfred/trajectory.h"
#include "hlsm/core/geometry.h"
#include "hlsm/env/action.h"
#include "hlsm/sim/scene/scene_asset.h"

namespace hlsm {

struct ExpertInteraction {
  int low_action = 0;  // index into low_actions
  ActionType action = ActionType::kPickupObject;
  std::string object_id;
  std::string object_type;
  OrientedBox box;  // AI2-THOR frame, at the time of the interaction
};

// Replays the expert by objectId on a private world; throws hlsm::Error for a test split.
// An interaction the simulator refuses is still listed (its target as it was).
std::vector<ExpertInteraction> expert_interactions(const SceneAsset& asset,
                                                   const Trajectory& trajectory);

}  // namespace hlsm
