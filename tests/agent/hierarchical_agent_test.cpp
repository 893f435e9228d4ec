// HLSM's top-level loop (docs/agent.md) with a fake perception and a scripted high
// level: Init, subgoals asked for when a skill finishes (within the same step), failures
// reported and re-planned, giving up, reset and determinism.

#include "hlsm/agent/hierarchical_agent.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/ontology.h"

#include "percept_fixtures.h"

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;

// Returns the same percept whatever it is shown.
class FixedPerception : public Perception {
 public:
  explicit FixedPerception(Percept percept) : percept_(std::move(percept)) {}
  Percept perceive(const Observation& /*observation*/, int argument_class) override {
    arguments.push_back(argument_class);
    return percept_;
  }
  bool needs_ground_truth_depth() const override { return false; }
  bool needs_ground_truth_segmentation() const override { return false; }

  std::vector<int> arguments;  // the argument class of every call

 private:
  Percept percept_;
};

// Subgoals from a script, in order, the last one repeated; records what it is told.
class ScriptedHighLevel : public HighLevelController {
 public:
  explicit ScriptedHighLevel(std::vector<Subgoal> script) : script_(std::move(script)) {}

  Subgoal next(const HighLevelInput& input, Rng& /*rng*/) override {
    EXPECT_NE(input.map, nullptr);
    EXPECT_NE(input.inventory, nullptr);
    EXPECT_NE(input.history, nullptr);
    const std::size_t i = std::min(static_cast<std::size_t>(next_calls), script_.size() - 1);
    ++next_calls;
    return script_[i];
  }
  std::vector<float> argument_mask(const Subgoal& /*subgoal*/,
                                   const VoxelMap& /*map*/) const override {
    return mask;
  }
  void finished(const Subgoal& subgoal, bool passed) override {
    finished_calls.emplace_back(subgoal.type, passed);
  }

  std::vector<float> mask;  // what argument_mask returns
  int next_calls = 0;
  std::vector<std::pair<SubgoalType, bool>> finished_calls;

 private:
  std::vector<Subgoal> script_;
};

// A pose model with a pose at the agent's cell (facing +x, nominal pitch), or none.
class AgentCellPoseModel : public InteractionPoseModel {
 public:
  explicit AgentCellPoseModel(bool has_pose) : has_pose_(has_pose) {}
  std::optional<InteractionPose> sample(const InteractionPoseQuery& query,
                                        Rng& /*rng*/) const override {
    if (!has_pose_) {
      return std::nullopt;
    }
    InteractionPose pose;
    pose.cell = query.agent;
    pose.yaw_quarters = 0;
    pose.pitch_degrees = 30;
    return pose;
  }

 private:
  bool has_pose_;
};

// The floor seen from the start's camera (1.576 m up, pitched 30 degrees down), up to 5 m,
// labelled `floor_cls`: the same from every heading and cell, so a fixed percept stays
// plausible while the agent turns and walks.
Percept floor_percept(int floor_cls) {
  return testing::floor_percept(floor_cls, 5.0);
}

// Every pixel 2 m away, of class `cls`.
Percept flat_percept(int cls) {
  return Percept::from_labels(std::vector<float>(kW * kH, 2.0f), std::vector<int>(kW * kH, cls), kW,
                              kH);
}

Subgoal subgoal(SubgoalType type, int cls = -1, std::vector<float> mask = {}) {
  Subgoal s;
  s.type = type;
  s.argument_class = cls;
  s.argument_mask = std::move(mask);
  return s;
}

// The voxel on the start camera's axis (pitch 30) 2 m ahead: in view of the start.
std::vector<float> mask_ahead() {
  CameraPose cam;
  cam.pitch = M_PI / 6.0;
  int x = 0;
  int y = 0;
  int z = 0;
  EXPECT_TRUE(VoxelMap::voxel_of(cam.to_map(Vec3(0.0, 0.0, 2.0)), &x, &y, &z));
  std::vector<float> mask(kNumVoxels, 0.0f);
  mask[VoxelMap::index(x, y, z)] = 1.0f;
  return mask;
}

