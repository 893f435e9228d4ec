#include "hlsm/eval/episode_runner.h"

#include <chrono>
#include <cstdio>

#include "hlsm/core/frames.h"
#include "hlsm/core/ontology.h"
#include "hlsm/highlevel/oracle_high_level.h"
#include "hlsm/mapping/map_images.h"
#include "hlsm/sim/expert_plan.h"

namespace hlsm {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<OracleStep> oracle_steps(const SceneAsset& asset, const Trajectory& trajectory) {
  std::vector<OracleStep> steps;
  for (const ExpertInteraction& e : expert_interactions(asset, trajectory)) {
    OracleStep step;
    step.type = *subgoal_type_of(e.action);
    step.argument_class = class_index(e.object_type);
    step.target_box = e.box;
    steps.push_back(step);
  }
  return steps;
}

}  // namespace

FailureCategory categorize(bool success, EpisodeEnd end, bool gave_up, bool exploring,
                           SkillFailure last, int blocked_moves, int failed_interactions) {
  if (success) {
    return FailureCategory::kNone;
  }
  if (end == EpisodeEnd::kStop && !gave_up) {
    return FailureCategory::kWrongObject;  // every subgoal passed
  }
  if (exploring) {
    return FailureCategory::kTargetNeverFound;
  }
  if (end == EpisodeEnd::kFailureLimit) {
    return blocked_moves > failed_interactions ? FailureCategory::kNavigationBlocked
                                               : FailureCategory::kInteractionFailed;
  }
  switch (last) {
    case SkillFailure::kTargetNotFound:
      return FailureCategory::kTargetNeverFound;
    case SkillFailure::kNavigation:
      return FailureCategory::kNavigationBlocked;
    case SkillFailure::kInteraction:
      return FailureCategory::kInteractionFailed;
    case SkillFailure::kNone:
      break;
  }
  return end == EpisodeEnd::kStop ? FailureCategory::kWrongObject : FailureCategory::kHorizon;
}

EpisodeResult run_oracle_episode(SimEnv& env, HierarchicalAgent& agent, const SceneAsset& asset,
                                 const Trajectory& trajectory, int repeat_idx, std::uint64_t seed,
                                 const EpisodeLimits& limits, EpisodeTrace* trace) {
  const auto start = Clock::now();
  EpisodeResult result;
  result.record.trajectory = trajectory.split_key;
  result.record.repeat_idx = repeat_idx;
  result.record.task_type = *trajectory.task_type;
  result.record.expert_length = trajectory.expert_length();
  result.floor_plan = trajectory.scene.floor_plan;
  if (repeat_idx < static_cast<int>(trajectory.annotations.size())) {
    result.instruction = trajectory.annotations[repeat_idx].task_desc;
  }

  Observation observation = env.start(trajectory);
  const AgentState& a = env.world().agent();
  OracleHighLevel high_level(oracle_steps(asset, trajectory), MapFrame(a.x, a.y, a.z, a.rotation));
  agent.reset(&high_level, seed);

  int steps = 0;
  int failures = 0;
  int blocked_moves = 0;
  int failed_interactions = 0;
  double agent_seconds = 0.0;
  std::string last_error;
  EpisodeEnd end = EpisodeEnd::kStop;
  while (true) {
    if (steps >= limits.horizon) {
      end = EpisodeEnd::kHorizon;
      break;
    }
    const auto think = Clock::now();
    const Action action = agent.act(observation);
    agent_seconds += seconds_since(think);
    if (trace != nullptr && steps % trace->strip_every == 0 &&
        trace->strip.size() < static_cast<std::size_t>(trace->strip_rows) * kStripWidth * 300 * 3) {
      const auto row = frame_strip_row(observation.rgb, agent.percept(), agent.map());
      trace->strip.insert(trace->strip.end(), row.begin(), row.end());
    }
    if (action.type == ActionType::kStop) {
      end = EpisodeEnd::kStop;
      break;
    }
    observation = env.step(action);
    if (limits.trace) {
      const Cell c = agent_cell(agent.pose());
      std::fprintf(stderr, "%4d (%d,%d) yaw %d pitch %d | %-40s | %s%s%s\n", steps, c.x, c.y,
                   agent.pose().yaw_quarters(), agent.pose().pitch_degrees(),
                   agent.activity().c_str(), std::string(action_name(action.type)).c_str(),
                   observation.last_action_success ? "" : " FAILED: ",
                   observation.last_action_success ? "" : observation.error.c_str());
    }
    if (!observation.last_action_success) {
      ++failures;
      last_error = std::string(action_name(action.type)) + ": " + observation.error;
      if (action.type == ActionType::kMoveAhead) {
        ++blocked_moves;
      } else if (is_interaction(action.type)) {
        ++failed_interactions;
      }
      if (failures >= limits.max_failures) {
        end = EpisodeEnd::kFailureLimit;
        break;
      }
    }
    ++steps;
  }

  const GoalProgress goal = env.goal_progress();
  result.record.success = goal.satisfied();
  result.record.goal_conditions_met = goal.met;
  result.record.goal_conditions_total = goal.total;
  result.record.steps = steps;
  result.end = end;
  result.failed_actions = failures;
  result.subgoals_done = agent.subgoals_done();
  result.subgoals_failed = agent.subgoals_failed();
  result.category = categorize(result.record.success, end, agent.gave_up(), agent.exploring(),
                               agent.last_failure(), blocked_moves, failed_interactions);
  if (result.category != FailureCategory::kNone) {
    result.failure_detail = "while " + agent.activity();
    if (!agent.last_failure_detail().empty()) {
      result.failure_detail += "; last failed subgoal " + agent.last_failure_detail();
    }
    if (!last_error.empty()) {
      result.failure_detail += "; last failed action " + last_error;
    }
  }
  result.agent_seconds = agent_seconds;
  result.wall_seconds = seconds_since(start);
  return result;
}

}  // namespace hlsm
