// The low-level controller's per-step planning: GoTo's value iteration on a furnished room
// with half its floor unseen, and Explore's candidate mask on a map built from a look-around
// in a walled room. Run: build/bin/hlsm_bench_lowlevel.

#include <cmath>

#include <benchmark/benchmark.h>

#include "hlsm/lowlevel/exploration.h"
#include "hlsm/lowlevel/value_iteration_planner.h"

namespace {

using hlsm::cell_index;

// A 6 x 8 m room (grid x 18..42, y 14..46) with a door, two furniture blocks and a
// one-cell bumper margin, unseen beyond y = 30, the goal by the far wall.
hlsm::NavigationProblem room_problem() {
  hlsm::NavigationProblem p;
  p.obstacle.assign(hlsm::kGridCells, 1.0f);
  p.goal.assign(hlsm::kGridCells, 0.0f);
  p.unobserved.assign(hlsm::kGridCells, 1.0f);
  for (int x = 0; x < hlsm::kMapX; ++x) {
    for (int y = 0; y < hlsm::kMapY; ++y) {
      const bool inside = x > 18 && x < 42 && y > 14 && y < 46;
      const bool furniture =
          (x >= 22 && x <= 27 && y >= 20 && y <= 24) || (x >= 33 && x <= 38 && y >= 34 && y <= 40);
      const bool door = x == 42 && y >= 28 && y <= 31;
      if ((inside && !furniture) || door) {
        p.obstacle[cell_index(x, y)] = 0.0f;
      }
      if (y <= 30) {
        p.unobserved[cell_index(x, y)] = 0.0f;
      }
    }
  }
  p.goal[cell_index(30, 44)] = 1.0f;
  return p;
}

void BM_ValueIteration(benchmark::State& state) {
  const hlsm::NavigationProblem problem = room_problem();
  hlsm::ValueIterationPlanner planner;
  for (auto _ : state) {
    planner.plan(problem);
    benchmark::DoNotOptimize(planner.values().data());
  }
  state.counters["best_action"] = static_cast<double>(planner.best_action({30, 30}));
}
BENCHMARK(BM_ValueIteration)->Unit(benchmark::kMicrosecond);

// One frame of a box room (walls at x = -3, 2.5 m and y = -2, 3.5 m) with a floor, from
// the start's camera pitched 30 degrees down and turned `yaw` left.
void look(hlsm::VoxelMap* map, double yaw) {
  hlsm::CameraPose cam;
  cam.yaw = yaw;
  cam.pitch = M_PI / 6.0;
  const hlsm::CameraIntrinsics k;
  const hlsm::Mat3 r = cam.rotation();
  const int floor = hlsm::class_index("Floor");
  const int wall = hlsm::class_index("Wall");
  std::vector<float> depth(300 * 300, 0.0f);
  std::vector<int> labels(300 * 300, -1);
  for (int v = 0; v < 300; ++v) {
    for (int u = 0; u < 300; ++u) {
      const hlsm::Vec3 ray =
          r * hlsm::Vec3((u + 0.5 - k.cx) / k.focal, (v + 0.5 - k.cy) / k.focal, 1.0);
      double t = 1e9;
      int cls = -1;
      const auto hit = [&](double d, int c) {
        if (d > 0.0 && d < t) {
          t = d;
          cls = c;
        }
      };
      hit(-cam.position.z() / ray.z(), floor);
      hit((ray.x() > 0 ? 2.5 : -3.0) / ray.x(), wall);
      hit((ray.y() > 0 ? 3.5 : -2.0) / ray.y(), wall);
      if (t <= 5.0) {
        depth[v * 300 + u] = static_cast<float>(t);
        labels[v * 300 + u] = cls;
      }
    }
  }
  map->update(hlsm::Percept::from_labels(depth, labels, 300, 300), cam);
}

void BM_ExplorationCandidates(benchmark::State& state) {
  hlsm::VoxelMap map;
  for (int i = 0; i < 3; ++i) {  // three of the four headings: one side stays unseen
    look(&map, i * M_PI / 2.0);
  }
  int candidates = 0;
  for (auto _ : state) {
    const std::vector<float> mask = hlsm::exploration_candidates(map);
    benchmark::DoNotOptimize(mask.data());
    candidates = 0;
    for (const float m : mask) {
      candidates += m > 0.0f;
    }
  }
  state.counters["candidates"] = candidates;
}
BENCHMARK(BM_ExplorationCandidates)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
