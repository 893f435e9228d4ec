#include "hlsm/eval/episode_result.h"

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hlsm/alfred/results_file.h"
#include "hlsm/core/error.h"

#include "episode_fixture.h"
#include "test_support.h"

namespace hlsm {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

EpisodeResult make_episode(const std::string& trajectory, int repeat_idx, TaskType type,
                           bool success, int met, int total, int expert_length, int steps,
                           FailureCategory category) {
  EpisodeResult e = testing::episode_result(trajectory, type, success, met, total, expert_length,
                                            steps, category);
  e.record.repeat_idx = repeat_idx;
  e.floor_plan = "FloorPlan" + std::to_string(10 + repeat_idx);
  e.instruction = "Put the \"mug\" in the sink. \u00e9\n" + trajectory;
  e.failure_detail = success ? "" : "PickupObject Mug: object not visible";
  e.failed_actions = success ? 1 : 10;
  e.subgoals_done = 3 + repeat_idx;
  e.subgoals_failed = success ? 0 : 1;
  // Values that need every digit to read back bit-for-bit.
  e.wall_seconds = 0.1 + 0.2 * (repeat_idx + 1);
  e.agent_seconds = 1.0 / 3.0 + repeat_idx;
  return e;
}

EvalRun sample_run() {
  EvalRun run;
  run.split = "valid_seen";
  run.perception = "learned";
  run.subgoals = "oracle";
  run.seed = 18446744073709551615ULL;  // the largest seed must survive JSON
  run.per_trajectory = true;
  run.shard = "1/3";
  run.wall_seconds = 12.345678901234567;
  run.episodes = {
      make_episode("pick_a/trial_1", 0, TaskType::kPickAndPlaceSimple, true, 2, 2, 10, 20,
                   FailureCategory::kNone),
      make_episode("pick_a/trial_1", 1, TaskType::kPickAndPlaceSimple, false, 1, 4, 30, 15,
                   FailureCategory::kInteractionFailed),
      make_episode("look_b/trial_2", 0, TaskType::kLookAtObjInLight, true, 3, 3, 20, 40,
                   FailureCategory::kNone),
      make_episode("heat_c/trial_3", 2, TaskType::kPickHeatThenPlaceInRecep, false, 0, 5, 50, 1000,
                   FailureCategory::kHorizon),
  };
  run.episodes[3].end = EpisodeEnd::kHorizon;
  return run;
}

void expect_record_eq(const EpisodeRecord& a, const EpisodeRecord& b) {
  EXPECT_EQ(a.trajectory, b.trajectory);
  EXPECT_EQ(a.repeat_idx, b.repeat_idx);
  EXPECT_EQ(a.task_type, b.task_type);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.goal_conditions_met, b.goal_conditions_met);
  EXPECT_EQ(a.goal_conditions_total, b.goal_conditions_total);
  EXPECT_EQ(a.expert_length, b.expert_length);
  EXPECT_EQ(a.steps, b.steps);
}

void expect_run_eq(const EvalRun& a, const EvalRun& b) {
  EXPECT_EQ(a.split, b.split);
  EXPECT_EQ(a.perception, b.perception);
  EXPECT_EQ(a.subgoals, b.subgoals);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.per_trajectory, b.per_trajectory);
  EXPECT_EQ(a.shard, b.shard);
  EXPECT_EQ(a.wall_seconds, b.wall_seconds);
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    SCOPED_TRACE("episode " + std::to_string(i));
    const EpisodeResult& x = a.episodes[i];
    const EpisodeResult& y = b.episodes[i];
    expect_record_eq(x.record, y.record);
    EXPECT_EQ(x.floor_plan, y.floor_plan);
    EXPECT_EQ(x.instruction, y.instruction);
    EXPECT_EQ(x.end, y.end);
    EXPECT_EQ(x.category, y.category);
    EXPECT_EQ(x.failure_detail, y.failure_detail);
    EXPECT_EQ(x.failed_actions, y.failed_actions);
    EXPECT_EQ(x.subgoals_done, y.subgoals_done);
    EXPECT_EQ(x.subgoals_failed, y.subgoals_failed);
    EXPECT_EQ(x.wall_seconds, y.wall_seconds);
    EXPECT_EQ(x.agent_seconds, y.agent_seconds);
  }
}

