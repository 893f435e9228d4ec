// The episode runner behind the Env / EpisodeOracle seam, with no simulator: a fake
// environment and a fake oracle. Episodes start by their key, end at Stop or at the failure
// limit, are scored by the oracle, and oracle subgoals without an oracle are refused.

#include "hlsm/eval/episode_runner.h"

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/error.h"
#include "hlsm/core/ontology.h"
#include "hlsm/lowlevel/interaction_pose.h"

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;

// Every step succeeds, or every step fails; records the episode keys and the actions.
class FakeEnv : public Env {
 public:
  explicit FakeEnv(bool steps_succeed) : steps_succeed_(steps_succeed) {}

  Observation reset(const std::string& episode_key) override {
    keys.push_back(episode_key);
    return Observation{};
  }
  Observation step(const Action& action) override {
    actions.push_back(action.type);
    Observation o;
    o.last_action_success = steps_succeed_;
    if (!steps_succeed_) {
      o.error = "fake failure";
    }
    return o;
  }

  std::vector<std::string> keys;
  std::vector<ActionType> actions;

 private:
  bool steps_succeed_;
};

// Fixed expert targets and goal progress; counts the goal checks.
class FakeOracle : public EpisodeOracle {
 public:
  ThorPose start_pose() const override { return ThorPose{1.0, 0.9, -2.0, 90}; }
  std::vector<ExpertTarget> expert_targets() const override { return targets; }
  GoalProgress goal_progress() const override {
    ++goal_checks;
    return goal;
  }

  std::vector<ExpertTarget> targets;
  GoalProgress goal;
  mutable int goal_checks = 0;
};

// Every pixel a wall 2 m away, whatever the observation.
class WallPerception : public Perception {
 public:
  Percept perceive(const Observation& /*observation*/, int /*argument_class*/) override {
    return Percept::from_labels(std::vector<float>(kW * kH, 2.0f),
                                std::vector<int>(kW * kH, class_index("Wall")), kW, kH);
  }
  bool needs_ground_truth_depth() const override { return false; }
  bool needs_ground_truth_segmentation() const override { return false; }
};

Trajectory two_annotation_trajectory() {
  Trajectory t;
  t.split_key = "pick_and_place_simple-Apple-None-Fridge-1/trial_T0";
  t.task_type = TaskType::kPickAndPlaceSimple;
  t.scene.floor_plan = "FloorPlan1";
  t.low_actions.resize(12);
  t.annotations.resize(2);
  t.annotations[1].task_desc = "Put an apple in the fridge.";
  return t;
}

class EpisodeRunnerTest : public ::testing::Test {
 protected:
  EpisodeResult run(Env& env, const EpisodeOracle* oracle) {
    HierarchicalAgent agent(&perception_, &poses_);
    return run_episode(env, oracle, agent, trajectory_, 1, 7, EpisodeLimits{}, nullptr);
  }

  WallPerception perception_;
  InteractionPoseSampler poses_;
  Trajectory trajectory_ = two_annotation_trajectory();
};

TEST_F(EpisodeRunnerTest, AnEmptyExpertPlanStopsAfterInitAndTheOracleScores) {
  FakeEnv env(true);
  FakeOracle oracle;
  oracle.goal = GoalProgress{2, 2};
  const EpisodeResult r = run(env, &oracle);
  EXPECT_EQ(env.keys, std::vector<std::string>{trajectory_.split_key + "/1"});
  EXPECT_EQ(env.actions, std::vector<ActionType>(4, ActionType::kRotateLeft));  // Init
  EXPECT_EQ(r.end, EpisodeEnd::kStop);
  EXPECT_EQ(r.record.steps, 4);
  EXPECT_EQ(oracle.goal_checks, 1);
  EXPECT_TRUE(r.record.success);
  EXPECT_EQ(r.record.goal_conditions_met, 2);
  EXPECT_EQ(r.record.goal_conditions_total, 2);
  EXPECT_EQ(r.category, FailureCategory::kNone);
  EXPECT_EQ(r.record.trajectory, trajectory_.split_key);
  EXPECT_EQ(r.record.repeat_idx, 1);
  EXPECT_EQ(r.record.expert_length, 12);
  EXPECT_EQ(r.instruction, "Put an apple in the fridge.");
  EXPECT_EQ(r.floor_plan, "FloorPlan1");
}

