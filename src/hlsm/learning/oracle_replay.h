#pragma once
// An expert trajectory replayed with oracle perception into HLSM's voxel map, as the
// original's data collection (reference §6): Init's 4 RotateLeft, then the expert's low
// actions, each frame perceived from the renderer's ground-truth depth and segmentation.

#include <cstddef>
#include <vector>

#include "hlsm/alfred/trajectory.h"
#include "hlsm/core/frames.h"
#include "hlsm/mapping/pose_tracker.h"
#include "hlsm/mapping/voxel_map.h"
#include "hlsm/sim/render/renderer.h"
#include "hlsm/sim/scene/scene_asset.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

class OracleMapReplay {
 public:
  static constexpr int kInitTurns = 4;

  // `renderer` must have the asset's scene set; `map` is what observe() updates.
  OracleMapReplay(const SceneAsset& asset, const Trajectory& trajectory, Renderer* renderer,
                  VoxelMap* map);

  // The actions: the Init turns, then the expert's (interactions by objectId).
  std::size_t size() const { return actions_.size(); }
  const Action& action(std::size_t k) const { return actions_[k]; }
  // The index into low_actions of action k (negative for the Init turns).
  static int low_action(std::size_t k) { return static_cast<int>(k) - kInitTurns; }

  // Renders the current view, perceives it with oracle perception and updates the map.
  void observe();
  // Executes action k in the world and dead-reckons the pose.
  StepResult step(std::size_t k);

  const World& world() const { return world_; }
  const MapFrame& frame() const { return frame_; }
  const PoseTracker& tracker() const { return tracker_; }
  const RenderedFrame& last_frame() const { return frame_image_; }
  const Percept& last_percept() const { return percept_; }
  // Seconds spent in the map updates so far.
  double update_seconds() const { return update_seconds_; }

 private:
  World world_;
  MapFrame frame_;
  PoseTracker tracker_;
  Renderer* renderer_;
  VoxelMap* map_;
  std::vector<Action> actions_;
  RenderedFrame frame_image_;
  Percept percept_;
  double update_seconds_ = 0.0;
};

}  // namespace hlsm
