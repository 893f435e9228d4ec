#pragma once
// ALFRED's reset of one episode on a compiled scene: object toggles, the movable objects
// at their recorded poses (with the ids ALFRED formats from them), what they start in or
// on, and the agent at init_action.

#include "hlsm/alfred/trajectory.h"
#include "hlsm/sim/scene/scene_asset.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

// The metadata movable of `type` whose pivot is nearest `position`, whose shape and flags
// an object posed there takes; nullptr where the scene has none of the type.
const MovableReference* nearest_movable(const SceneAsset& asset, const std::string& type,
                                        const Vec3& position);

// The box of `ref`'s shape posed at `position` with `rotation` (the pose's frame).
OrientedBox posed_box(const MovableReference& ref, const Vec3& position, const Mat3& rotation);

// The episode's initial world from its `scene` record alone (what a test episode carries):
// no plan, path, bbox or mask of the episode is read. Throws hlsm::Error if the record is
// not of the asset's floor plan.
World make_episode_world(const SceneAsset& asset, const Scene& scene);
// The same for a trajectory: its `scene` record only.
World make_episode_world(const SceneAsset& asset, const Trajectory& trajectory);

}  // namespace hlsm
