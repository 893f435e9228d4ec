// `hlsm eval`: runs the agent on a split's episodes in the simulator and writes the results
// file (docs/results_format.md, with the evaluation extras), optionally a report with
// pictures; `--merge` joins the results of shards into one.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hlsm/agent/hierarchical_agent.h"
#include "hlsm/alfred/dataset.h"
#include "hlsm/app/commands.h"
#include "hlsm/app/subgoal_model_options.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/progress.h"
#include "hlsm/core/random.h"
#include "hlsm/eval/episode_pictures.h"
#include "hlsm/eval/episode_result.h"
#include "hlsm/eval/episode_runner.h"
#include "hlsm/eval/report.h"
#include "hlsm/highlevel/learned_high_level.h"
#include "hlsm/lowlevel/interaction_pose.h"
#include "hlsm/nn/compute_threads.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/render/renderer.h"
#include "hlsm/sim/sim_env.h"

namespace hlsm {

namespace {

struct EvalOptions {
  std::string data;
  std::string cache;
  std::string split = "valid_seen";
  std::string perception = "oracle";
  std::string subgoals = "learned";
  std::string subgoal_model;
  std::string ablate;
  int threads = 1;
  int limit = 0;
  bool per_trajectory = false;
  std::string shard = "0/1";
  std::uint64_t seed = 1;
  std::string json_path;
  std::string report;
  int pictures = 8;
  std::vector<std::string> merge;
  std::vector<std::size_t> only;
  bool trace = false;
};

struct Shard {
  int index = 0;
  int count = 1;
};

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) {
      throw std::invalid_argument("no slash");
    }
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) {
      throw std::invalid_argument("index");
    }
    const std::string count = text.substr(slash + 1);
    s.count = std::stoi(count, &used);
    if (used != count.size()) {
      throw std::invalid_argument("count");
    }
  } catch (const std::exception&) {
    throw Error("--shard '" + text + "': expected i/n, e.g. 0/4");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw Error("--shard '" + text + "': need 0 <= i < n");
  }
  return s;
}

void print_summary(const EvalRun& run) {
  const auto counts = failure_counts(run);
  long long steps = 0;
  double agent = 0.0;
  int successes = 0;
  for (const EpisodeResult& e : run.episodes) {
    steps += e.record.steps;
    agent += e.agent_seconds;
    successes += e.record.success ? 1 : 0;
  }
  const double n = std::max<double>(1.0, static_cast<double>(run.episodes.size()));
  std::printf(
      "%s (%s perception, %s subgoals): %zu episodes, SR %.4f, %lld steps, %.2f ms "
      "agent per step, %.1f s\n",
      run.split.c_str(), run.perception.c_str(), run.subgoals.c_str(), run.episodes.size(),
      successes / n, steps, steps > 0 ? 1000.0 * agent / static_cast<double>(steps) : 0.0,
      run.wall_seconds);
  for (const auto& [name, count] : counts) {
    if (name != "none" && count > 0) {
      std::printf("  %-20s %d\n", name.c_str(), count);
    }
  }
}

void run_merge(const EvalOptions& o) {
  std::vector<EvalRun> shards;
  for (const std::string& path : o.merge) {
    shards.push_back(read_eval_run(path));
  }
  const EvalRun run = merge_eval_runs(shards, o.merge);
  if (!o.json_path.empty()) {
    write_eval_run(o.json_path, run);
  }
  if (!o.report.empty()) {
    write_report(o.report, run, {});
  }
  print_summary(run);
}

