// The subgoal dataset on train's first trajectories: one example per interaction and one
// Stop per successful rollout, argument classes those of the expert plan's targets, masks
// mostly non-empty, and the same bytes from two builds. Skips, saying so, without the
// shared data or EGL.

#include <gtest/gtest.h>

#include "hlsm/alfred/dataset.h"
#include "hlsm/alfred/trajectory_reader.h"
#include "hlsm/core/error.h"
#include "hlsm/learning/subgoal_dataset.h"
#include "hlsm/sim/replay/expert_plan.h"

#include "simulator_support.h"
#include "test_support.h"

namespace hlsm {
namespace {

constexpr std::size_t kTrajectories = 4;

class SubgoalDatasetIntegration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim_ = testing::TestSimulator::open().release();
    if (sim_->library == nullptr) {
      return;
    }
    data_ = new AlfredData(AlfredData::open(*sim_->shared / "alfred"));
    dataset_ = new SubgoalDataset(build_subgoal_dataset(
        *sim_->library, *data_, "train", kTrajectories, sim_->renderer.get(), "test"));
  }
  static void TearDownTestSuite() {
    delete dataset_;
    delete data_;
    delete sim_;
  }
  void SetUp() override {
    if (const std::string why = sim_->skip_reason(); !why.empty()) {
      GTEST_SKIP() << why;
    }
  }

  static inline testing::TestSimulator* sim_ = nullptr;
  static inline AlfredData* data_ = nullptr;
  static inline SubgoalDataset* dataset_ = nullptr;
};

TEST_F(SubgoalDatasetIntegration, OneExamplePerInteractionThenStop) {
  ASSERT_EQ(dataset_->trajectories, kTrajectories);
  ASSERT_EQ(dataset_->skipped, 0u) << "train's first trajectories replay without a failure";
  const std::vector<Trajectory> trajectories = [] {
    std::vector<Trajectory> all;
    const auto tasks = data_->split_file().split("train").trajectories();
    TrajectoryReader reader;
    for (std::size_t i = 0; i < kTrajectories; ++i) {
      all.push_back(reader.read(data_->trajectory_path("train", tasks[i]), tasks[i]));
    }
    return all;
  }();
  std::size_t next = 0;
  std::size_t interactions = 0;
  std::size_t masked = 0;
  for (const Trajectory& t : trajectories) {
    const auto expert = expert_interactions(sim_->library->scene(t.scene.floor_plan), t);
    for (std::size_t k = 0; k <= expert.size(); ++k, ++next) {
      ASSERT_LT(next, dataset_->examples.size());
      const SubgoalExample& e = dataset_->examples[next];
      EXPECT_EQ(e.trajectory, t.split_key);
      EXPECT_EQ(e.subgoal_index, static_cast<int>(k));
      EXPECT_EQ(e.history_types.size(), k);
      EXPECT_FALSE(e.map.voxels.empty());
      if (k == expert.size()) {
        EXPECT_EQ(e.type, SubgoalType::kStop);
        EXPECT_EQ(e.argument_class, -1);
        continue;
      }
      EXPECT_EQ(e.low_action, expert[k].low_action);
      EXPECT_EQ(interaction_action(e.type), expert[k].action);
      EXPECT_EQ(e.argument_class, class_index(expert[k].object_type)) << e.trajectory << " " << k;
      ++interactions;
      masked += e.argument_voxels.empty() ? 0 : 1;
    }
  }
  EXPECT_EQ(next, dataset_->examples.size());
  EXPECT_GE(masked * 10, interactions * 8) << masked << " of " << interactions;
}

TEST_F(SubgoalDatasetIntegration, TwoBuildsAreByteIdentical) {
  const SubgoalDataset again = build_subgoal_dataset(*sim_->library, *data_, "train", kTrajectories,
                                                     sim_->renderer.get(), "test");
  EXPECT_EQ(encode_subgoal_dataset(again), encode_subgoal_dataset(*dataset_));
}

TEST_F(SubgoalDatasetIntegration, OnlySplitsWithExpertPlans) {
  EXPECT_THROW(
      build_subgoal_dataset(*sim_->library, *data_, "tests_seen", 1, sim_->renderer.get(), "test"),
      Error);
  const SubgoalDataset valid =
      build_subgoal_dataset(*sim_->library, *data_, "valid_seen", 1, sim_->renderer.get(), "test");
  EXPECT_FALSE(valid.examples.empty());
}

TEST_F(SubgoalDatasetIntegration, EvaluationSplitsHaveTheirOwnStamp) {
  const std::filesystem::path& shared = *sim_->shared;
  EXPECT_NE(subgoal_dataset_stamp(shared, "valid_unseen"), subgoal_dataset_stamp(shared));
  EXPECT_EQ(subgoal_dataset_stamp(shared, "valid_unseen"),
            subgoal_dataset_stamp(shared) + "-valid_unseen");
}

}  // namespace
}  // namespace hlsm
