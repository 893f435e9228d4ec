#pragma once
// One evaluation episode, as ALFRED's models/eval/eval_task.py runs it: the agent acts
// until it predicts Stop, the step counter reaches the horizon (1000), or the 10th action
// fails; the goal is checked once, afterwards. The runner drives only the abstract Env;
// what it needs beyond observations (the expert targets of oracle subgoals, the goal
// check) it asks of the EpisodeOracle, which the agent never sees.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hlsm/agent/hierarchical_agent.h"
#include "hlsm/alfred/trajectory.h"
#include "hlsm/env/env.h"
#include "hlsm/env/episode_oracle.h"
#include "hlsm/eval/episode_result.h"

namespace hlsm {

struct EpisodeLimits {
  int horizon = 1000;
  int max_failures = 10;
  bool trace = false;  // print every action and what the agent is doing, to stderr
};

// What a sampled episode keeps for its pictures.
struct EpisodeTrace {
  int strip_every = 5;              // a frame strip row every this many steps
  int strip_rows = 20;              // at most
  std::vector<std::uint8_t> strip;  // rows of frame_strip_row
};

// The failure category of an episode from how it ended (`gave_up`: the agent stopped
// because no subgoal could even start) and what the agent last failed at.
FailureCategory categorize(bool success, EpisodeEnd end, bool gave_up, bool exploring,
                           SkillFailure last, int blocked_moves, int failed_interactions);

// The high level's own failure, from the subgoals that passed (type, argument class) and
// the expert plan's, compared in order: the first difference is a wrong type or a wrong
// argument; none, with fewer passed and the episode ended by Stop, is a stop too early;
// nullopt when the passed subgoals follow the expert's (the low level failed).
std::optional<FailureCategory> high_level_category(
    const std::vector<std::pair<SubgoalType, int>>& passed,
    const std::vector<std::pair<SubgoalType, int>>& expert, bool stopped);

// An episode's high level, from its instruction (the annotation's task_desc) and what
// the evaluation knows (the oracle high level reads the expert plan; the learned one only
// the instruction).
using HighLevelFactory = std::function<std::unique_ptr<HighLevelController>(
    const std::string& instruction, const EpisodeOracle& oracle)>;

// Oracle subgoals: the expert plan's interactions (OracleHighLevel).
std::unique_ptr<HighLevelController> make_oracle_high_level(const std::string& instruction,
                                                            const EpisodeOracle& oracle);

// Runs the episode `repeat_idx` of `trajectory`, started by env.reset(episode_key(...)),
// with the high level `make_high_level` makes (empty: oracle subgoals); `oracle` checks the
// goal and gives the expert plan for the failure categories. Throws hlsm::Error without an
// oracle (nullptr). `trace` may be null.
EpisodeResult run_episode(Env& env, const EpisodeOracle* oracle, HierarchicalAgent& agent,
                          const Trajectory& trajectory, int repeat_idx, std::uint64_t seed,
                          const EpisodeLimits& limits, EpisodeTrace* trace,
                          const HighLevelFactory& make_high_level = {});

}  // namespace hlsm
