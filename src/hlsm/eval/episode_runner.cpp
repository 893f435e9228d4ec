#include "hlsm/eval/episode_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <utility>

#include "hlsm/core/error.h"
#include "hlsm/core/frames.h"
#include "hlsm/core/ontology.h"
#include "hlsm/highlevel/oracle_high_level.h"
#include "hlsm/mapping/map_images.h"

namespace hlsm {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The oracle high level's steps: the expert's interactions as subgoal types and classes.
std::vector<OracleStep> oracle_steps(const std::vector<ExpertTarget>& targets) {
  std::vector<OracleStep> steps;
  for (const ExpertTarget& t : targets) {
    const auto type = subgoal_type_of(t.action);
    if (!type) {
      throw Error("expert target with a non-interaction action " +
                  std::string(action_name(t.action)));
    }
    OracleStep step;
    step.type = *type;
    step.argument_class = class_index(t.object_type);
    step.target_box = t.box;
    steps.push_back(step);
  }
  return steps;
}

std::vector<std::pair<SubgoalType, int>> step_pairs(const std::vector<OracleStep>& steps) {
  std::vector<std::pair<SubgoalType, int>> out;
  for (const OracleStep& s : steps) {
    out.emplace_back(s.type, s.argument_class);
  }
  return out;
}

// How the action loop ended, and what failed on the way.
struct LoopOutcome {
  EpisodeEnd end = EpisodeEnd::kStop;
  int steps = 0;
  int failures = 0;
  int blocked_moves = 0;
  int failed_interactions = 0;
  double agent_seconds = 0.0;
  std::string last_error;  // "<action>: <error>" of the last failed action
};

void print_trace_line(int step, const HierarchicalAgent& agent, const Action& action,
                      const Observation& observation) {
  const Cell c = agent_cell(agent.pose());
  std::fprintf(stderr, "%4d (%d,%d) yaw %d pitch %d | %-40s | %s%s%s\n", step, c.x, c.y,
               agent.pose().yaw_quarters(), agent.pose().pitch_degrees(), agent.activity().c_str(),
               std::string(action_name(action.type)).c_str(),
               observation.last_action_success ? "" : " FAILED: ",
               observation.last_action_success ? "" : observation.error.c_str());
}

// The agent acts from `observation` on until Stop, the horizon or the failure limit.
LoopOutcome run_actions(Env& env, HierarchicalAgent& agent, Observation observation,
                        const EpisodeLimits& limits, EpisodeTrace* trace) {
  LoopOutcome out;
  while (true) {
    if (out.steps >= limits.horizon) {
      out.end = EpisodeEnd::kHorizon;
      return out;
    }
    const auto think = Clock::now();
    const Action action = agent.act(observation);
    out.agent_seconds += seconds_since(think);
    if (trace != nullptr && out.steps % trace->strip_every == 0 &&
        trace->strip.size() < static_cast<std::size_t>(trace->strip_rows) * kStripWidth * 300 * 3) {
      const auto row = frame_strip_row(observation.rgb, agent.percept(), agent.map());
      trace->strip.insert(trace->strip.end(), row.begin(), row.end());
    }
    if (action.type == ActionType::kStop) {
      out.end = EpisodeEnd::kStop;
      return out;
    }
    observation = env.step(action);
    if (limits.trace) {
      print_trace_line(out.steps, agent, action, observation);
    }
    if (!observation.last_action_success) {
      ++out.failures;
      out.last_error = std::string(action_name(action.type)) + ": " + observation.error;
      if (action.type == ActionType::kMoveAhead) {
        ++out.blocked_moves;
      } else if (is_interaction(action.type)) {
        ++out.failed_interactions;
      }
      if (out.failures >= limits.max_failures) {
        out.end = EpisodeEnd::kFailureLimit;
        return out;
      }
    }
    ++out.steps;
  }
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

std::optional<FailureCategory> high_level_category(
    const std::vector<std::pair<SubgoalType, int>>& passed,
    const std::vector<std::pair<SubgoalType, int>>& expert, bool stopped) {
  const std::size_t n = std::min(passed.size(), expert.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (passed[i].first != expert[i].first) {
      return FailureCategory::kWrongSubgoalType;
    }
    if (passed[i].second != expert[i].second) {
      return FailureCategory::kWrongArgument;
    }
  }
  if (stopped && passed.size() < expert.size()) {
    return FailureCategory::kStoppedEarly;
  }
  return std::nullopt;
}

std::unique_ptr<HighLevelController> make_oracle_high_level(const std::string& /*instruction*/,
                                                            const EpisodeOracle& oracle) {
  const ThorPose a = oracle.start_pose();
  return std::make_unique<OracleHighLevel>(oracle_steps(oracle.expert_targets()),
                                           MapFrame(a.x, a.y, a.z, a.rotation));
}

EpisodeResult run_episode(Env& env, const EpisodeOracle* oracle, HierarchicalAgent& agent,
                          const Trajectory& trajectory, int repeat_idx, std::uint64_t seed,
                          const EpisodeLimits& limits, EpisodeTrace* trace,
                          const HighLevelFactory& make_high_level) {
  if (oracle == nullptr) {
    throw Error(
        "evaluation needs an episode oracle (ALFRED's goal check and the expert plan's "
        "targets), which this environment does not provide");
  }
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

  Observation first = env.reset(episode_key(trajectory, repeat_idx));
  const std::unique_ptr<HighLevelController> high_level =
      make_high_level ? make_high_level(result.instruction, *oracle)
                      : make_oracle_high_level(result.instruction, *oracle);
  agent.reset(high_level.get(), seed);
  const LoopOutcome loop = run_actions(env, agent, std::move(first), limits, trace);

  const GoalProgress goal = oracle->goal_progress();
  result.record.success = goal.satisfied();
  result.record.goal_conditions_met = goal.met;
  result.record.goal_conditions_total = goal.total;
  result.record.steps = loop.steps;
  result.end = loop.end;
  result.failed_actions = loop.failures;
  result.subgoals_done = agent.subgoals_done();
  result.subgoals_failed = agent.subgoals_failed();
  result.category = categorize(result.record.success, loop.end, agent.gave_up(), agent.exploring(),
                               agent.last_failure(), loop.blocked_moves, loop.failed_interactions);
  if (result.category != FailureCategory::kNone) {
    const bool stopped = loop.end == EpisodeEnd::kStop && !agent.gave_up();
    if (const auto own = high_level_category(
            agent.passed_subgoals(), step_pairs(oracle_steps(oracle->expert_targets())), stopped)) {
      result.category = *own;
    }
  }
  if (result.category != FailureCategory::kNone) {
    result.failure_detail = "while " + agent.activity();
    if (!agent.last_failure_detail().empty()) {
      result.failure_detail += "; last failed subgoal " + agent.last_failure_detail();
    }
    if (!loop.last_error.empty()) {
      result.failure_detail += "; last failed action " + loop.last_error;
    }
  }
  result.agent_seconds = loop.agent_seconds;
  result.wall_seconds = seconds_since(start);
  return result;
}

}  // namespace hlsm
