// The agent in the simulator on real episodes, with oracle perception and oracle
// subgoals: episodes end by ALFRED's rules, the same seed gives the same episode, and most
// of a small sample succeed. Skips, saying so, without the shared data or EGL.

#include <gtest/gtest.h>

#include "hlsm/agent/hierarchical_agent.h"
#include "hlsm/alfred/dataset.h"
#include "hlsm/core/error.h"
#include "hlsm/eval/episode_runner.h"
#include "hlsm/lowlevel/interaction_pose.h"
#include "hlsm/perception/perception.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/render/renderer.h"
#include "hlsm/sim/sim_env.h"

#include "simulator_support.h"
#include "test_support.h"

namespace hlsm {
namespace {

class EvalIntegration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim_ = testing::TestSimulator::open().release();
    if (sim_->library != nullptr) {
      const AlfredData data = AlfredData::open(*sim_->shared / "alfred");
      trajectories_ = new std::vector<Trajectory>(data.load_split("valid_unseen"));
    }
  }
  static void TearDownTestSuite() {
    delete trajectories_;
    delete sim_;
  }
  void SetUp() override {
    if (const std::string why = sim_->skip_reason(); !why.empty()) {
      GTEST_SKIP() << why;
    }
  }

  static EpisodeResult run(std::size_t index, std::uint64_t seed) {
    auto perception = make_perception("oracle");
    SimEnvOptions options{true, true};
    SimEnv env(*sim_->library, sim_->renderer.get(), options);
    InteractionPoseSampler poses;
    HierarchicalAgent agent(perception.get(), &poses);
    const Trajectory& t = (*trajectories_)[index];
    env.add_trajectory(t);
    return run_episode(env, &env, agent, t, 0, seed, EpisodeLimits{}, nullptr);
  }

  static inline testing::TestSimulator* sim_ = nullptr;
  static inline std::vector<Trajectory>* trajectories_ = nullptr;
};

TEST_F(EvalIntegration, SameSeedSameEpisode) {
  const EpisodeResult a = run(3, 7);
  const EpisodeResult b = run(3, 7);
  EXPECT_EQ(a.record.steps, b.record.steps);
  EXPECT_EQ(a.record.success, b.record.success);
  EXPECT_EQ(a.record.goal_conditions_met, b.record.goal_conditions_met);
  EXPECT_EQ(a.failed_actions, b.failed_actions);
  EXPECT_EQ(a.subgoals_done, b.subgoals_done);
  EXPECT_EQ(a.failure_detail, b.failure_detail);
}

TEST_F(EvalIntegration, EpisodesFollowAlfredsLimitsAndMostSucceed) {
  int successes = 0;
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const EpisodeResult r = run(static_cast<std::size_t>(i) * 30, 1);
    SCOPED_TRACE(r.record.trajectory + ": " + r.failure_detail);
    EXPECT_LE(r.record.steps, 1000);
    EXPECT_LE(r.failed_actions, 10);
    EXPECT_EQ(r.record.expert_length, (*trajectories_)[i * 30].expert_length());
    EXPECT_GT(r.record.goal_conditions_total, 0);
    if (r.record.success) {
      ++successes;
      EXPECT_EQ(r.category, FailureCategory::kNone);
      EXPECT_EQ(r.end, EpisodeEnd::kStop);
      EXPECT_EQ(r.record.goal_conditions_met, r.record.goal_conditions_total);
    } else {
      EXPECT_NE(r.category, FailureCategory::kNone);
      EXPECT_FALSE(r.failure_detail.empty());
    }
    if (r.end == EpisodeEnd::kFailureLimit) {
      EXPECT_EQ(r.failed_actions, 10);
    }
    if (r.end == EpisodeEnd::kHorizon) {
      EXPECT_EQ(r.record.steps, 1000);
    }
  }
  // Oracle perception and subgoals: the low level alone should solve most episodes.
  EXPECT_GE(successes, n / 2);
}

// The simulator as the evaluation's oracle: episodes by key, the start pose kept while the
// agent moves, one expert target per expert interaction, the goal unmet at the start.
TEST_F(EvalIntegration, TheSimulatorIsTheEpisodesOracle) {
  SimEnv env(*sim_->library, sim_->renderer.get());
  EXPECT_THROW(env.start_pose(), Error);
  EXPECT_THROW(env.goal_progress(), Error);
  const Trajectory& t = (*trajectories_)[3];
  env.add_trajectory(t);
  EXPECT_THROW(env.reset(episode_key(t, static_cast<int>(t.annotations.size()))), Error);
  env.reset(episode_key(t, 0));
  const ThorPose start = env.start_pose();
  EXPECT_EQ(start.x, env.world().agent().x);
  EXPECT_EQ(start.z, env.world().agent().z);
  EXPECT_EQ(start.rotation, env.world().agent().rotation);
  EXPECT_TRUE(env.step(Action::navigation(ActionType::kRotateLeft)).last_action_success);
  EXPECT_EQ(env.start_pose().rotation, start.rotation);
  EXPECT_NE(env.world().agent().rotation, start.rotation);

  std::size_t interactions = 0;
  for (const LowAction& a : t.low_actions) {
    interactions += a.is_interaction() ? 1 : 0;
  }
  EXPECT_EQ(env.expert_targets().size(), interactions);
  const GoalProgress goal = env.goal_progress();
  EXPECT_GT(goal.total, 0);
  EXPECT_FALSE(goal.satisfied());
}

TEST(Categorize, FollowsHowTheEpisodeEnded) {
  EXPECT_EQ(categorize(true, EpisodeEnd::kStop, false, false, SkillFailure::kNone, 0, 0),
            FailureCategory::kNone);
  EXPECT_EQ(categorize(false, EpisodeEnd::kStop, false, false, SkillFailure::kInteraction, 0, 1),
            FailureCategory::kWrongObject);
  EXPECT_EQ(categorize(false, EpisodeEnd::kHorizon, false, true, SkillFailure::kNone, 3, 0),
            FailureCategory::kTargetNeverFound);
  EXPECT_EQ(categorize(false, EpisodeEnd::kFailureLimit, false, false, SkillFailure::kNone, 7, 3),
            FailureCategory::kNavigationBlocked);
  EXPECT_EQ(categorize(false, EpisodeEnd::kFailureLimit, false, false, SkillFailure::kNone, 2, 8),
            FailureCategory::kInteractionFailed);
  EXPECT_EQ(categorize(false, EpisodeEnd::kHorizon, false, false, SkillFailure::kNavigation, 0, 0),
            FailureCategory::kNavigationBlocked);
  EXPECT_EQ(categorize(false, EpisodeEnd::kHorizon, false, false, SkillFailure::kNone, 0, 0),
            FailureCategory::kHorizon);
  EXPECT_EQ(categorize(false, EpisodeEnd::kStop, true, false, SkillFailure::kTargetNotFound, 0, 0),
            FailureCategory::kTargetNeverFound);
}

}  // namespace
}  // namespace hlsm
