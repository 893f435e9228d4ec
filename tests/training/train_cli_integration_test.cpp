// `hlsm train language --steps 3` on the shared data writes every file of a BERT directory;
// `hlsm train subgoals` from it, on two train trajectories, writes a loadable model directory
// that `hlsm subgoals eval` measures, and resumes from its checkpoint.

#include <filesystem>

#include <gtest/gtest.h>

#include "app/cli_support.h"
#include "test_support.h"

namespace hlsm {
namespace {

TEST(TrainLanguageCli, ThreeStepsWriteTheDirectory) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  const testing::TempDir dir;
  const RunResult r = run_hlsm("train language --steps 3 --batch 4 --data " + shared.string() +
                               " --out " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"vocab.txt", "config.json", "model.safetensors",
                           "checkpoint.safetensors", "loss.csv", "loss.png"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.path() / name)) << name << "\n" << r.output;
  }
  EXPECT_TRUE(contains(r.output, "step 3: loss")) << r.output;
}

TEST(TrainSubgoalsCli, TwoStepsWriteAModelThatEvalMeasures) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  const testing::TempDir dir;
  const testing::SceneCache scenes;
  const std::string data = " --data " + shared.string() + " --cache " + scenes.path().string();
  const auto language = dir.path() / "language";
  RunResult r =
      run_hlsm("train language --steps 1 --batch 2" + data + " --out " + language.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto model = dir.path() / "subgoals";
  const std::string train = "train subgoals --limit 2 --threads 1 --language-model " +
                            language.string() + data + " --out " + model.string();
  r = run_hlsm(train + " --steps 2");
  if (r.exit_code != 0 && contains(r.output, "EGL")) {
    GTEST_SKIP() << "no EGL/OpenGL here: " << r.output;
  }
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"vocab.txt", "config.json", "model.safetensors",
                           "checkpoint.safetensors", "loss.csv", "loss.png"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(model / name)) << name << "\n" << r.output;
  }
  r = run_hlsm(train + " --steps 3 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "at step 2")) << r.output;
  EXPECT_TRUE(contains(r.output, "step 3: loss")) << r.output;
  const auto json = dir.path() / "measures.json";
  r = run_hlsm("subgoals eval --split valid_seen --limit 1 --subgoal-model " + model.string() +
               data + " --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "joint")) << r.output;
  EXPECT_TRUE(std::filesystem::is_regular_file(json));
}

}  // namespace
}  // namespace hlsm
