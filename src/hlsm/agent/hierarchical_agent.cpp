#include "hlsm/agent/hierarchical_agent.h"

#include "hlsm/lowlevel/primitive_skills.h"

namespace hlsm {

HierarchicalAgent::HierarchicalAgent(Perception* perception, const InteractionPoseModel* pose_model)
    : perception_(perception), pose_model_(pose_model) {}

void HierarchicalAgent::reset(HighLevelController* high_level, std::uint64_t seed) {
  high_level_ = high_level;
  rng_ = Rng(seed);
  map_ = std::make_unique<VoxelMap>();
  affordances_.clear();
  pose_ = PoseTracker(kNominalPitch);
  inventory_ = Inventory();
  history_.clear();
  memory_ = NavigationMemory();
  planner_ = ValueIterationPlanner();
  tried_.clear();
  init_ = std::make_unique<InitSkill>();
  init_done_ = false;
  skill_.reset();
  last_action_.reset();
  last_mask_.clear();
  path_.clear();
  last_failure_ = SkillFailure::kNone;
  last_failure_detail_.clear();
  last_subgoal_.clear();
  gave_up_ = false;
  subgoals_done_ = 0;
  subgoals_failed_ = 0;
  passed_.clear();
  log_.clear();
}

std::string HierarchicalAgent::activity() const {
  if (!init_done_) {
    return "Init";
  }
  if (!skill_) {
    return "Plan";
  }
  const Subgoal& s = skill_->subgoal();
  const std::string phase = skill_->phase_name();
  return phase + " " + (s.argument_class >= 0 ? std::string(class_name(s.argument_class)) : "") +
         " (" + s.describe() + ")";
}

bool HierarchicalAgent::exploring() const {
  return skill_ != nullptr && skill_->phase_name() == "Explore";
}

void HierarchicalAgent::observe(const Observation& observation) {
  if (last_action_) {
    const ActionType type = last_action_->type;
    const bool ok = observation.last_action_success;
    if (type == ActionType::kMoveAhead) {
      memory_.record_move(agent_cell(pose_), pose_.yaw_quarters(), ok);
    }
    pose_.update(type, ok);
    if (ok && type == ActionType::kPickupObject && inventory_.empty()) {
      inventory_.pickup(previous_percept_, last_mask_);
    } else if (ok && type == ActionType::kPutObject) {
      inventory_.put();
    }
  }
  const int argument = skill_ ? skill_->subgoal().argument_class : -1;
  previous_percept_ = std::move(percept_);
  percept_ = perception_->perceive(observation, argument);
  map_->update(percept_, pose_.camera());
  affordances_ = map_->affordances();
  path_.push_back(agent_cell(pose_));
}

Action HierarchicalAgent::act(const Observation& observation) {
  observe(observation);
  std::optional<Action> action = next_action(observation);
  if (!action) {
    gave_up_ = true;
    action = Action::navigation(ActionType::kStop);
  }
  last_action_ = action;
  last_mask_ = action->mask ? action->mask->pixels : std::vector<std::uint8_t>();
  return *action;
}

std::optional<Action> HierarchicalAgent::next_action(const Observation& observation) {
  SkillContext context;
  context.map = map_.get();
  context.affordances = &affordances_;
  context.percept = &percept_;
  context.pose = &pose_;
  context.memory = &memory_;
  context.last_action_success = observation.last_action_success;
  context.last_action_error = observation.error;
  context.rng = &rng_;
  context.planner = &planner_;

  if (!init_done_) {
    SkillStep step = init_->act(context);
    if (step.running()) {
      return step.action;
    }
    init_done_ = true;
  }
  for (int k = 0; k < kMaxSubgoalsPerStep; ++k) {
    if (!skill_) {
      HighLevelInput input{map_.get(), &inventory_, &history_};
      Subgoal subgoal = high_level_->next(input, rng_);
      if (subgoal.type == SubgoalType::kStop) {
        log_.emplace_back("Stop");
        return Action::navigation(ActionType::kStop);
      }
      const std::string description = subgoal.describe();
      if (description != last_subgoal_) {
        tried_.clear();  // tried poses belong to retries of one subgoal
        last_subgoal_ = description;
      }
      HighLevelController* high_level = high_level_;
      ArgumentMaskSource source = [high_level, subgoal](const VoxelMap& map) {
        return high_level->argument_mask(subgoal, map);
      };
      skill_ = std::make_unique<InteractSkill>(std::move(subgoal), std::move(source), pose_model_,
                                               &tried_);
    }
    SkillStep step = skill_->act(context);
    if (step.running()) {
      return step.action;
    }
    const bool passed = step.status == SkillStatus::kPassed;
    const Subgoal& done = skill_->subgoal();
    log_.push_back(done.describe() + (passed ? ": passed" : ": failed, " + step.detail));
    if (passed) {
      history_.add(done.type, done.argument_mask);
      passed_.emplace_back(done.type, done.argument_class);
      ++subgoals_done_;
    } else {
      last_failure_ = step.failure;
      last_failure_detail_ = done.describe() + ": " + step.detail;
      ++subgoals_failed_;
    }
    high_level_->finished(done, passed);
    skill_.reset();
    // The outcome was already seen; later skills start from a clean slate.
    context.last_action_success = true;
    context.last_action_error.clear();
  }
  return std::nullopt;
}

}  // namespace hlsm