int observed_voxels(const VoxelMap& map) {
  int n = 0;
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      for (int z = 0; z < kMapZ; ++z) {
        n += map.observed(x, y, z) ? 1 : 0;
      }
    }
  }
  return n;
}

// Observation after an action, reporting its outcome.
Observation outcome(bool success) {
  Observation o;
  o.last_action_success = success;
  if (!success) {
    o.error = "failed";
  }
  return o;
}

// The Init skill: four left turns, each succeeding.
void turn_around(HierarchicalAgent* agent) {
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(agent->act(outcome(true)).type, ActionType::kRotateLeft) << i;
  }
}

TEST(HierarchicalAgent, InitTurnsAroundThenAStopSubgoalStops) {
  FixedPerception perception(flat_percept(class_index("Wall")));
  AgentCellPoseModel poses(true);
  HierarchicalAgent agent(&perception, &poses);
  ScriptedHighLevel high({subgoal(SubgoalType::kStop)});
  agent.reset(&high, 1);
  EXPECT_EQ(agent.activity(), "Init");
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(agent.act(outcome(true)).type, ActionType::kRotateLeft) << i;
    EXPECT_EQ(high.next_calls, 0) << i;  // not asked during Init
  }
  EXPECT_EQ(agent.act(outcome(true)).type, ActionType::kStop);
  EXPECT_EQ(high.next_calls, 1);
  EXPECT_TRUE(high.finished_calls.empty());  // Stop is not reported
  EXPECT_FALSE(agent.gave_up());
  EXPECT_EQ(agent.log(), std::vector<std::string>{"Stop"});
  EXPECT_EQ(agent.path().size(), 5u);
  EXPECT_EQ(agent.pose().yaw_quarters(), 0);  // a full circle
  EXPECT_EQ(perception.arguments, std::vector<int>(5, -1));
}

TEST(HierarchicalAgent, APassedSubgoalIsReportedAndTheNextOneAskedForInTheSameStep) {
  const int apple = class_index("Apple");
  FixedPerception perception(flat_percept(apple));
  AgentCellPoseModel poses(true);
  HierarchicalAgent agent(&perception, &poses);
  ScriptedHighLevel high(
      {subgoal(SubgoalType::kPickup, apple, mask_ahead()), subgoal(SubgoalType::kStop)});
  high.mask = mask_ahead();
  agent.reset(&high, 1);
  ASSERT_NO_FATAL_FAILURE(turn_around(&agent));
  // The pose is where the agent stands, as it stands: the interaction goes out at once.
  const Action pickup = agent.act(outcome(true));
  ASSERT_EQ(pickup.type, ActionType::kPickupObject);
  ASSERT_TRUE(pickup.mask.has_value());
  EXPECT_GT(std::count(pickup.mask->pixels.begin(), pickup.mask->pixels.end(), 1), 0);
  EXPECT_EQ(agent.activity().rfind("Interact Apple", 0), 0u) << agent.activity();
  // It succeeds: Pickup passes (already at pitch 30) and Stop follows within the step.
  EXPECT_EQ(agent.act(outcome(true)).type, ActionType::kStop);
  EXPECT_EQ(high.finished_calls,
            (std::vector<std::pair<SubgoalType, bool>>{{SubgoalType::kPickup, true}}));
  EXPECT_EQ(high.next_calls, 2);
  EXPECT_EQ(agent.subgoals_done(), 1);
  EXPECT_EQ(agent.subgoals_failed(), 0);
  EXPECT_EQ(agent.log(), (std::vector<std::string>{"Pickup Apple: passed", "Stop"}));
  // The current argument got the perception's depth slack while the subgoal ran.
  EXPECT_EQ(perception.arguments, (std::vector<int>{-1, -1, -1, -1, -1, apple}));
}

