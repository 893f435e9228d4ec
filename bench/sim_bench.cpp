// Speed of the simulator: loading a compiled scene, setting up an episode, one visibility
// query, replaying a whole expert trajectory, rendering one frame, and an episode rendered
// at every step (incrementally, and with a whole-scene upload every frame).
// Run: build/bin/hlsm_bench_sim; data from HLSM_SHARED or ../shared, scenes from the cache.

#include <benchmark/benchmark.h>

#include "hlsm/alfred/dataset.h"
#include "hlsm/core/paths.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/render/renderer.h"
#include "hlsm/sim/replay/expert_replay.h"
#include "hlsm/sim/world/episode_setup.h"

namespace {

struct Fixture {
  hlsm::SceneLibrary library;
  std::vector<hlsm::Trajectory> trajectories;
};

const Fixture& fixture() {
  static const Fixture* f = [] {
    const auto alfred = hlsm::alfred_directory();
    auto* out = new Fixture{hlsm::SceneLibrary::open(alfred.parent_path(), hlsm::cache_directory()),
                            hlsm::AlfredData::open(alfred).load_split("valid_seen")};
    return out;
  }();
  return *f;
}

void BM_LoadSceneAsset(benchmark::State& state) {
  const auto path = fixture().library.directory() / "FloorPlan1.json";
  const std::string text = hlsm::read_file(path);
  for (auto _ : state) {
    benchmark::DoNotOptimize(hlsm::scene_asset_from_json(text, path.string()));
  }
}
BENCHMARK(BM_LoadSceneAsset)->Unit(benchmark::kMillisecond);

void BM_EpisodeSetup(benchmark::State& state) {
  const hlsm::Trajectory& t = fixture().trajectories.front();
  const hlsm::SceneAsset& asset = fixture().library.scene(t.scene.floor_plan);
  for (auto _ : state) {
    benchmark::DoNotOptimize(hlsm::make_episode_world(asset, t));
  }
}
BENCHMARK(BM_EpisodeSetup)->Unit(benchmark::kMicrosecond);

void BM_Visibility(benchmark::State& state) {
  const hlsm::Trajectory& t = fixture().trajectories.front();
  const hlsm::World world =
      hlsm::make_episode_world(fixture().library.scene(t.scene.floor_plan), t);
  int i = 0;
  const int n = static_cast<int>(world.objects().size());
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.is_visible(i));
    i = (i + 1) % n;
  }
}
BENCHMARK(BM_Visibility)->Unit(benchmark::kMicrosecond);

void BM_ReplayTrajectory(benchmark::State& state) {
  const hlsm::Trajectory& t = fixture().trajectories.front();
  const hlsm::SceneAsset& asset = fixture().library.scene(t.scene.floor_plan);
  for (auto _ : state) {
    benchmark::DoNotOptimize(hlsm::replay_trajectory(asset, t));
  }
  state.counters["steps_per_second"] = benchmark::Counter(
      static_cast<double>(t.expert_length()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReplayTrajectory)->Unit(benchmark::kMicrosecond);

// One frame: RGB, depth and instances at 300x300 (llvmpipe threads as the environment
// sets them: LP_NUM_THREADS=1 for one core), with the scene's static objects uploaded
// once (argument 0) or the whole scene tessellated and uploaded every frame (1). Wall time,
// and the process's CPU time: llvmpipe rasterizes on a thread of its own.
void BM_Render(benchmark::State& state) {
  const hlsm::Trajectory& t = fixture().trajectories.front();
  const hlsm::SceneAsset& asset = fixture().library.scene(t.scene.floor_plan);
  const hlsm::World world = hlsm::make_episode_world(asset, t);
  auto renderer = hlsm::Renderer::create();
  renderer->set_whole_scene_upload(state.range(0) != 0);
  renderer->set_scene(asset);
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer->render(world));
  }
}
BENCHMARK(BM_Render)
    ->ArgName("whole_scene")
    ->Arg(0)
    ->Arg(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// An episode of the trajectory with a frame rendered at every step, as `hlsm sim bench`
// does: set-up, the scene set (its static objects uploaded on the first frame), the steps.
void BM_ReplayRendered(benchmark::State& state) {
  const hlsm::Trajectory& t = fixture().trajectories.front();
  const hlsm::SceneAsset& asset = fixture().library.scene(t.scene.floor_plan);
  auto renderer = hlsm::Renderer::create();
  renderer->set_whole_scene_upload(state.range(0) != 0);
  for (auto _ : state) {
    hlsm::World world = hlsm::make_episode_world(asset, t);
    renderer->set_scene(asset);
    benchmark::DoNotOptimize(renderer->render(world));
    for (const hlsm::LowAction& low : t.low_actions) {
      world.step(hlsm::expert_action(low));
      benchmark::DoNotOptimize(renderer->render(world));
    }
  }
  state.counters["steps_per_second"] = benchmark::Counter(
      static_cast<double>(t.low_actions.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReplayRendered)
    ->ArgName("whole_scene")
    ->Arg(0)
    ->Arg(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
