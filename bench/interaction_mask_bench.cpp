// The interaction mask (docs/agent.md) on a 300x300 frame from a camera pitched
// 30 deg, with a soft two-class segmentation per pixel. Arguments: 0 = a small object
// (2x2x2 voxels on a counter 1.25 m ahead, its class segmented over a patch), the usual
// case; 1 = a dense mask (every voxel of z-levels 0..3 at 0.02, its class everywhere), the
// worst case, where every ray runs its full length; 2 = an empty mask.
// Run: build/bin/hlsm_bench_interaction_mask.

#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "hlsm/lowlevel/interaction_mask.h"

namespace {

constexpr int kClass = 40;

struct Scene {
  hlsm::Percept object_percept;
  hlsm::Percept dense_percept;
  hlsm::CameraPose camera;
  std::vector<float> object_mask = std::vector<float>(hlsm::kNumVoxels, 0.0f);
  std::vector<float> dense_mask = std::vector<float>(hlsm::kNumVoxels, 0.0f);
  std::vector<float> empty_mask = std::vector<float>(hlsm::kNumVoxels, 0.0f);
};

hlsm::Percept percept(bool everywhere) {
  hlsm::Percept p;
  p.depth.assign(300 * 300, 2.0f);
  p.trusted.assign(300 * 300, 1);
  p.offsets.resize(300 * 300 + 1);
  for (int v = 0; v < 300; ++v) {
    for (int u = 0; u < 300; ++u) {
      const int i = v * 300 + u;
      p.offsets[i] = static_cast<int>(p.classes.size());
      const bool patch = u >= 100 && u < 200 && v >= 40 && v < 170;
      const int cls = everywhere || patch ? kClass : 14 + (u / 30 + v / 30) % 100;
      p.classes.push_back(static_cast<std::int16_t>(cls));
      p.probabilities.push_back(0.65f);
      p.classes.push_back(static_cast<std::int16_t>(cls == kClass ? cls + 1 : cls));
      p.probabilities.push_back(0.35f);
    }
  }
  p.offsets[300 * 300] = static_cast<int>(p.classes.size());
  return p;
}

const Scene& scene() {
  static const Scene* s = [] {
    auto* out = new Scene;
    out->camera.pitch = M_PI / 6.0;
    out->object_percept = percept(false);
    out->dense_percept = percept(true);
    int x = 0;
    int y = 0;
    int z = 0;
    hlsm::VoxelMap::voxel_of(hlsm::Vec3(1.25, 0.0, 0.9), &x, &y, &z);
    for (int dx = 0; dx < 2; ++dx) {
      for (int dy = 0; dy < 2; ++dy) {
        for (int dz = 0; dz < 2; ++dz) {
          out->object_mask[hlsm::VoxelMap::index(x + dx, y + dy, z + dz)] = 1.0f;
        }
      }
    }
    for (int vx = 0; vx < hlsm::kMapX; ++vx) {
      for (int vy = 0; vy < hlsm::kMapY; ++vy) {
        for (int vz = 0; vz < 4; ++vz) {
          out->dense_mask[hlsm::VoxelMap::index(vx, vy, vz)] = 0.02f;
        }
      }
    }
    return out;
  }();
  return *s;
}

void BM_InteractionMask(benchmark::State& state) {
  const Scene& s = scene();
  const int which = static_cast<int>(state.range(0));
  const std::vector<float>& mask =
      which == 0 ? s.object_mask : (which == 1 ? s.dense_mask : s.empty_mask);
  const hlsm::Percept& p = which == 1 ? s.dense_percept : s.object_percept;
  long pixels = 0;
  for (auto _ : state) {
    const auto m = hlsm::interaction_mask(mask, p, kClass, s.camera);
    pixels = 0;
    for (const auto b : m) {
      pixels += b;
    }
    benchmark::DoNotOptimize(pixels);
  }
  state.counters["mask_pixels"] = static_cast<double>(pixels);
}
BENCHMARK(BM_InteractionMask)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
