#pragma once
// Oracle subgoals, to measure the low level before the learned high level exists: the
// types and argument classes of the expert plan's interactions, in order, then Stop. The
// 3D argument mask comes from the agent's own map: the voxels of the argument class near
// the expert's target object (class_voxels_near_box; 1 where they overlap it, less where
// they are only near), empty while the map holds none, which makes the low level explore.
// The target's box is the only privileged input.

#include <vector>

#include "hlsm/core/frames.h"
#include "hlsm/core/geometry.h"
#include "hlsm/highlevel/high_level_controller.h"

namespace hlsm {

struct OracleStep {
  SubgoalType type = SubgoalType::kPickup;
  int argument_class = -1;
  OrientedBox target_box;  // AI2-THOR frame
};

class OracleHighLevel : public HighLevelController {
 public:
  static constexpr float kNearVoxelWeight = 0.4f;

  OracleHighLevel(std::vector<OracleStep> steps, const MapFrame& frame);

  Subgoal next(const HighLevelInput& input, Rng& rng) override;
  std::vector<float> argument_mask(const Subgoal& subgoal, const VoxelMap& map) const override;
  void finished(const Subgoal& subgoal, bool passed) override;

  int steps_done() const { return done_; }
  int steps_total() const { return static_cast<int>(steps_.size()); }

 private:
  std::vector<OracleStep> steps_;
  MapFrame frame_;
  int done_ = 0;
};

}  // namespace hlsm
