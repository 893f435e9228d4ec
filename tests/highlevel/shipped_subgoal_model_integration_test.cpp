// The shipped subgoal model (models/subgoals) loads and reproduces its manifest's
// teacher-forced figures on the manifest's small fixed subset (the first trajectories of a
// valid split, every annotation). Skips, saying so, without the shared data or EGL.

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "hlsm/alfred/dataset.h"
#include "hlsm/core/paths.h"
#include "hlsm/learning/subgoal_dataset.h"
#include "hlsm/nn/subgoal_model_file.h"
#include "hlsm/training/subgoal_evaluation.h"

#include "simulator_support.h"
#include "test_support.h"

namespace hlsm {
namespace {

// Teacher-forced figures are sums of argmax decisions: on another CPU's kernels a near tie
// may flip one, so each figure may differ by this much (one decision in ~100).
constexpr double kTolerance = 0.011;

TEST(ShippedSubgoalModel, ReproducesTheManifestsFiguresOnItsSubset) {
  const auto sim = testing::TestSimulator::open();
  if (const std::string why = sim->skip_reason(); !why.empty()) {
    GTEST_SKIP() << why;
  }
  torch::set_num_threads(1);
  const auto dir = models_directory() / "subgoals";
  const nlohmann::json manifest = nlohmann::json::parse(read_file(dir / "manifest.json"));
  const nlohmann::json& subset = manifest.at("test_subset");
  const std::string split = subset.at("split");
  const std::size_t limit = subset.at("trajectories");
  SubgoalModelBundle bundle = load_subgoal_model(dir);

  const AlfredData data = AlfredData::open(*sim->shared / "alfred");
  const SubgoalDataset dataset =
      build_subgoal_dataset(*sim->library, data, split, limit, sim->renderer.get(), "test");
  const SubgoalMetrics m = evaluate_subgoal_model(
      bundle, make_subgoal_rollouts(dataset.examples, split_goals(data, split)));
  EXPECT_EQ(m.episodes, subset.at("episodes").get<std::size_t>());
  EXPECT_EQ(m.subgoals, subset.at("subgoals").get<std::size_t>());
  EXPECT_NEAR(m.joint_accuracy, subset.at("joint_accuracy").get<double>(), kTolerance);
  EXPECT_NEAR(m.type_accuracy, subset.at("type_accuracy").get<double>(), kTolerance);
  EXPECT_NEAR(m.arg_accuracy, subset.at("arg_accuracy").get<double>(), kTolerance);
}

}  // namespace
}  // namespace hlsm
