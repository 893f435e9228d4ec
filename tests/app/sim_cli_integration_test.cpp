// `hlsm sim check` end to end on the real data: every test episode, which carries no plan,
// sets up from its scene record alone.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hlsm/core/paths.h"

#include "cli_support.h"
#include "test_support.h"

namespace hlsm {
namespace {

TEST(SimCli, EveryTestEpisodeSetsUpFromItsSceneRecord) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  testing::TempDir dir;
  const testing::SceneCache scenes;
  const auto json = dir.path() / "check.json";
  for (const std::string split : {"tests_seen", "tests_unseen"}) {
    const RunResult r = run_hlsm("sim check --split " + split + " --data " + shared.string() +
                                 " --cache " + scenes.path().string() + " --json " + json.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, split + ":")) << r.output;
    const auto report = nlohmann::json::parse(read_file(json)).at(split);
    EXPECT_GT(report.at("trajectories").get<int>(), 400) << split;
    EXPECT_EQ(report.at("set_up"), report.at("trajectories")) << split;
    EXPECT_FALSE(report.contains("containment_checked")) << split << " has no plans";
  }
}

// With plans, the check measures initial containment against them.
TEST(SimCli, WithPlansTheCheckMeasuresContainment) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  testing::TempDir dir;
  const testing::SceneCache scenes;
  const auto json = dir.path() / "check.json";
  const RunResult r = run_hlsm("sim check --split valid_unseen --data " + shared.string() +
                               " --cache " + scenes.path().string() + " --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(read_file(json)).at("valid_unseen");
  EXPECT_EQ(report.at("set_up"), 255);
  EXPECT_GT(report.at("containment_checked").get<int>(), 250);
  EXPECT_GT(report.at("containment_agreement").get<double>(), 0.9);
}

}  // namespace
}  // namespace hlsm
