#pragma once
// The built-in simulator behind the Env interface: an ALFRED episode on its compiled scene,
// rendered after every step; it is also the episode's oracle (expert targets, goal check).
// Interactions by mask pick their object from the frame the agent last saw, by ALFRED's IoU rule.
// The ground-truth depth and segmentation of HLSM's ablations are filled in only when asked for.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hlsm/alfred/goal_conditions.h"
#include "hlsm/alfred/trajectory.h"
#include "hlsm/env/env.h"
#include "hlsm/env/episode_oracle.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/render/renderer.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

struct SimEnvOptions {
  bool ground_truth_depth = false;
  bool ground_truth_segmentation = false;
};

class SimEnv : public Env, public EpisodeOracle {
 public:
  // `renderer` is shared by the episodes; `library` and `trajectories` must outlive the env.
  SimEnv(const SceneLibrary& library, Renderer* renderer, SimEnvOptions options = {});

  // Episodes `reset` may start, keyed episode_key(trajectory, repeat_idx).
  void add_trajectory(const Trajectory& trajectory);

  Observation reset(const std::string& episode_key) override;
  Observation step(const Action& action) override;
  // Starts an episode of `trajectory` directly.
  Observation start(const Trajectory& trajectory);

  // The oracle of the running episode; the expert targets come from a replay of the expert
  // on a private copy of the world.
  ThorPose start_pose() const override;
  std::vector<ExpertTarget> expert_targets() const override;
  GoalProgress goal_progress() const override;

  // The last step's outcome in the simulator's own terms, for failure analysis.
  const StepResult& last_result() const { return last_result_; }
  // Read-only views for tools and tests, never for the agent.
  const World& world() const { return world_; }
  const RenderedFrame& frame() const { return frame_; }

 private:
  Observation observe();
  // The running episode's trajectory, which must have a plan; throws otherwise.
  const Trajectory& planned_trajectory() const;

  const SceneLibrary& library_;
  Renderer* renderer_;
  SimEnvOptions options_;
  std::map<std::string, const Trajectory*> episodes_;
  const Trajectory* trajectory_ = nullptr;
  ThorPose start_;     // the agent's pose at the episode's start
  std::string scene_;  // the floor plan the renderer holds
  World world_;
  RenderedFrame frame_;
  StepResult last_result_;
};

}  // namespace hlsm