TEST(HierarchicalAgent, AFailedInteractionIsReportedAndTheHighLevelAskedAgain) {
  const int apple = class_index("Apple");
  FixedPerception perception(flat_percept(apple));
  AgentCellPoseModel poses(true);
  HierarchicalAgent agent(&perception, &poses);
  ScriptedHighLevel high(
      {subgoal(SubgoalType::kPickup, apple, mask_ahead()), subgoal(SubgoalType::kStop)});
  high.mask = mask_ahead();
  agent.reset(&high, 1);
  ASSERT_NO_FATAL_FAILURE(turn_around(&agent));
  ASSERT_EQ(agent.act(outcome(true)).type, ActionType::kPickupObject);
  EXPECT_EQ(agent.act(outcome(false)).type, ActionType::kStop);
  EXPECT_EQ(high.finished_calls,
            (std::vector<std::pair<SubgoalType, bool>>{{SubgoalType::kPickup, false}}));
  EXPECT_EQ(high.next_calls, 2);
  EXPECT_EQ(agent.subgoals_failed(), 1);
  EXPECT_EQ(agent.last_failure(), SkillFailure::kInteraction);
  // The environment's reason is passed on.
  const std::string& detail = agent.last_failure_detail();
  EXPECT_EQ(detail.rfind("Pickup Apple: ", 0), 0u) << detail;
  EXPECT_NE(detail.find("failed"), std::string::npos) << detail;
  EXPECT_FALSE(agent.gave_up());
}

TEST(HierarchicalAgent, ASubgoalThatFailsWithoutActingIsReportedAndReplannedInTheSameStep) {
  const int apple = class_index("Apple");
  FixedPerception perception(flat_percept(apple));
  AgentCellPoseModel no_poses(false);  // GoFor finds nowhere to stand
  HierarchicalAgent agent(&perception, &no_poses);
  ScriptedHighLevel high({subgoal(SubgoalType::kPickup, apple, mask_ahead()),
                          subgoal(SubgoalType::kOpen, class_index("Fridge"), mask_ahead()),
                          subgoal(SubgoalType::kStop)});
  agent.reset(&high, 1);
  ASSERT_NO_FATAL_FAILURE(turn_around(&agent));
  EXPECT_EQ(agent.act(outcome(true)).type, ActionType::kStop);
  EXPECT_EQ(high.finished_calls, (std::vector<std::pair<SubgoalType, bool>>{
                                     {SubgoalType::kPickup, false}, {SubgoalType::kOpen, false}}));
  EXPECT_EQ(high.next_calls, 3);
  EXPECT_EQ(agent.subgoals_failed(), 2);
  EXPECT_EQ(agent.last_failure(), SkillFailure::kNavigation);
  EXPECT_EQ(agent.last_failure_detail(), "Open Fridge: no interaction pose in reach");
  EXPECT_FALSE(agent.gave_up());
  EXPECT_EQ(agent.log(), (std::vector<std::string>{
                             "Pickup Apple: failed, no interaction pose in reach",
                             "Open Fridge: failed, no interaction pose in reach", "Stop"}));
}

TEST(HierarchicalAgent, GivesUpWhenEverySubgoalFailsWithoutActing) {
  const int apple = class_index("Apple");
  FixedPerception perception(flat_percept(apple));
  AgentCellPoseModel no_poses(false);
  HierarchicalAgent agent(&perception, &no_poses);
  ScriptedHighLevel high({subgoal(SubgoalType::kPickup, apple, mask_ahead())});
  agent.reset(&high, 1);
  ASSERT_NO_FATAL_FAILURE(turn_around(&agent));
  EXPECT_EQ(agent.act(outcome(true)).type, ActionType::kStop);
  EXPECT_TRUE(agent.gave_up());
  EXPECT_EQ(high.next_calls, HierarchicalAgent::kMaxSubgoalsPerStep);
  EXPECT_EQ(high.finished_calls,
            (std::vector<std::pair<SubgoalType, bool>>(HierarchicalAgent::kMaxSubgoalsPerStep,
                                                       {SubgoalType::kPickup, false})));
  EXPECT_EQ(agent.subgoals_failed(), HierarchicalAgent::kMaxSubgoalsPerStep);
}

