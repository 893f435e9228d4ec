// `hlsm train language --steps 3` on the shared data writes every file of a BERT directory.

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

}  // namespace
}  // namespace hlsm
