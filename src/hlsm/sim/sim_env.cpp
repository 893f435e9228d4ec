#include "hlsm/sim/sim_env.h"

#include "hlsm/core/error.h"
#include "hlsm/sim/render/frame_images.h"
#include "hlsm/sim/replay/expert_plan.h"
#include "hlsm/sim/world/episode_setup.h"

namespace hlsm {

SimEnv::SimEnv(const SceneLibrary& library, Renderer* renderer, SimEnvOptions options)
    : library_(library), renderer_(renderer), options_(options) {
  if (renderer_ == nullptr) {
    throw Error("SimEnv needs a renderer");
  }
}

void SimEnv::add_trajectory(const Trajectory& trajectory) {
  for (std::size_t r = 0; r < std::max<std::size_t>(1, trajectory.annotations.size()); ++r) {
    episodes_[episode_key(trajectory, static_cast<int>(r))] = &trajectory;
  }
}

Observation SimEnv::reset(const std::string& episode_key) {
  const auto it = episodes_.find(episode_key);
  if (it == episodes_.end()) {
    throw Error("unknown episode '" + episode_key + "' (expected <split key>/<repeat_idx>)");
  }
  return start(*it->second);
}

Observation SimEnv::start(const Trajectory& trajectory) {
  const SceneAsset& asset = library_.scene(trajectory.scene.floor_plan);
  if (scene_ != asset.floor_plan) {
    renderer_->set_scene(asset);
    scene_ = asset.floor_plan;
  }
  trajectory_ = &trajectory;
  world_ = make_episode_world(asset, trajectory);
  const AgentState& a = world_.agent();
  start_ = ThorPose{a.x, a.y, a.z, a.rotation};
  last_result_ = StepResult::ok();
  return observe();
}

Observation SimEnv::step(const Action& action) {
  if (trajectory_ == nullptr) {
    throw Error("SimEnv::step before reset");
  }
  Action resolved = action;
  if (is_interaction(action.type) && action.object_id.empty()) {
    if (!action.mask) {
      last_result_ = StepResult::fail(FailureReason::kNoTarget, "interaction without a target");
      return observe();
    }
    // The mask refers to the frame the agent saw when it chose the action.
    const int chosen = select_object_by_mask(world_, frame_, *action.mask);
    if (chosen < 0) {
      last_result_ = StepResult::fail(FailureReason::kBadMask, "Bad interact mask");
      return observe();
    }
    resolved.object_id = world_.objects()[chosen].id;
    world_.set_frame_visibility(visible_in_frame(world_, frame_));
  }
  last_result_ = world_.step(resolved);
  world_.clear_frame_visibility();
  return observe();
}

const Trajectory& SimEnv::planned_trajectory() const {
  if (trajectory_ == nullptr || !trajectory_->has_plan()) {
    throw Error(
        "the episode oracle needs a running episode with an expert plan (not a test split)");
  }
  return *trajectory_;
}

ThorPose SimEnv::start_pose() const {
  if (trajectory_ == nullptr) {
    throw Error("SimEnv::start_pose before reset");
  }
  return start_;
}

std::vector<ExpertTarget> SimEnv::expert_targets() const {
  const Trajectory& trajectory = planned_trajectory();
  std::vector<ExpertTarget> targets;
  for (const ExpertInteraction& e :
       expert_interactions(library_.scene(trajectory.scene.floor_plan), trajectory)) {
    targets.push_back(ExpertTarget{e.action, e.object_type, e.box});
  }
  return targets;
}

GoalProgress SimEnv::goal_progress() const {
  const Trajectory& trajectory = planned_trajectory();
  return goal_conditions_met(*trajectory.task_type, GoalTargets::from(*trajectory.pddl_params),
                             world_.snapshot());
}

Observation SimEnv::observe() {
  frame_ = renderer_->render(world_);
  Observation o;
  o.rgb = frame_.rgb;
  o.last_action_success = last_result_.success;
  o.error = last_result_.message;
  if (options_.ground_truth_depth) {
    o.depth = frame_.depth;
  }
  if (options_.ground_truth_segmentation) {
    const std::vector<int> classes = frame_classes(world_, frame_);
    o.segmentation.emplace(classes.begin(), classes.end());
  }
  return o;
}

}  // namespace hlsm
