// `hlsm map replay` and `hlsm map bench`: the observation model on expert replays with
// oracle perception (ground-truth depth and segmentation from the renderer).

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hlsm/alfred/dataset.h"
#include "hlsm/app/commands.h"
#include "hlsm/core/error.h"
#include "hlsm/core/frames.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/png_image.h"
#include "hlsm/core/progress.h"
#include "hlsm/learning/oracle_replay.h"
#include "hlsm/mapping/map_images.h"
#include "hlsm/mapping/object_voxels.h"
#include "hlsm/mapping/pose_tracker.h"
#include "hlsm/mapping/voxel_map.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/render/frame_images.h"
#include "hlsm/sim/render/renderer.h"
#include "hlsm/sim/replay/expert_replay.h"
#include "hlsm/sim/world/episode_setup.h"

namespace hlsm {

namespace {

struct MapOptions {
  std::string data;
  std::string cache;
  std::string split = "valid_seen";
  int limit = 0;
  std::string json_path;
  std::string pictures;
};

struct MapReplayStats {
  long long interactions = 0;
  long long recalled = 0;
  std::map<std::string, std::array<long long, 2>> by_target;  // interactions, recalled
  double pose_error_max = 0.0;
  long long steps = 0;
  double update_seconds = 0.0;
  std::vector<std::string> missed;  // "<trajectory> step <i>: <action> <objectId>"
};

void replay_one(const SceneAsset& asset, const Trajectory& t, Renderer* renderer,
                MapReplayStats* stats, VoxelMap* out_map, std::vector<std::uint8_t>* strip) {
  OracleMapReplay replay(asset, t, renderer, out_map);
  const World& world = replay.world();
  const MapFrame& frame = replay.frame();
  const VoxelMap& map = *out_map;
  int frames = 0;
  auto observe = [&] {
    const double before = replay.update_seconds();
    replay.observe();
    stats->update_seconds += replay.update_seconds() - before;
    // Every 5th frame into the strip, at most 16 rows.
    if (strip != nullptr && frames % 5 == 0 &&
        strip->size() < std::size_t{16} * kStripWidth * 300 * 3) {
      const auto row = frame_strip_row(replay.last_frame().rgb, replay.last_percept(), map);
      strip->insert(strip->end(), row.begin(), row.end());
    }
    ++frames;
    ++stats->steps;
    // Dead reckoning against the truth.
    const AgentState& a = world.agent();
    const Vec3 truth = frame.to_map(Vec3(a.x, a.y, a.z));
    const PoseTracker& tracker = replay.tracker();
    const CameraPose pose = tracker.camera();
    const double position =
        std::hypot(truth.x() - pose.position.x(), truth.y() - pose.position.y());
    // THOR's rotation grows turning right; the map's yaw grows turning left.
    const int true_quarters = ((t.scene.init_action.rotation - a.rotation) / 90 % 4 + 4) % 4;
    const double yaw = (true_quarters - tracker.yaw_quarters() + 4) % 4 != 0 ? M_PI / 2 : 0.0;
    const double pitch = std::fabs(a.horizon - tracker.pitch_degrees()) * M_PI / 180.0;
    stats->pose_error_max = std::max(stats->pose_error_max, position + yaw + pitch);
  };
  observe();
  for (std::size_t k = 0; k < replay.size(); ++k) {
    const Action& action = replay.action(k);
    if (is_interaction(action.type)) {
      const int target = world.resolve(action.object_id);
      ++stats->interactions;
      const std::string type = target >= 0 ? world.objects()[target].type : "";
      auto& by_type = stats->by_target[std::string(action_name(action.type)) + " " + type];
      ++by_type[0];
      if (target >= 0 &&
          !class_voxels_near_box(map, frame, world.objects()[target].box, class_index(type))
               .empty()) {
        ++stats->recalled;
        ++by_type[1];
      } else {
        stats->missed.push_back(t.split_key + " step " +
                                std::to_string(OracleMapReplay::low_action(k)) + ": " +
                                std::string(action_name(action.type)) + " " + action.object_id);
      }
    }
    replay.step(k);
    observe();
  }
}

void run_map_replay(const MapOptions& o) {
  const auto alfred = alfred_directory(o.data);
  const SceneLibrary library = SceneLibrary::open(alfred.parent_path(), cache_directory(o.cache));
  const AlfredData data = AlfredData::open(alfred);
  std::vector<Trajectory> trajectories = data.load_split(o.split);
  if (!trajectories.empty() && !trajectories.front().has_plan()) {
    throw Error("split " + o.split + " has no expert plans to replay (test split)");
  }
  if (o.limit > 0 && static_cast<std::size_t>(o.limit) < trajectories.size()) {
    trajectories.resize(o.limit);
  }
  auto renderer = Renderer::create();
  std::string scene;
  MapReplayStats stats;
  ProgressBar bar("map replay " + o.split, trajectories.size());
  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0;
  for (const Trajectory& t : trajectories) {
    const SceneAsset& asset = library.scene(t.scene.floor_plan);
    if (scene != asset.floor_plan) {
      renderer->set_scene(asset);
      scene = asset.floor_plan;
    }
    auto map = std::make_unique<VoxelMap>();
    const bool pictures = !o.pictures.empty() && done < 5;
    std::vector<std::uint8_t> strip;
    replay_one(asset, t, renderer.get(), &stats, map.get(), pictures ? &strip : nullptr);
    // Pictures of the first five episodes: the final map and a strip of frames.
    if (pictures) {
      const std::filesystem::path dir(o.pictures);
      const std::string stem = std::to_string(done) + "_" + t.task_id;
      write_png(dir / (stem + "_strip.png"), kStripWidth,
                static_cast<int>(strip.size() / (std::size_t{kStripWidth} * 3)), 3, strip);
      write_top_down_png(*map, dir / (stem + "_topdown.png"));
      write_affordance_png(*map, dir / (stem + "_affordances.png"));
      write_voxel_ply(*map, dir / (stem + "_voxels.ply"));
    }
    bar.update(++done);
  }
  bar.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double recall =
      stats.interactions > 0 ? static_cast<double>(stats.recalled) / stats.interactions : 0.0;
  std::printf(
      "%s: %zu trajectories, target_recall %.4f over %lld interactions, pose_error_max "
      "%.4f, %.3f ms per map update (%.1f s)\n",
      o.split.c_str(), trajectories.size(), recall, stats.interactions, stats.pose_error_max,
      1000.0 * stats.update_seconds / stats.steps, seconds);
  if (!o.json_path.empty()) {
    nlohmann::json j = {{"split", o.split},
                        {"episodes", trajectories.size()},
                        {"target_recall", recall},
                        {"interactions", stats.interactions},
                        {"pose_error_max", stats.pose_error_max},
                        {"steps", stats.steps},
                        {"ms_per_update", 1000.0 * stats.update_seconds / stats.steps},
                        {"wall_seconds", seconds}};
    nlohmann::json by_target = nlohmann::json::object();
    for (const auto& [key, counts] : stats.by_target) {
      by_target[key] = {{"interactions", counts[0]},
                        {"target_recall", static_cast<double>(counts[1]) / counts[0]}};
    }
    j["by_action_and_target_type"] = by_target;
    j["missed"] = stats.missed;
    write_file_atomically(o.json_path, j.dump(2) + "\n");
  }
}

// One full map update (projection, observability, accumulation, affordances) of a rendered
// 300x300 frame with a soft segmentation: every pixel split 0.65 / 0.35 between its true
// class and another, as a learned network's output after the 0.3 filter.
void run_map_bench(const MapOptions& o, bool json) {
  const auto alfred = alfred_directory(o.data);
  const SceneLibrary library = SceneLibrary::open(alfred.parent_path(), cache_directory(o.cache));
  const AlfredData data = AlfredData::open(alfred);
  std::vector<Trajectory> trajectories = data.load_split("valid_seen");
  trajectories.resize(std::min<std::size_t>(trajectories.size(), 5));
  auto renderer = Renderer::create();
  std::vector<Percept> percepts;
  std::vector<CameraPose> cameras;
  for (const Trajectory& t : trajectories) {
    const SceneAsset& asset = library.scene(t.scene.floor_plan);
    renderer->set_scene(asset);
    World world = make_episode_world(asset, t);
    PoseTracker tracker(world.agent().horizon);
    for (std::size_t i = 0; i <= t.low_actions.size(); i += 5) {
      const RenderedFrame f = renderer->render(world);
      const auto classes = frame_classes(world, f);
      Percept p;
      p.depth = f.depth;
      p.trusted.assign(f.depth.size(), 1);
      p.offsets.resize(classes.size() + 1);
      for (std::size_t k = 0; k < classes.size(); ++k) {
        p.offsets[k] = static_cast<int>(p.classes.size());
        p.classes.push_back(static_cast<std::int16_t>(classes[k]));
        p.probabilities.push_back(0.65f);
        p.classes.push_back(static_cast<std::int16_t>((classes[k] * 7 + 13) % kInventoryClass));
        p.probabilities.push_back(0.35f);
      }
      p.offsets[classes.size()] = static_cast<int>(p.classes.size());
      percepts.push_back(std::move(p));
      cameras.push_back(tracker.camera());
      for (std::size_t j = i; j < std::min(i + 5, t.low_actions.size()); ++j) {
        const Action a = expert_action(t.low_actions[j]);
        tracker.update(a.type, world.step(a).success);
      }
    }
  }
  VoxelMap map;
  const int repeats = 5;
  double update_seconds = 0.0;
  double afford_seconds = 0.0;
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t i = 0; i < percepts.size(); ++i) {
      auto start = std::chrono::steady_clock::now();
      map.update(percepts[i], cameras[i]);
      auto mid = std::chrono::steady_clock::now();
      const auto features = map.affordances();
      auto end = std::chrono::steady_clock::now();
      update_seconds += std::chrono::duration<double>(mid - start).count();
      afford_seconds += std::chrono::duration<double>(end - mid).count();
      if (features.empty()) {
        throw Error("no affordances");
      }
    }
  }
  const double n = static_cast<double>(repeats * percepts.size());
  const double ms = 1000.0 * (update_seconds + afford_seconds) / n;
  if (json) {
    std::printf(
        "{\"ms_per_update\": %.3f, \"ms_projection_observability_accumulation\": %.3f, "
        "\"ms_affordances\": %.3f, \"frames\": %d}\n",
        ms, 1000.0 * update_seconds / n, 1000.0 * afford_seconds / n, static_cast<int>(n));
  } else {
    std::printf(
        "%.3f ms per update (%.3f ms projection + observability + accumulation, %.3f ms "
        "affordances) over %d frames\n",
        ms, 1000.0 * update_seconds / n, 1000.0 * afford_seconds / n, static_cast<int>(n));
  }
}

}  // namespace

