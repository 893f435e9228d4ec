#pragma once
// What `hlsm eval` keeps of each episode beyond ALFRED's record: steps, failures, time, and
// an automatic failure category, and the run as a whole (the results file of
// docs/results_format.md plus these keys; readers of the plain results file ignore them).

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hlsm/alfred/metrics.h"

namespace hlsm {

// Why a failed episode failed, decided automatically (FailureCategory::kNone for successes).
enum class FailureCategory {
  kNone,
  kTargetNeverFound,   // exploration ended without the argument class in the map
  kNavigationBlocked,  // no path, or moves kept failing, on the way to the interaction pose
  kInteractionFailed,  // the interaction action failed, or its mask was empty
  kWrongObject,        // the agent stopped with every subgoal done, but the goal is unmet
  kHorizon,            // 1000 steps
  kFailureLimit,       // 10 failed actions
  // The learned high level's own, found by comparing its passed subgoals with the expert
  // plan's (types and argument classes, in order) up to the first difference:
  kWrongSubgoalType,  // a subgoal of another type than the expert's next
  kWrongArgument,     // the expert's next type, on another argument class
  kStoppedEarly,      // Stop before the expert's subgoals were all done
};
inline constexpr int kNumFailureCategories = 10;
std::string_view failure_category_name(FailureCategory category);
// Throws std::invalid_argument for an unknown name.
FailureCategory parse_failure_category(std::string_view name);

// How the episode loop ended.
enum class EpisodeEnd { kStop, kHorizon, kFailureLimit };
std::string_view episode_end_name(EpisodeEnd end);
EpisodeEnd parse_episode_end(std::string_view name);

struct EpisodeResult {
  EpisodeRecord record;
  std::string floor_plan;
  std::string instruction;  // the annotation's task_desc
  EpisodeEnd end = EpisodeEnd::kStop;
  FailureCategory category = FailureCategory::kNone;
  std::string failure_detail;  // one line: the failing subgoal and the last error
  int failed_actions = 0;
  int subgoals_done = 0;  // subgoals whose skill passed
  int subgoals_failed = 0;
  double wall_seconds = 0.0;   // the whole episode, simulator included
  double agent_seconds = 0.0;  // the agent's own share (map update + controllers)
};

// A run of `hlsm eval` (or the merge of its shards).
struct EvalRun {
  std::string split;
  std::string perception;  // "oracle" | "learned"
  std::string subgoals;    // "oracle" | "learned"
  std::uint64_t seed = 0;
  bool per_trajectory = false;
  std::string shard = "0/1";  // "i/n"; merged runs say "merged"
  double wall_seconds = 0.0;
  std::vector<EpisodeResult> episodes;
};

// Failure categories counted over failed episodes, every category present (0 for none).
std::map<std::string, int> failure_counts(const EvalRun& run);

// The results JSON: the results file's keys (computed from the episodes) plus "run",
// "steps", "failed_actions", "wall_seconds", "agent_ms_per_step", "failure_categories" and
// per-episode extras inside each episode record.
std::string eval_run_to_json(const EvalRun& run);
// Parses a file written by eval_run_to_json; throws DataError naming `name` and the field.
EvalRun eval_run_from_json(const std::string& text, const std::string& name);
void write_eval_run(const std::filesystem::path& path, const EvalRun& run);  // atomically
EvalRun read_eval_run(const std::filesystem::path& path);

// Merges shards of one run: same split, modes and seed, shards i/n for one n, each i at most
// once; episodes in shard order. Throws hlsm::Error naming the offending file otherwise.
EvalRun merge_eval_runs(const std::vector<EvalRun>& shards, const std::vector<std::string>& names);

}  // namespace hlsm
