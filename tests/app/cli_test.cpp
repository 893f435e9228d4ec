// The `hlsm` program end to end: exit codes and messages on good and bad input.

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "../alfred/fixtures.h"
#include "cli_support.h"

namespace hlsm {
namespace {

TEST(Cli, StatsJsonOnTheFixture) {
  testing::TempDir dir;
  testing::write_alfred_fixture(dir);
  const RunResult r = run_hlsm("data stats --json --data " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const auto& seen = j.at("splits").at("valid_seen");
  EXPECT_EQ(seen.at("trajectories"), 1);
  EXPECT_EQ(seen.at("episodes"), 2);
  EXPECT_EQ(seen.at("floor_plans"), 1);
  EXPECT_EQ(seen.at("goal_conditions"), 8);
  EXPECT_EQ(seen.at("expert_steps"), 8);
  EXPECT_EQ(seen.at("task_types").at("pick_heat_then_place_in_recep"), 2);
  const auto& test = j.at("splits").at("tests_seen");
  EXPECT_EQ(test.at("episodes"), 1);
  EXPECT_TRUE(test.at("goal_conditions").is_null());
  EXPECT_TRUE(test.at("expert_steps").is_null());
}

TEST(Cli, StatsTableSaysTestCountsAreUnknown) {
  testing::TempDir dir;
  testing::write_alfred_fixture(dir);
  const RunResult r = run_hlsm("data stats --data " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown")) << r.output;
  EXPECT_TRUE(contains(r.output, "test splits carry no plan")) << r.output;
}

TEST(Cli, MissingDirectoryIsAClearErrorAndNonZeroExit) {
  const RunResult r = run_hlsm("data stats --data /nonexistent/hlsm_data");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "/nonexistent/hlsm_data")) << r.output;
  EXPECT_TRUE(contains(r.output, "directory not found")) << r.output;
}

TEST(Cli, TruncatedTrajectoryNamesTheFile) {
  testing::TempDir dir;
  testing::write_alfred_fixture(dir);
  const std::string text(testing::kTrajectoryJson);
  const auto path = dir.write(std::string("json_2.1.0/valid_seen/") + testing::kTaskDir + "/" +
                                  testing::kTrial + "/traj_data.json",
                              text.substr(0, 200));
  const RunResult r = run_hlsm("data stats --data " + dir.path().string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, path.string())) << r.output;
  EXPECT_TRUE(contains(r.output, "malformed JSON")) << r.output;
}

TEST(Cli, SplitEntryWithNoFileNamesTheEntry) {
  testing::TempDir dir;
  testing::write_alfred_fixture(dir);
  dir.write("splits/oct21.json",
            R"({"valid_seen": [{"task": "a-B-None-C-7/trial_z", "repeat_idx": 0}]})");
  const RunResult r = run_hlsm("data stats --data " + dir.path().string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "valid_seen[0].task")) << r.output;
  EXPECT_TRUE(contains(r.output, "no trajectory file")) << r.output;
}

TEST(Cli, CheckListsProblemsAndFails) {
  testing::TempDir dir;
  testing::write_alfred_fixture(dir);
  dir.write("layouts/FloorPlan7-layout.npy", "not an npy file");
  const RunResult r = run_hlsm("data check --data " + dir.path().string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "FloorPlan7-layout.npy")) << r.output;
  EXPECT_TRUE(contains(r.output, "1 problem(s) found")) << r.output;
}

TEST(Cli, CheckPassesOnACleanFixture) {
  testing::TempDir dir;
  testing::write_alfred_fixture(dir);
  const RunResult r = run_hlsm("data check --data " + dir.path().string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "no problems found")) << r.output;
}

TEST(Cli, UnknownSubcommandIsRejected) {
  const RunResult r = run_hlsm("data frobnicate");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(r.output.empty());
}

TEST(Cli, HelpListsTheDataCommands) {
  const RunResult r = run_hlsm("data --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "stats")) << r.output;
  EXPECT_TRUE(contains(r.output, "check")) << r.output;
}

}  // namespace
}  // namespace hlsm