void add_map_commands(CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "HLSM's semantic voxel map");
  map->require_subcommand(1);
  auto options = std::make_shared<MapOptions>();
  CLI::App* replay =
      map->add_subcommand("replay", "Replay expert trajectories into the map (oracle perception)");
  replay->add_option("--data", options->data, "Shared data directory");
  replay->add_option("--cache", options->cache, "Cache directory for compiled scenes");
  replay->add_option("--split", options->split, "Split to replay")->capture_default_str();
  replay->add_option("--limit", options->limit, "Replay only the first N trajectories");
  replay->add_option("--json", options->json_path, "Write the figures to this JSON file");
  replay->add_option("--pictures", options->pictures,
                     "Write frame strips (RGB | seg | depth | map) and top-down, affordance and "
                     "PLY pictures of the first 5 episodes here");
  replay->callback([options] { run_map_replay(*options); });

  CLI::App* bench = map->add_subcommand("bench", "Time one full map update of a 300x300 frame");
  bench->add_option("--data", options->data, "Shared data directory");
  bench->add_option("--cache", options->cache, "Cache directory for compiled scenes");
  auto json = std::make_shared<bool>(false);
  bench->add_flag("--json", *json, "Print JSON");
  bench->callback([options, json] { run_map_bench(*options, *json); });
}

}  // namespace hlsm
