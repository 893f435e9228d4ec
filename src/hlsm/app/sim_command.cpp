// `hlsm sim build`, `check`, `replay`, `state`, `render` and `bench`.

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hlsm/alfred/dataset.h"
#include "hlsm/alfred/trajectory_reader.h"
#include "hlsm/app/commands.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/png_image.h"
#include "hlsm/core/progress.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/render/frame_images.h"
#include "hlsm/sim/render/renderer.h"
#include "hlsm/sim/replay/expert_replay.h"
#include "hlsm/sim/replay/replay_text.h"
#include "hlsm/sim/world/episode_check.h"
#include "hlsm/sim/world/episode_setup.h"

namespace hlsm {

namespace {

struct SimOptions {
  std::string data;
  std::string cache;
  bool force = false;
  std::string split = "valid_seen";
  std::string interact = "objectid";
  int limit = 0;
  std::string json_path;
  std::string trajectory;
  int step = -1;
  std::string out;
  bool all = false;
};

void add_data_options(CLI::App* command, SimOptions* options) {
  command->add_option("--data", options->data,
                      "Shared data directory (holding alfred/ and ai2thor/); default "
                      "$HLSM_SHARED, then ../shared");
  command->add_option("--cache", options->cache,
                      "Cache directory for compiled scenes; default $XDG_CACHE_HOME/hlsm, "
                      "then ~/.cache/hlsm");
}

// The shared directory above the ALFRED one, whichever the flag names.
std::filesystem::path shared_root(const std::string& flag) {
  return alfred_directory(flag).parent_path();
}

SceneLibrary open_library(const SimOptions& o) {
  const auto shared = shared_root(o.data);
  require_directory(shared / "ai2thor", "building scenes");
  std::unique_ptr<ProgressBar> bar;
  return SceneLibrary::open(shared, cache_directory(o.cache), o.force,
                            [&bar](std::size_t done, std::size_t total) {
                              if (!bar) {
                                bar = std::make_unique<ProgressBar>("building scenes", total);
                              }
                              bar->update(done);
                            });
}

void run_replay(const SimOptions& o) {
  InteractMode mode;
  if (o.interact == "objectid") {
    mode = InteractMode::kObjectId;
  } else if (o.interact == "mask") {
    mode = InteractMode::kMask;
  } else {
    throw Error("--interact must be objectid or mask, not '" + o.interact + "'");
  }
  const SceneLibrary library = open_library(o);
  const AlfredData data = AlfredData::open(alfred_directory(o.data));
  std::vector<Trajectory> trajectories = data.load_split(o.split);
  if (!trajectories.empty() && !trajectories.front().has_plan()) {
    throw Error("split " + o.split + " has no expert plans to replay (test split)");
  }
  if (o.limit > 0 && static_cast<std::size_t>(o.limit) < trajectories.size()) {
    trajectories.resize(o.limit);
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<ReplayEpisode> episodes;
  episodes.reserve(trajectories.size());
  ProgressBar bar("replaying " + o.split, trajectories.size());
  ReplaySummary running;
  std::unique_ptr<Renderer> renderer;
  std::string renderer_scene;
  if (mode == InteractMode::kMask) {
    renderer = Renderer::create();
  }
  for (const Trajectory& t : trajectories) {
    const SceneAsset& asset = library.scene(t.scene.floor_plan);
    if (renderer && renderer_scene != asset.floor_plan) {
      renderer->set_scene(asset);
      renderer_scene = asset.floor_plan;
    }
    episodes.push_back(replay_trajectory(asset, t, renderer.get()));
    running.add(episodes.back());
    bar.update(episodes.size());
  }
  bar.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%s: %d trajectories, goal success %.4f, gc %.4f, MoveAhead success %.4f, "
      "interaction success %.4f (%.1f s)\n",
      o.split.c_str(), running.episodes, running.goal_success_rate(), running.gc(),
      running.nav_success_rate(), running.interaction_success_rate(), seconds);
  if (mode == InteractMode::kMask) {
    std::printf("mask agreement %.4f, mask IoU %.4f over %lld interactions\n",
                running.mask_agreement(), running.mask_iou(), running.mask_interactions);
  }
  std::fputs(replay_report_text(mode, episodes).c_str(), stdout);
  if (!o.json_path.empty()) {
    write_file_atomically(o.json_path, replay_report_json(o.split, mode, episodes, seconds) + "\n");
    std::printf("report written to %s\n", o.json_path.c_str());
  }
}

// The kind of a set-up problem: its text without the object's id.
std::string problem_kind(const std::string& problem) {
  const auto space = problem.find(' ');
  return problem.find('|') < space ? "<object>" + problem.substr(space) : problem;
}

// Sets up every episode of the split from its `scene` record, as an agent would start it.
void run_check(const SimOptions& o) {
  const SceneLibrary library = open_library(o);
  const AlfredData data = AlfredData::open(alfred_directory(o.data));
  std::vector<std::string> splits = {o.split};
  if (o.split == "all") {
    splits = data.split_file().names();
  }
  nlohmann::json report = nlohmann::json::object();
  int failed = 0;
  for (const std::string& split : splits) {
    const std::vector<Trajectory> trajectories = data.load_split(split);
    ProgressBar bar("setting up " + split, trajectories.size());
    int set_up = 0;
    int with_problems = 0;
    ContainmentCheck containment;
    std::map<std::string, int> kinds;
    std::vector<std::string> examples;
    for (const Trajectory& t : trajectories) {
      try {
        const SceneAsset& asset = library.scene(t.scene.floor_plan);
        const World world = make_episode_world(asset, t.scene);
        ++set_up;
        const auto problems = episode_setup_problems(asset, t.scene, world);
        with_problems += problems.empty() ? 0 : 1;
        for (const std::string& p : problems) {
          ++kinds[problem_kind(p)];
          if (examples.size() < 10) {
            examples.push_back(t.split_key + ": " + p);
          }
        }
        if (t.has_plan()) {
          const ContainmentCheck c = check_containment(world, t);
          containment.checked += c.checked;
          containment.agreed += c.agreed;
          for (const std::string& d : c.disagreements) {
            if (containment.disagreements.size() < 10) {
              containment.disagreements.push_back(t.split_key + ": " + d);
            }
          }
        }
      } catch (const Error& e) {
        ++failed;
        examples.push_back(t.split_key + ": cannot be set up: " + e.what());
      }
      bar.update(static_cast<std::size_t>(set_up + failed));
    }
    bar.finish();
    std::printf("%s: %d of %zu trajectories set up, %d with problems\n", split.c_str(), set_up,
                trajectories.size(), with_problems);
    for (const auto& [kind, n] : kinds) {
      std::printf("  %5d  %s\n", n, kind.c_str());
    }
    for (const std::string& e : examples) {
      std::printf("  e.g. %s\n", e.c_str());
    }
    report[split] = {{"trajectories", trajectories.size()},
                     {"set_up", set_up},
                     {"with_problems", with_problems},
                     {"problems", kinds}};
    if (containment.checked > 0) {
      const double agreement = static_cast<double>(containment.agreed) / containment.checked;
      std::printf(
          "  initial containment agrees with the plan's recorded receptacle: %d of %d (%.4f)\n",
          containment.agreed, containment.checked, agreement);
      for (const std::string& d : containment.disagreements) {
        std::printf("  e.g. %s\n", d.c_str());
      }
      report[split]["containment_checked"] = containment.checked;
      report[split]["containment_agreement"] = agreement;
    }
  }
  if (!o.json_path.empty()) {
    write_file_atomically(o.json_path, report.dump(1) + "\n");
  }
  if (failed > 0) {
    throw Error(std::to_string(failed) + " trajectories could not be set up");
  }
}

void run_state(const SimOptions& o) {
  if (o.trajectory.empty()) {
    throw Error("--traj PATH is required");
  }
  const Trajectory t = load_trajectory(o.trajectory);
  const SceneLibrary library = open_library(o);
  World world = make_episode_world(library.scene(t.scene.floor_plan), t);
  const int steps = o.step < 0 ? 0 : std::min<int>(o.step, t.expert_length());
  for (int i = 0; i < steps; ++i) {
    const StepResult r = world.step(expert_action(t.low_actions[i]));
    if (!r.success) {
      std::fprintf(stderr, "step %d (%s): failed: %s\n", i,
                   t.low_actions[i].api_action.action.c_str(), r.message.c_str());
    }
  }
  std::printf("%s\n", world.to_json().c_str());
}

void run_render(const SimOptions& o) {
  const Trajectory t = load_trajectory(o.trajectory);
  if (!o.all && o.step < 0) {
    throw Error("give --step N (expert steps to replay before the frame) or --all");
  }
  const SceneLibrary library = open_library(o);
  const SceneAsset& asset = library.scene(t.scene.floor_plan);
  World world = make_episode_world(asset, t);
  auto renderer = Renderer::create();
  renderer->set_scene(asset);
  const std::filesystem::path out(o.out);
  const int last = o.all ? t.expert_length() : std::min(o.step, t.expert_length());
  ProgressBar bar("rendering", static_cast<std::size_t>(last) + 1);
  for (int i = 0; i <= last; ++i) {
    if (o.all || i == last) {
      char prefix[32];
      std::snprintf(prefix, sizeof(prefix), o.all ? "%04d_" : "", i);
      const RenderedFrame frame = renderer->render(world);
      write_frame_images(world, frame, out, o.all ? prefix : "");
      // Where the next action is an interaction with a recorded mask: the mask over the
      // frame, to compare the scene with AI2-THOR's.
      if (i < t.expert_length() && t.low_actions[i].interaction &&
          t.low_actions[i].interaction->has_mask) {
        const BinaryMask mask = decode_rle(t.low_actions[i].interaction->mask);
        std::vector<std::uint8_t> overlay = frame.rgb.data;
        for (std::size_t p = 0; p < mask.pixels.size(); ++p) {
          if (mask.pixels[p] != 0) {
            overlay[p * 3] = static_cast<std::uint8_t>(overlay[p * 3] / 2 + 127);
            overlay[p * 3 + 1] /= 2;
            overlay[p * 3 + 2] /= 2;
          }
        }
        write_png(out / (std::string(o.all ? prefix : "") + "recorded_mask.png"), frame.width,
                  frame.height, 3, overlay);
      }
    }
    if (i < last) {
      const StepResult r = world.step(expert_action(t.low_actions[i]));
      if (!r.success) {
        std::fprintf(stderr, "step %d (%s): failed: %s\n", i,
                     t.low_actions[i].api_action.action.c_str(), r.message.c_str());
      }
    }
    bar.update(i + 1);
  }
  bar.finish();
  std::printf("%s frames written to %s (renderer: %s)\n", o.all ? "all" : "rgb, depth and seg",
              out.string().c_str(), renderer->device().c_str());
}

// Steps per second of one process: expert trajectories' mix of moves, turns, looks and
// interactions, each step rendering RGB, depth and instances.
void run_bench(const SimOptions& o, bool json) {
  const SceneLibrary library = open_library(o);
  const AlfredData data = AlfredData::open(alfred_directory(o.data));
  std::vector<Trajectory> trajectories = data.load_split("valid_seen");
  const std::size_t count = o.limit > 0 ? static_cast<std::size_t>(o.limit) : 20;
  if (trajectories.size() > count) {
    trajectories.resize(count);
  }
  auto renderer = Renderer::create();
  long long steps = 0;
  long long interactions = 0;
  double seconds = 0.0;
  for (const Trajectory& t : trajectories) {
    const SceneAsset& asset = library.scene(t.scene.floor_plan);
    renderer->set_scene(asset);
    World world = make_episode_world(asset, t);
    const auto start = std::chrono::steady_clock::now();
    RenderedFrame frame = renderer->render(world);
    for (const LowAction& low : t.low_actions) {
      const Action action = expert_action(low);
      interactions += is_interaction(action.type) ? 1 : 0;
      world.step(action);
      frame = renderer->render(world);
      ++steps;
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const double rate = steps / seconds;
  if (json) {
    std::printf(
        "{\"steps_per_second\": %.1f, \"steps\": %lld, \"interactions\": %lld, "
        "\"seconds\": %.3f, \"renderer\": \"%s\"}\n",
        rate, steps, interactions, seconds, renderer->device().c_str());
  } else {
    std::printf(
        "%.1f steps/s (%lld steps of %zu expert trajectories, %lld interactions, each "
        "rendering RGB, depth and instances at 300x300; %s)\n",
        rate, steps, trajectories.size(), interactions, renderer->device().c_str());
  }
}

}  // namespace

void add_sim_commands(CLI::App& app) {
  CLI::App* sim = app.add_subcommand("sim", "The simulator of ALFRED's floor plans");
  sim->require_subcommand(1);
  auto options = std::make_shared<SimOptions>();

  CLI::App* build = sim->add_subcommand(
      "build",
      "Compile the 120 floor plans into the cache, calibrated against ALFRED's recorded bboxes");
  add_data_options(build, options.get());
  build->add_flag("--force", options->force, "Rebuild even if the cache is up to date");
  build->callback([options] {
    const SceneLibrary library = open_library(*options);
    std::printf("%zu scenes in %s\n", library.floor_plans().size(),
                library.directory().string().c_str());
  });

  CLI::App* replay = sim->add_subcommand("replay", "Replay expert trajectories; report fidelity");
  add_data_options(replay, options.get());
  replay->add_option("--split", options->split, "Split to replay")->capture_default_str();
  replay->add_option("--interact", options->interact, "Interaction targets: objectid or mask")
      ->capture_default_str();
  replay->add_option("--limit", options->limit, "Replay only the first N trajectories");
  replay->add_option("--json", options->json_path, "Write the full report to this JSON file");
  replay->callback([options] { run_replay(*options); });

  CLI::App* check = sim->add_subcommand(
      "check", "Set up every episode of a split from its scene record alone; report problems");
  add_data_options(check, options.get());
  check->add_option("--split", options->split, "Split to set up, or all")->capture_default_str();
  check->add_option("--json", options->json_path, "Write the counts to this JSON file");
  check->callback([options] { run_check(*options); });

  CLI::App* state = sim->add_subcommand("state", "Dump the world state of a trajectory as JSON");
  add_data_options(state, options.get());
  state->add_option("--traj", options->trajectory, "A traj_data.json file")->required();
  state->add_option("--step", options->step, "Expert steps to replay first (default 0)");
  state->callback([options] { run_state(*options); });

  CLI::App* bench = sim->add_subcommand("bench", "Steps per second of simulation with rendering");
  add_data_options(bench, options.get());
  bench->add_option("--limit", options->limit, "Number of valid_seen trajectories (default 20)");
  auto bench_json = std::make_shared<bool>(false);
  bench->add_flag("--json", *bench_json, "Print JSON");
  bench->callback([options, bench_json] { run_bench(*options, *bench_json); });

  CLI::App* render = sim->add_subcommand("render", "Render a trajectory's frames as PNG");
  add_data_options(render, options.get());
  render->add_option("--traj", options->trajectory, "A traj_data.json file")->required();
  render->add_option("--step", options->step, "Render the frame after N expert steps");
  render->add_flag("--all", options->all, "Render every frame of the replay (0000_rgb.png, ...)");
  render->add_option("--out", options->out, "Output directory")->required();
  render->callback([options] { run_render(*options); });
}

}  // namespace hlsm