void run_eval(const EvalOptions& o) {
  if (!o.merge.empty()) {
    run_merge(o);
    return;
  }
  if (o.subgoals != "oracle" && o.subgoals != "learned") {
    throw Error("--subgoals '" + o.subgoals + "': expected oracle or learned");
  }
  const SubgoalAblation ablation = parse_ablation(o.ablate);
  if (o.subgoals == "oracle" && !o.ablate.empty()) {
    throw Error("--ablate applies to the learned high level (--subgoals learned)");
  }
  std::unique_ptr<Perception> perception = make_perception(o.perception);
  const Shard shard = parse_shard(o.shard);
  set_compute_threads(std::max(1, o.threads));
  std::optional<SubgoalModelBundle> bundle;
  HighLevelFactory make_high_level;
  if (o.subgoals == "learned") {
    bundle.emplace(load_subgoal_model(subgoal_model_directory(o.subgoal_model)));
    make_high_level = [&bundle, ablation](const std::string& instruction, const EpisodeOracle&) {
      return std::make_unique<LearnedHighLevel>(&*bundle, instruction, ablation);
    };
  }

  const auto alfred = alfred_directory(o.data);
  const SceneLibrary library = SceneLibrary::open(alfred.parent_path(), cache_directory(o.cache));
  const AlfredData data = AlfredData::open(alfred);
  const std::vector<Trajectory> trajectories = data.load_split(o.split);
  if (!trajectories.empty() && !trajectories.front().has_plan()) {
    throw Error("split " + o.split +
                " has no expert plans: oracle subgoals and goal checks need valid_seen, "
                "valid_unseen or train");
  }
  // Episodes: trajectory x annotation (one per trajectory with --per-trajectory), then the
  // limit, then this shard's share.
  struct Episode {
    const Trajectory* trajectory;
    int repeat;
    std::size_t number;  // position in the whole run, for the seed
  };
  std::vector<Episode> all;
  for (const Trajectory& t : trajectories) {
    const int repeats =
        o.per_trajectory ? 1 : std::max<int>(1, static_cast<int>(t.annotations.size()));
    for (int r = 0; r < repeats; ++r) {
      all.push_back({&t, r, all.size()});
    }
  }
  if (o.limit > 0 && static_cast<std::size_t>(o.limit) < all.size()) {
    all.resize(o.limit);
  }
  std::vector<Episode> episodes;
  for (const Episode& e : all) {
    const bool chosen =
        o.only.empty() || std::find(o.only.begin(), o.only.end(), e.number) != o.only.end();
    if (chosen && static_cast<int>(e.number % shard.count) == shard.index) {
      episodes.push_back(e);
    }
  }

  auto renderer = Renderer::create();
  SimEnvOptions env_options;
  env_options.ground_truth_depth = perception->needs_ground_truth_depth();
  env_options.ground_truth_segmentation = perception->needs_ground_truth_segmentation();
  SimEnv env(library, renderer.get(), env_options);
  for (const Episode& e : episodes) {
    env.add_trajectory(*e.trajectory);
  }
  // The agent sees only the Env; the evaluation's oracle is the simulator's own knowledge.
  const EpisodeOracle* oracle = &env;
  InteractionPoseSampler pose_model;
  HierarchicalAgent agent(perception.get(), &pose_model);

  EvalRun run;
  run.split = o.split;
  run.perception = o.perception;
  run.subgoals = o.ablate.empty() ? o.subgoals : o.subgoals + "-ablate-" + o.ablate;
  run.seed = o.seed;
  run.per_trajectory = o.per_trajectory;
  run.shard = o.shard;
  std::vector<EpisodePictures> pictures;
  const std::size_t picture_every =
      o.pictures > 0 ? std::max<std::size_t>(1, episodes.size() / o.pictures) : 0;

  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar("eval " + o.split, episodes.size());
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const Episode& e = episodes[i];
    const bool sampled = !o.report.empty() && picture_every > 0 && i % picture_every == 0 &&
                         pictures.size() < static_cast<std::size_t>(o.pictures);
    EpisodeTrace trace;
    const std::uint64_t seed = Rng::derive(o.seed, e.number).next();
    EpisodeLimits limits;
    limits.trace = o.trace;
    run.episodes.push_back(run_episode(env, oracle, agent, *e.trajectory, e.repeat, seed, limits,
                                       sampled ? &trace : nullptr, make_high_level));
    if (sampled) {
      pictures.push_back(
          write_episode_pictures(o.report, std::to_string(e.number), i, trace, agent));
    }
    bar.update(i + 1);
  }
  bar.finish();
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.json_path.empty()) {
    write_eval_run(o.json_path, run);
  }
  if (!o.report.empty()) {
    write_report(o.report, run, pictures);
  }
  print_summary(run);
}

}  // namespace

void add_eval_commands(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand("eval", "Evaluate the agent on a split in the simulator");
  eval->add_option("--data", o->data, "Shared data directory");
  eval->add_option("--cache", o->cache, "Cache directory for compiled scenes");
  eval->add_option("--split", o->split, "Split to evaluate")->capture_default_str();
  eval->add_option("--perception", o->perception, "oracle | learned")->capture_default_str();
  eval->add_option("--subgoals", o->subgoals,
                   "learned (the subgoal model) | oracle (the expert plan)")
      ->capture_default_str();
  eval->add_option("--subgoal-model", o->subgoal_model,
                   "Subgoal model directory (default: the shipped models/subgoals)");
  eval->add_option("--ablate", o->ablate,
                   "Inputs the learned high level goes without: language, history, state "
                   "(comma-separated)");
  eval->add_option("--threads", o->threads, "LibTorch threads")->capture_default_str();
  eval->add_option("--limit", o->limit, "Evaluate only the first N episodes");
  eval->add_flag("--per-trajectory", o->per_trajectory,
                 "One episode per trajectory (its first annotation) instead of one per "
                 "annotation");
  eval->add_option("--shard", o->shard, "Run shard i of n (episodes i, i+n, ...)")
      ->capture_default_str();
  eval->add_option("--seed", o->seed, "Seed of every random choice")->capture_default_str();
  eval->add_option("--json", o->json_path, "Write the results file here");
  eval->add_option("--report", o->report,
                   "Write a report (report.md, index.html, pictures) into this directory");
  eval->add_option("--pictures", o->pictures, "Episodes with pictures in the report")
      ->capture_default_str();
  eval->add_option("--merge", o->merge,
                   "Merge these shard results files (of one run) instead of running")
      ->expected(1, -1);
  eval->add_option("--only", o->only, "Run only these episode numbers (positions in the run)")
      ->delimiter(',');
  eval->add_flag("--trace", o->trace, "Print every action with what the agent is doing");
  eval->callback([o] { run_eval(*o); });
}

}  // namespace hlsm
