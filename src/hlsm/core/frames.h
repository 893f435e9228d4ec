#pragma once
// Conventions of AI2-THOR's world frame shared by everything that moves on ALFRED's grid:
// y up, 0.25 m cells, rotation 0 faces +z and 90 faces +x.

#include <array>
#include <cmath>

#include "hlsm/core/geometry.h"

namespace hlsm {

inline constexpr double kGridCell = 0.25;

// The cell offset (dx, dz) of one MoveAhead at `rotation` degrees (0, 90, 180, 270).
inline std::array<int, 2> grid_forward(int rotation) {
  switch (((rotation % 360) + 360) % 360) {
    case 0:
      return {0, 1};
    case 90:
      return {1, 0};
    case 180:
      return {0, -1};
    default:
      return {-1, 0};
  }
}

// The map frame of an episode (HLSM's; docs/mapping.md) in AI2-THOR's world: origin
// on the floor under the agent's start, x along its starting heading, y to its left, z up.
// `start_*` are the agent's THOR position and rotation (degrees) at the start; the floor
// lies 1.576 m below the camera, which is 0.675 m above the agent's y.
struct MapFrame {
  double x0 = 0.0;
  double z0 = 0.0;
  double floor = 0.0;
  Vec3 forward = Vec3(0.0, 0.0, 1.0);  // THOR (x, y, z) of map +x
  Vec3 left = Vec3(-1.0, 0.0, 0.0);    // THOR of map +y

  MapFrame() = default;
  MapFrame(double start_x, double start_y, double start_z, int start_rotation) {
    const double r = start_rotation * M_PI / 180.0;
    x0 = start_x;
    z0 = start_z;
    floor = start_y + 0.675 - 1.576;
    forward = Vec3(std::sin(r), 0.0, std::cos(r));
    left = Vec3(-std::cos(r), 0.0, std::sin(r));
  }
  Vec3 to_thor(const Vec3& m) const {
    return Vec3(x0, floor, z0) + m.x() * forward + m.y() * left + Vec3(0.0, m.z(), 0.0);
  }
  Vec3 to_map(const Vec3& t) const {
    const Vec3 d = t - Vec3(x0, floor, z0);
    return {d.dot(forward), d.dot(left), d.y()};
  }
};

}  // namespace hlsm