// Runs `steps` actions of an episode where every action succeeds (or every MoveAhead fails).
std::vector<ActionType> run(HierarchicalAgent& agent, int steps, bool moves_fail = false) {
  std::vector<ActionType> actions;
  for (int i = 0; i < steps; ++i) {
    const bool ok = !(moves_fail && !actions.empty() && actions.back() == ActionType::kMoveAhead);
    const Action a = agent.act(outcome(ok));
    actions.push_back(a.type);
    if (a.type == ActionType::kStop) {
      break;
    }
  }
  return actions;
}

TEST(HierarchicalAgent, ResetClearsTheEpisode) {
  FixedPerception perception(floor_percept(class_index("Floor")));
  AgentCellPoseModel poses(true);
  HierarchicalAgent agent(&perception, &poses);
  ScriptedHighLevel high({subgoal(SubgoalType::kExplore)});
  agent.reset(&high, 3);
  const std::vector<ActionType> first = run(agent, 30);
  ASSERT_EQ(first.size(), 30u);
  EXPECT_EQ(agent.path().size(), 30u);
  EXPECT_GT(observed_voxels(agent.map()), 0);
  EXPECT_TRUE(agent.exploring());

  ScriptedHighLevel again({subgoal(SubgoalType::kStop)});
  agent.reset(&again, 3);
  EXPECT_TRUE(agent.path().empty());
  EXPECT_EQ(observed_voxels(agent.map()), 0);
  EXPECT_EQ(agent.map().value(kStartCell, kStartCell, 0, class_index("Floor")), 0.0f);
  EXPECT_EQ(agent.pose().x_cells(), 0);
  EXPECT_EQ(agent.pose().y_cells(), 0);
  EXPECT_EQ(agent.pose().yaw_quarters(), 0);
  EXPECT_EQ(agent.pose().pitch_degrees(), 30);
  EXPECT_TRUE(agent.log().empty());
  EXPECT_EQ(agent.activity(), "Init");
  EXPECT_FALSE(agent.exploring());
  // The new episode starts over with Init.
  EXPECT_EQ(run(agent, 10),
            (std::vector<ActionType>{ActionType::kRotateLeft, ActionType::kRotateLeft,
                                     ActionType::kRotateLeft, ActionType::kRotateLeft,
                                     ActionType::kStop}));
}

TEST(HierarchicalAgent, TheSameSeedGivesTheSameActions) {
  FixedPerception perception(floor_percept(class_index("Floor")));
  AgentCellPoseModel poses(true);
  auto episode = [&](std::uint64_t seed) {
    HierarchicalAgent agent(&perception, &poses);
    ScriptedHighLevel high({subgoal(SubgoalType::kExplore)});
    agent.reset(&high, seed);
    std::vector<ActionType> actions = run(agent, 60);
    return std::make_pair(actions, agent.path());
  };
  const auto a = episode(11);
  const auto b = episode(11);
  ASSERT_EQ(a.first.size(), 60u);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  // The run explores: Init, the look-around, then walks to sampled goals.
  EXPECT_EQ(std::vector<ActionType>(a.first.begin(), a.first.begin() + 7),
            std::vector<ActionType>(7, ActionType::kRotateLeft));
  EXPECT_GT(std::count(a.first.begin(), a.first.end(), ActionType::kMoveAhead), 5);
  // A reset agent repeats a fresh one: nothing of the previous episode is left to steer it.
  HierarchicalAgent reused(&perception, &poses);
  ScriptedHighLevel other({subgoal(SubgoalType::kExplore)});
  reused.reset(&other, 5);
  const std::vector<ActionType> bumped = run(reused, 45, true);  // bumps into everything
  ASSERT_GT(std::count(bumped.begin(), bumped.end(), ActionType::kMoveAhead), 0);
  ScriptedHighLevel high({subgoal(SubgoalType::kExplore)});
  reused.reset(&high, 11);
  EXPECT_EQ(run(reused, 60), a.first);
  EXPECT_EQ(reused.path(), a.second);
  // The choices are random: some other seed walks elsewhere.
  bool differs = false;
  for (std::uint64_t seed = 12; seed < 17 && !differs; ++seed) {
    differs = episode(seed).second != a.second;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace hlsm
