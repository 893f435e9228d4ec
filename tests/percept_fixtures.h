#pragma once
// Cameras and percepts for tests, computed by hand.

#include <vector>

#include "hlsm/core/camera.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm::testing {

// A level camera at the start (map origin, 1.576 m up) looking along +x.
inline CameraPose level_camera() {
  CameraPose c;
  c.position = Vec3(0.0, 0.0, 1.576);
  c.yaw = 0.0;
  c.pitch = 0.0;
  return c;
}

// The floor seen from the start's camera (1.576 m up, pitched 30 degrees down), out to
// `max_depth`, labelled `floor_cls`; 300x300, nothing elsewhere.
inline Percept floor_percept(int floor_cls, double max_depth) {
  constexpr int kW = 300;
  constexpr int kH = 300;
  const CameraIntrinsics k;
  CameraPose cam;
  cam.pitch = M_PI / 6.0;
  const Mat3 r = cam.rotation();
  std::vector<float> depth(kW * kH, 0.0f);
  std::vector<int> labels(kW * kH, -1);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const Vec3 ray = r * Vec3((u + 0.5 - k.cx) / k.focal, (v + 0.5 - k.cy) / k.focal, 1.0);
      if (ray.z() < 0.0 && cam.position.z() / -ray.z() <= max_depth) {
        depth[v * kW + u] = static_cast<float>(cam.position.z() / -ray.z());
        labels[v * kW + u] = floor_cls;
      }
    }
  }
  return Percept::from_labels(depth, labels, kW, kH);
}

}  // namespace hlsm::testing