// Parses `text` and returns the DataError, failing the test if none is thrown.
DataError read_error(const std::string& text, const std::string& name = "run.json") {
  try {
    eval_run_from_json(text, name);
  } catch (const DataError& e) {
    return e;
  }
  ADD_FAILURE() << "no DataError for:\n" << text;
  return DataError("", "", "");
}

// The sample's JSON, edited by `edit`.
std::string edited(const std::function<void(ordered_json&)>& edit) {
  ordered_json j = ordered_json::parse(eval_run_to_json(sample_run()));
  edit(j);
  return j.dump(2);
}

// The message thrown by merging, failing the test if nothing is thrown.
std::string merge_error(const std::vector<EvalRun>& shards, const std::vector<std::string>& names) {
  try {
    merge_eval_runs(shards, names);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "merge did not throw";
  return "";
}

TEST(FailureCategoryTest, NamesRoundTrip) {
  const std::vector<std::pair<FailureCategory, std::string>> expected = {
      {FailureCategory::kNone, "none"},
      {FailureCategory::kTargetNeverFound, "target_never_found"},
      {FailureCategory::kNavigationBlocked, "navigation_blocked"},
      {FailureCategory::kInteractionFailed, "interaction_failed"},
      {FailureCategory::kWrongObject, "wrong_object"},
      {FailureCategory::kHorizon, "horizon"},
      {FailureCategory::kFailureLimit, "failure_limit"},
      {FailureCategory::kWrongSubgoalType, "wrong_subgoal_type"},
      {FailureCategory::kWrongArgument, "wrong_argument"},
      {FailureCategory::kStoppedEarly, "stopped_early"}};
  ASSERT_EQ(static_cast<int>(expected.size()), kNumFailureCategories);
  for (const auto& [category, name] : expected) {
    EXPECT_EQ(failure_category_name(category), name);
    EXPECT_EQ(parse_failure_category(name), category);
  }
  EXPECT_THROW(parse_failure_category("Horizon"), std::invalid_argument);
  EXPECT_THROW(parse_failure_category(""), std::invalid_argument);
}

TEST(EpisodeEndTest, NamesRoundTrip) {
  EXPECT_EQ(episode_end_name(EpisodeEnd::kStop), "stop");
  EXPECT_EQ(episode_end_name(EpisodeEnd::kHorizon), "horizon");
  EXPECT_EQ(episode_end_name(EpisodeEnd::kFailureLimit), "failure_limit");
  for (const EpisodeEnd end :
       {EpisodeEnd::kStop, EpisodeEnd::kHorizon, EpisodeEnd::kFailureLimit}) {
    EXPECT_EQ(parse_episode_end(episode_end_name(end)), end);
  }
  EXPECT_THROW(parse_episode_end("stopped"), std::invalid_argument);
}

TEST(FailureCountsTest, CountsFailedEpisodesOnlyWithEveryCategory) {
  EvalRun run = sample_run();
  // A success that somehow carries a category is not a failure, so it is not counted.
  run.episodes[0].category = FailureCategory::kWrongObject;
  run.episodes.push_back(make_episode("x/t", 0, TaskType::kPickTwoObjAndPlace, false, 0, 1, 5, 9,
                                      FailureCategory::kInteractionFailed));
  run.episodes.push_back(make_episode("y/t", 0, TaskType::kPickTwoObjAndPlace, false, 0, 1, 5, 9,
                                      FailureCategory::kNone));
  const std::map<std::string, int> counts = failure_counts(run);
  EXPECT_EQ(counts.size(), static_cast<std::size_t>(kNumFailureCategories));
  EXPECT_EQ(counts.at("interaction_failed"), 2);
  EXPECT_EQ(counts.at("horizon"), 1);
  EXPECT_EQ(counts.at("none"), 1);
  EXPECT_EQ(counts.at("wrong_object"), 0);
  EXPECT_EQ(counts.at("target_never_found"), 0);
  EXPECT_EQ(counts.at("navigation_blocked"), 0);
  EXPECT_EQ(counts.at("failure_limit"), 0);
}

TEST(EvalRunJsonTest, RoundTripsEveryField) {
  const EvalRun run = sample_run();
  expect_run_eq(eval_run_from_json(eval_run_to_json(run), "run.json"), run);
}

TEST(EvalRunJsonTest, RoundTripsEmptyRunAndMergedLabels) {
  EvalRun run = sample_run();
  run.episodes.clear();
  for (const std::string shard : {"0/1", "merged", "merged 0,2 of 3"}) {
    run.shard = shard;
    expect_run_eq(eval_run_from_json(eval_run_to_json(run), "run.json"), run);
  }
}

TEST(EvalRunJsonTest, RoundTripsThroughFileAtomically) {
  testing::TempDir dir;
  const fs::path path = dir.path() / "out" / "results.json";
  const EvalRun run = sample_run();
  write_eval_run(path, run);
  write_eval_run(path, run);  // replaces in place
  expect_run_eq(read_eval_run(path), run);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(path.parent_path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u) << "a temporary file was left behind";
}

TEST(EvalRunJsonTest, WritesResultsKeysAndExtras) {
  const EvalRun run = sample_run();
  const std::string text = eval_run_to_json(run);
  const ordered_json j = ordered_json::parse(text);

  // Hand-computed: 2 of 4 succeed; GC = (2+1+3+0)/(2+4+3+5) = 6/14.
  EXPECT_EQ(j.at("split"), "valid_seen");
  EXPECT_EQ(j.at("episodes"), 4);
  EXPECT_DOUBLE_EQ(j.at("sr").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j.at("gc").get<double>(), 6.0 / 14.0);
  EXPECT_EQ(j.at("by_task_type").size(), 3u);
  EXPECT_EQ(j.at("by_task_type").at("pick_and_place_simple").at("episodes"), 2);

  const ordered_json& r = j.at("run");
  EXPECT_EQ(r.at("split"), "valid_seen");
  EXPECT_EQ(r.at("perception"), "learned");
  EXPECT_EQ(r.at("subgoals"), "oracle");
  EXPECT_EQ(r.at("seed").get<std::uint64_t>(), run.seed);
  EXPECT_EQ(r.at("per_trajectory"), true);
  EXPECT_EQ(r.at("shard"), "1/3");

  EXPECT_EQ(j.at("steps"), 20 + 15 + 40 + 1000);
  EXPECT_EQ(j.at("failed_actions"), 1 + 10 + 1 + 10);
  EXPECT_EQ(j.at("wall_seconds").get<double>(), run.wall_seconds);
  const double agent = (1.0 / 3.0) + (1.0 / 3.0 + 1) + (1.0 / 3.0) + (1.0 / 3.0 + 2);
  EXPECT_DOUBLE_EQ(j.at("agent_ms_per_step").get<double>(), agent / 1075.0 * 1000.0);
  const ordered_json& cats = j.at("failure_categories");
  EXPECT_EQ(cats.size(), static_cast<std::size_t>(kNumFailureCategories));
  EXPECT_EQ(cats.at("interaction_failed"), 1);
  EXPECT_EQ(cats.at("horizon"), 1);
  EXPECT_EQ(cats.at("none"), 0);

  const ordered_json& e = j.at("episode_records").at(3);
  EXPECT_EQ(e.at("trajectory"), "heat_c/trial_3");
  EXPECT_EQ(e.at("floor_plan"), "FloorPlan12");
  EXPECT_EQ(e.at("end"), "horizon");
  EXPECT_EQ(e.at("category"), "horizon");
  EXPECT_EQ(e.at("failure_detail"), "PickupObject Mug: object not visible");
  EXPECT_EQ(e.at("failed_actions"), 10);
  EXPECT_EQ(e.at("subgoals_done"), 5);
  EXPECT_EQ(e.at("subgoals_failed"), 1);
  EXPECT_TRUE(e.contains("instruction"));
  EXPECT_TRUE(e.contains("wall_seconds"));
  EXPECT_TRUE(e.contains("agent_seconds"));

  // Readers of the plain results file still read it, and see the same metrics.
  const ResultsFile plain = results_from_json(text, "run.json");
  ASSERT_EQ(plain.episodes.size(), 4u);
  EXPECT_DOUBLE_EQ(plain.metrics.overall.sr, 0.5);
}

TEST(EvalRunJsonTest, EmptyRunHasZeroRates) {
  EvalRun run = sample_run();
  run.episodes.clear();
  const ordered_json j = ordered_json::parse(eval_run_to_json(run));
  EXPECT_EQ(j.at("steps"), 0);
  EXPECT_EQ(j.at("agent_ms_per_step").get<double>(), 0.0);
}

TEST(EvalRunJsonTest, EveryMissingFieldIsNamed) {
  const std::vector<std::string> run_keys = {"split", "perception",     "subgoals",
                                             "seed",  "per_trajectory", "shard"};
  const std::vector<std::string> top_keys = {"run",
                                             "steps",
                                             "failed_actions",
                                             "wall_seconds",
                                             "agent_ms_per_step",
                                             "failure_categories",
                                             "sr",
                                             "episode_records"};
  const std::vector<std::string> episode_keys = {
      "floor_plan",     "instruction",    "end",           "category",
      "failure_detail", "failed_actions", "subgoals_done", "subgoals_failed",
      "wall_seconds",   "agent_seconds",  "steps",         "trajectory"};
  for (const std::string& key : run_keys) {
    const DataError e = read_error(edited([&](ordered_json& j) { j["run"].erase(key); }));
    EXPECT_EQ(e.field(), "run." + key);
    EXPECT_EQ(e.file(), "run.json");
    EXPECT_EQ(e.problem(), "missing");
  }
  for (const std::string& key : top_keys) {
    const DataError e = read_error(edited([&](ordered_json& j) { j.erase(key); }));
    EXPECT_EQ(e.field(), key);
    EXPECT_EQ(e.problem(), "missing");
  }
  for (const std::string& key : episode_keys) {
    const DataError e =
        read_error(edited([&](ordered_json& j) { j["episode_records"][2].erase(key); }));
    EXPECT_EQ(e.field(), "episode_records[2]." + key);
    EXPECT_EQ(e.problem(), "missing");
    EXPECT_NE(std::string(e.what()).find("run.json"), std::string::npos) << e.what();
  }
}

TEST(EvalRunJsonTest, BadValuesAreNamed) {
  struct Case {
    std::function<void(ordered_json&)> edit;
    std::string field;
  };
  const std::vector<Case> cases = {
      {[](ordered_json& j) { j["run"]["seed"] = -1; }, "run.seed"},
      {[](ordered_json& j) { j["run"]["seed"] = 1.5; }, "run.seed"},
      {[](ordered_json& j) { j["run"]["perception"] = "perfect"; }, "run.perception"},
      {[](ordered_json& j) { j["run"]["subgoals"] = 1; }, "run.subgoals"},
      {[](ordered_json& j) { j["run"]["per_trajectory"] = "yes"; }, "run.per_trajectory"},
      {[](ordered_json& j) { j["run"]["shard"] = "3/3"; }, "run.shard"},
      {[](ordered_json& j) { j["run"]["shard"] = "merged 2,1 of 3"; }, "run.shard"},
      {[](ordered_json& j) { j["run"]["split"] = "valid_unseen"; }, "run.split"},
      {[](ordered_json& j) { j["run"] = 3; }, "run"},
      {[](ordered_json& j) { j["wall_seconds"] = -0.5; }, "wall_seconds"},
      {[](ordered_json& j) { j["steps"] = "many"; }, "steps"},
      {[](ordered_json& j) { j["failure_categories"]["bad_luck"] = 1; },
       "failure_categories.bad_luck"},
      {[](ordered_json& j) { j["failure_categories"]["horizon"] = -1; },
       "failure_categories.horizon"},
      {[](ordered_json& j) { j["episode_records"][1]["category"] = "unlucky"; },
       "episode_records[1].category"},
      {[](ordered_json& j) { j["episode_records"][1]["end"] = "crash"; }, "episode_records[1].end"},
      {[](ordered_json& j) { j["episode_records"][0]["failed_actions"] = 2.0; },
       "episode_records[0].failed_actions"},
      {[](ordered_json& j) { j["episode_records"][0]["agent_seconds"] = nullptr; },
       "episode_records[0].agent_seconds"},
      {[](ordered_json& j) { j["episode_records"][3]["floor_plan"] = 7; },
       "episode_records[3].floor_plan"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field);
    EXPECT_EQ(read_error(edited(c.edit)).field(), c.field);
  }
}

TEST(EvalRunJsonTest, TruncatedTextNamesFile) {
  const std::string text = eval_run_to_json(sample_run());
  const DataError e = read_error(text.substr(0, text.size() / 2), "shard3.json");
  EXPECT_EQ(e.file(), "shard3.json");
}

TEST(EvalRunJsonTest, IgnoresUnknownKeys) {
  const std::string text = edited([](ordered_json& j) {
    j["future"] = 1;
    j["run"]["host"] = "x";
    j["episode_records"][0]["video"] = "a.mp4";
  });
  expect_run_eq(eval_run_from_json(text, "run.json"), sample_run());
}

// Two shards of one run: 0/2 holds the first two episodes, 1/2 the other three.
std::vector<EvalRun> two_shards() {
  EvalRun a;
  a.split = "valid_unseen";
  a.perception = "oracle";
  a.subgoals = "learned";
  a.seed = 7;
  a.per_trajectory = false;
  EvalRun b = a;
  a.shard = "0/2";
  a.wall_seconds = 100.0;
  a.episodes = {make_episode("a/t", 0, TaskType::kPickAndPlaceSimple, true, 1, 1, 10, 10,
                             FailureCategory::kNone),
                make_episode("b/t", 0, TaskType::kPickAndPlaceSimple, false, 0, 2, 10, 30,
                             FailureCategory::kTargetNeverFound)};
  b.shard = "1/2";
  b.wall_seconds = 50.5;
  b.episodes = {make_episode("c/t", 0, TaskType::kLookAtObjInLight, true, 2, 2, 20, 10,
                             FailureCategory::kNone),
                make_episode("d/t", 1, TaskType::kLookAtObjInLight, true, 1, 1, 8, 16,
                             FailureCategory::kNone),
                make_episode("e/t", 0, TaskType::kPickAndPlaceSimple, false, 1, 3, 12, 12,
                             FailureCategory::kNavigationBlocked)};
  return {a, b};
}

TEST(MergeEvalRunsTest, MergesShardsInShardOrder) {
  const std::vector<EvalRun> shards = two_shards();
  // Given out of order: the merge orders by shard index.
  const EvalRun merged = merge_eval_runs({shards[1], shards[0]}, {"s1.json", "s0.json"});
  EXPECT_EQ(merged.shard, "merged");
  EXPECT_EQ(merged.split, "valid_unseen");
  EXPECT_EQ(merged.perception, "oracle");
  EXPECT_EQ(merged.subgoals, "learned");
  EXPECT_EQ(merged.seed, 7u);
  EXPECT_FALSE(merged.per_trajectory);
  EXPECT_DOUBLE_EQ(merged.wall_seconds, 150.5);
  ASSERT_EQ(merged.episodes.size(), 5u);
  const std::vector<std::string> order = {"a/t", "b/t", "c/t", "d/t", "e/t"};
  for (std::size_t i = 0; i < order.size(); ++i) {
    EXPECT_EQ(merged.episodes[i].record.trajectory, order[i]);
  }

  // The merged file's metrics are those of all episodes at once. By hand: 3 of 5 succeed,
  // GC = (1+0+2+1+1)/(1+2+2+1+3) = 5/9; PLW SR = (1*10 + 0 + 1*20 + 0.5*8 + 0)/60.
  std::vector<EpisodeRecord> all;
  for (const EvalRun& shard : shards) {
    for (const EpisodeResult& e : shard.episodes) {
      all.push_back(e.record);
    }
  }
  const Metrics expected = compute_metrics("valid_unseen", all);
  const ResultsFile file = results_from_json(eval_run_to_json(merged), "merged.json");
  EXPECT_DOUBLE_EQ(file.metrics.overall.sr, 0.6);
  EXPECT_DOUBLE_EQ(file.metrics.overall.gc, 5.0 / 9.0);
  EXPECT_DOUBLE_EQ(file.metrics.overall.plw_sr, 34.0 / 60.0);
  EXPECT_EQ(file.metrics.overall.sr, expected.overall.sr);
  EXPECT_EQ(file.metrics.overall.gc, expected.overall.gc);
  EXPECT_EQ(file.metrics.overall.plw_sr, expected.overall.plw_sr);
  EXPECT_EQ(file.metrics.overall.plw_gc, expected.overall.plw_gc);
  ASSERT_EQ(file.metrics.by_task_type.size(), expected.by_task_type.size());
  for (const auto& [name, summary] : expected.by_task_type) {
    EXPECT_EQ(file.metrics.by_task_type.at(name).sr, summary.sr) << name;
    EXPECT_EQ(file.metrics.by_task_type.at(name).episodes, summary.episodes) << name;
  }
  const std::map<std::string, int> counts = failure_counts(merged);
  EXPECT_EQ(counts.at("target_never_found"), 1);
  EXPECT_EQ(counts.at("navigation_blocked"), 1);
}

TEST(MergeEvalRunsTest, PartialMergeSaysWhichShards) {
  std::vector<EvalRun> shards = two_shards();
  shards[0].shard = "3/4";
  shards[1].shard = "1/4";
  const EvalRun merged = merge_eval_runs(shards, {"s3.json", "s1.json"});
  EXPECT_EQ(merged.shard, "merged 1,3 of 4");
  EXPECT_EQ(merged.episodes.front().record.trajectory, "c/t");
  // And the label is one the reader accepts.
  EXPECT_EQ(eval_run_from_json(eval_run_to_json(merged), "m.json").shard, "merged 1,3 of 4");
}

TEST(MergeEvalRunsTest, SingleShardOfOneIsWhole) {
  std::vector<EvalRun> shards = two_shards();
  shards[0].shard = "0/1";
  EXPECT_EQ(merge_eval_runs({shards[0]}, {"only.json"}).shard, "merged");
}

TEST(MergeEvalRunsTest, MismatchedRunNamesFile) {
  struct Case {
    std::function<void(EvalRun&)> edit;
    std::string field;
  };
  const std::vector<Case> cases = {
      {[](EvalRun& r) { r.split = "valid_seen"; }, "run.split"},
      {[](EvalRun& r) { r.perception = "learned"; }, "run.perception"},
      {[](EvalRun& r) { r.subgoals = "oracle"; }, "run.subgoals"},
      {[](EvalRun& r) { r.seed = 8; }, "run.seed"},
      {[](EvalRun& r) { r.per_trajectory = true; }, "run.per_trajectory"},
      {[](EvalRun& r) { r.shard = "1/3"; }, "run.shard"},
      {[](EvalRun& r) { r.shard = "merged"; }, "run.shard"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field);
    std::vector<EvalRun> shards = two_shards();
    c.edit(shards[1]);
    try {
      merge_eval_runs(shards, {"first.json", "second.json"});
      ADD_FAILURE() << "merge did not throw";
    } catch (const DataError& e) {
      EXPECT_EQ(e.file(), "second.json");
      EXPECT_EQ(e.field(), c.field);
    }
  }
}

TEST(MergeEvalRunsTest, DuplicateShardNamesBothFiles) {
  std::vector<EvalRun> shards = two_shards();
  shards[1].shard = "0/2";
  shards[1].episodes.resize(1);
  shards[1].episodes[0].record.trajectory = "z/t";
  const std::string message = merge_error(shards, {"first.json", "again.json"});
  EXPECT_NE(message.find("again.json"), std::string::npos) << message;
  EXPECT_NE(message.find("first.json"), std::string::npos) << message;
}

TEST(MergeEvalRunsTest, EpisodeInTwoShardsIsRejected) {
  std::vector<EvalRun> shards = two_shards();
  shards[1].episodes.push_back(shards[0].episodes[1]);
  const std::string message = merge_error(shards, {"first.json", "second.json"});
  EXPECT_NE(message.find("second.json"), std::string::npos) << message;
  EXPECT_NE(message.find("b/t"), std::string::npos) << message;
}

TEST(MergeEvalRunsTest, RejectsBadArguments) {
  EXPECT_THROW(merge_eval_runs({}, {}), Error);
  EXPECT_THROW(merge_eval_runs(two_shards(), {"only_one.json"}), Error);
}

}  // namespace
}  // namespace hlsm
