// `hlsm eval` end to end: modes that do not exist yet, a missing subgoal model, bad ablations
// and bad shards are clear errors (on
// the real data: eval_cli_integration_test.cpp).

#include <string>

#include <gtest/gtest.h>

#include "cli_support.h"

namespace hlsm {
namespace {

TEST(EvalCli, LearnedPerceptionIsNotThereYet) {
  const RunResult r = run_hlsm("eval --perception learned --data /nonexistent");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "perception 'learned'")) << r.output;
  EXPECT_TRUE(contains(r.output, "--perception oracle")) << r.output;
}

TEST(EvalCli, AMissingSubgoalModelIsAClearError) {
  const RunResult r =
      run_hlsm("eval --subgoals learned --subgoal-model /nonexistent/model --data /nonexistent");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "/nonexistent/model/config.json")) << r.output;
  EXPECT_TRUE(contains(r.output, "missing")) << r.output;
}

TEST(EvalCli, BadAblationsAreClearErrors) {
  RunResult r = run_hlsm("eval --ablate colour --data /nonexistent");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "--ablate 'colour'")) << r.output;
  r = run_hlsm("eval --subgoals oracle --ablate history --data /nonexistent");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "--subgoals learned")) << r.output;
}

TEST(EvalCli, BadShardIsAClearError) {
  const RunResult r = run_hlsm("eval --shard 2/2 --data /nonexistent");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "--shard '2/2'")) << r.output;
}

}  // namespace
}  // namespace hlsm
