#pragma once
// The agent's pose by dead reckoning, never read from the simulator: from the start (yaw 0,
// pitch 30 degrees down, camera 1.576 m above the floor), each successful MoveAhead adds
// 0.25 m along the heading, RotateLeft/Right turn by +-90 degrees, LookDown/LookUp tilt by
// +-15 degrees. Failed actions change nothing.

#include "hlsm/core/camera.h"
#include "hlsm/env/action.h"

namespace hlsm {

class PoseTracker {
 public:
  explicit PoseTracker(int start_pitch_degrees = 30);

  void update(ActionType action, bool success);

  // Map-frame grid position (cells of 0.25 m from the start), heading and pitch.
  int x_cells() const { return x_; }
  int y_cells() const { return y_; }
  int yaw_quarters() const { return yaw_; }  // 0..3, +1 = 90 degrees left
  int pitch_degrees() const { return pitch_; }
  CameraPose camera() const;

 private:
  int x_ = 0;
  int y_ = 0;
  int yaw_ = 0;
  int pitch_ = 30;
};

}  // namespace hlsm