TEST_F(EpisodeRunnerTest, EveryStepFailingEndsAtTheFailureLimit) {
  FakeEnv env(false);
  FakeOracle oracle;
  ExpertTarget apple;
  apple.action = ActionType::kPickupObject;
  apple.object_type = "Apple";
  apple.box = OrientedBox::axis_aligned(Vec3(2.0, 1.0, -2.0), Vec3(0.05, 0.05, 0.05));
  oracle.targets = {apple};
  oracle.goal = GoalProgress{0, 2};
  const EpisodeResult r = run(env, &oracle);
  EXPECT_EQ(r.end, EpisodeEnd::kFailureLimit);
  EXPECT_EQ(r.failed_actions, 10);
  EXPECT_EQ(env.actions.size(), 10u);
  EXPECT_EQ(r.record.steps, 9);  // the 10th failed action is not counted as a step
  EXPECT_EQ(oracle.goal_checks, 1);
  EXPECT_FALSE(r.record.success);
  EXPECT_EQ(r.record.goal_conditions_met, 0);
  EXPECT_EQ(r.record.goal_conditions_total, 2);
  EXPECT_NE(r.category, FailureCategory::kNone);
  EXPECT_NE(r.failure_detail.find("fake failure"), std::string::npos) << r.failure_detail;
}

TEST_F(EpisodeRunnerTest, OracleSubgoalsWithoutAnOracleAreRefused) {
  FakeEnv env(true);
  try {
    run(env, nullptr);
    FAIL() << "expected hlsm::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("episode oracle"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(env.keys.empty());  // refused before the episode starts
}

// A high level that stops at once, remembering the instruction it was made with.
class StopHighLevel : public HighLevelController {
 public:
  Subgoal next(const HighLevelInput& /*input*/, Rng& /*rng*/) override { return Subgoal{}; }
  std::vector<float> argument_mask(const Subgoal& /*s*/, const VoxelMap& /*m*/) const override {
    return {};
  }
  void finished(const Subgoal& /*s*/, bool /*passed*/) override {}
};

TEST_F(EpisodeRunnerTest, TheFactorysHighLevelGetsTheInstructionAndAnEarlyStopIsItsFault) {
  FakeEnv env(true);
  FakeOracle oracle;
  ExpertTarget apple;
  apple.action = ActionType::kPickupObject;
  apple.object_type = "Apple";
  oracle.targets = {apple};
  oracle.goal = GoalProgress{0, 2};
  std::string instruction;
  const HighLevelFactory factory = [&](const std::string& text, const EpisodeOracle&) {
    instruction = text;
    return std::make_unique<StopHighLevel>();
  };
  HierarchicalAgent agent(&perception_, &poses_);
  const EpisodeResult r =
      run_episode(env, &oracle, agent, trajectory_, 1, 7, EpisodeLimits{}, nullptr, factory);
  EXPECT_EQ(instruction, "Put an apple in the fridge.");
  EXPECT_EQ(r.end, EpisodeEnd::kStop);
  EXPECT_EQ(r.category, FailureCategory::kStoppedEarly);
}

TEST(HighLevelCategory, TheFirstDifferenceFromTheExpertPlanDecides) {
  const int apple = class_index("Apple");
  const int fridge = class_index("Fridge");
  const int mug = class_index("Mug");
  const std::vector<std::pair<SubgoalType, int>> expert = {
      {SubgoalType::kPickup, apple}, {SubgoalType::kOpen, fridge}, {SubgoalType::kPut, fridge}};
  EXPECT_EQ(high_level_category({{SubgoalType::kPickup, mug}}, expert, true),
            FailureCategory::kWrongArgument);
  EXPECT_EQ(high_level_category({{SubgoalType::kPickup, apple}, {SubgoalType::kPut, fridge}},
                                expert, false),
            FailureCategory::kWrongSubgoalType);
  EXPECT_EQ(high_level_category({{SubgoalType::kPickup, apple}}, expert, true),
            FailureCategory::kStoppedEarly);
  // Following the expert so far without stopping: the low level's failure, not the high's.
  EXPECT_EQ(high_level_category({{SubgoalType::kPickup, apple}}, expert, false), std::nullopt);
  EXPECT_EQ(high_level_category(expert, expert, true), std::nullopt);
}

}  // namespace
}  // namespace hlsm
