// `hlsm eval` end to end on the real data (the scenes the scenes.build fixture compiled, or
// a temporary build when run by hand): shards of a run merge into the same results as the
// whole run; the report is written.

#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hlsm/core/paths.h"

#include "cli_support.h"
#include "test_support.h"

namespace hlsm {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) {
  return nlohmann::json::parse(read_file(path));
}

TEST(EvalCli, ShardsMergeIntoTheWholeRun) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  testing::TempDir dir;
  const testing::SceneCache scenes;
  const std::string common =
      "eval --split valid_unseen --subgoals oracle --per-trajectory --limit 4 --seed 3 --data " +
      shared.string() + " --cache " + scenes.path().string();
  const auto whole = dir.path() / "whole.json";
  RunResult r = run_hlsm(common + " --json " + whole.string() + " --report " +
                         (dir.path() / "report").string() + " --pictures 2");
  if (r.exit_code != 0 && contains(r.output, "EGL")) {
    GTEST_SKIP() << "no EGL/OpenGL here: " << r.output;
  }
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "report" / "report.md"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "report" / "index.html"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "report" / "episodes" / "0_map.png"));
  for (int i = 0; i < 2; ++i) {
    r = run_hlsm(common + " --shard " + std::to_string(i) + "/2 --json " +
                 (dir.path() / ("shard" + std::to_string(i) + ".json")).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto merged = dir.path() / "merged.json";
  r = run_hlsm("eval --merge " + (dir.path() / "shard1.json").string() + " " +
               (dir.path() / "shard0.json").string() + " --json " + merged.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const auto a = read_json(whole);
  const auto b = read_json(merged);
  EXPECT_EQ(a.at("episodes"), 4);
  EXPECT_EQ(b.at("episodes"), 4);
  EXPECT_EQ(a.at("sr"), b.at("sr"));
  EXPECT_EQ(a.at("gc"), b.at("gc"));
  EXPECT_EQ(a.at("plw_sr"), b.at("plw_sr"));
  EXPECT_EQ(a.at("steps"), b.at("steps"));
  EXPECT_EQ(b.at("run").at("shard"), "merged");
  // The same episodes with the same outcomes: seeds follow the episode, not the shard.
  std::set<std::string> whole_records;
  std::set<std::string> merged_records;
  for (const auto& e : a.at("episode_records")) {
    whole_records.insert(e.at("trajectory").get<std::string>() + " " + e.at("steps").dump() + " " +
                         e.at("success").dump());
  }
  for (const auto& e : b.at("episode_records")) {
    merged_records.insert(e.at("trajectory").get<std::string>() + " " + e.at("steps").dump() + " " +
                          e.at("success").dump());
  }
  EXPECT_EQ(whole_records, merged_records);

  // Merging one shard twice is refused, naming the file.
  r = run_hlsm("eval --merge " + (dir.path() / "shard0.json").string() + " " +
               (dir.path() / "shard0.json").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "shard0.json")) << r.output;
}

// The default high level is the shipped subgoal model, following the instruction.
TEST(EvalCli, TheShippedSubgoalModelRunsAnEpisode) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  testing::TempDir dir;
  const testing::SceneCache scenes;
  const auto json = dir.path() / "learned.json";
  const RunResult r =
      run_hlsm("eval --split valid_unseen --per-trajectory --limit 1 --data " + shared.string() +
               " --cache " + scenes.path().string() + " --json " + json.string());
  if (r.exit_code != 0 && contains(r.output, "EGL")) {
    GTEST_SKIP() << "no EGL/OpenGL here: " << r.output;
  }
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "learned subgoals")) << r.output;
  EXPECT_EQ(read_json(json).at("run").at("subgoals"), "learned");
}

}  // namespace
}  // namespace hlsm
