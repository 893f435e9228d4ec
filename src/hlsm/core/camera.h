#pragma once
// HLSM's camera and map frame (docs/mapping.md): 300x300 pixels, 60 degree field of
// view (f = 259.8 px, principal point 150, 150); the map frame is right-handed with z up,
// x along the agent's starting heading, y to its left, origin on the floor under its
// starting position. Yaw turns left positive; pitch is positive looking down.

#include <cmath>

#include "hlsm/core/geometry.h"

namespace hlsm {

struct CameraIntrinsics {
  int width = 300;
  int height = 300;
  double focal = 150.0 / std::tan(M_PI / 6.0);  // 259.81 px
  double cx = 150.0;
  double cy = 150.0;
};

// The camera in the map frame.
struct CameraPose {
  Vec3 position = Vec3(0.0, 0.0, 1.576);
  double yaw = 0.0;    // radians, about +z
  double pitch = 0.0;  // radians, positive looks down

  // Map coordinates of a point given in the camera frame (x right, y down, z forward).
  Vec3 to_map(const Vec3& camera_point) const;
  // Camera-frame coordinates (x right, y down, z forward) of a map point.
  Vec3 to_camera(const Vec3& map_point) const;
  Mat3 rotation() const;  // columns: right, down, forward in map coordinates
};

}  // namespace hlsm
