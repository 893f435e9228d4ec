#pragma once
// Checks of an episode's initial world: what keeps it from being faithful, and, where the
// episode has a plan, how its containment agrees with the receptacles the plan records.
// Measures only: nothing here shapes a scene or a world.

#include <string>
#include <vector>

#include "hlsm/alfred/trajectory.h"
#include "hlsm/sim/scene/scene_asset.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

// One line each: the agent's start cell not navigable, a posed type without a metadata
// shape, an object above the floor that starts in or on nothing, a toggle naming a type the scene
// lacks. Empty when all is well.
std::vector<std::string> episode_setup_problems(const SceneAsset& asset, const Scene& scene,
                                                const World& world);

// The plan's coordinateReceptacleObjectId of each object's first pickup against the
// receptacle the object starts in or on (by type, and the nearest of the type to the
// recorded coordinates).
struct ContainmentCheck {
  int checked = 0;
  int agreed = 0;
  std::vector<std::string> disagreements;  // "<object id>: <world's> vs <plan's> type"
};
ContainmentCheck check_containment(const World& world, const Trajectory& trajectory);

}  // namespace hlsm
