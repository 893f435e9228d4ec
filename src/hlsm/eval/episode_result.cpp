#include "hlsm/eval/episode_result.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "hlsm/alfred/json_fields.h"
#include "hlsm/alfred/results_file.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"

namespace hlsm {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// In enum order, so the file and the report list categories in a fixed, meaningful order.
constexpr std::array<std::pair<FailureCategory, std::string_view>, kNumFailureCategories>
    kCategoryNames = {{
        {FailureCategory::kNone, "none"},
        {FailureCategory::kTargetNeverFound, "target_never_found"},
        {FailureCategory::kNavigationBlocked, "navigation_blocked"},
        {FailureCategory::kInteractionFailed, "interaction_failed"},
        {FailureCategory::kWrongObject, "wrong_object"},
        {FailureCategory::kHorizon, "horizon"},
        {FailureCategory::kFailureLimit, "failure_limit"},
        {FailureCategory::kWrongSubgoalType, "wrong_subgoal_type"},
        {FailureCategory::kWrongArgument, "wrong_argument"},
        {FailureCategory::kStoppedEarly, "stopped_early"},
    }};

constexpr std::array<std::pair<EpisodeEnd, std::string_view>, 3> kEndNames = {{
    {EpisodeEnd::kStop, "stop"},
    {EpisodeEnd::kHorizon, "horizon"},
    {EpisodeEnd::kFailureLimit, "failure_limit"},
}};

// A shard label "i/n" with 0 <= i < n; nullopt for anything else (merged labels included).
std::optional<std::pair<int, int>> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) {
    return std::nullopt;
  }
  auto number = [](const std::string& digits) -> std::optional<int> {
    if (digits.empty() || digits.size() > 9 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return std::nullopt;
    }
    return std::stoi(digits);
  };
  const auto i = number(text.substr(0, slash));
  const auto n = number(text.substr(slash + 1));
  if (!i || !n || *n < 1 || *i >= *n) {
    return std::nullopt;
  }
  return std::make_pair(*i, *n);
}

// "merged" (every shard of n) or "merged i,j,... of n" (some of them, indices ascending).
bool valid_merged_label(const std::string& text) {
  if (text == "merged") {
    return true;
  }
  const std::string prefix = "merged ";
  const std::string of = " of ";
  const auto of_pos = text.rfind(of);
  if (text.compare(0, prefix.size(), prefix) != 0 || of_pos == std::string::npos ||
      of_pos < prefix.size()) {
    return false;
  }
  const std::string n_text = text.substr(of_pos + of.size());
  const std::string list = text.substr(prefix.size(), of_pos - prefix.size());
  int previous = -1;
  std::size_t start = 0;
  while (true) {
    const auto comma = list.find(',', start);
    const std::string item = list.substr(start, comma - start);
    std::string label = item;
    label += '/';
    label += n_text;
    const auto shard = parse_shard(label);
    if (!shard || shard->first <= previous) {
      return false;
    }
    previous = shard->first;
    if (comma == std::string::npos) {
      return true;
    }
    start = comma + 1;
  }
}

bool valid_shard_label(const std::string& text) {
  return parse_shard(text).has_value() || valid_merged_label(text);
}

std::vector<EpisodeRecord> records_of(const EvalRun& run) {
  std::vector<EpisodeRecord> records;
  records.reserve(run.episodes.size());
  for (const EpisodeResult& episode : run.episodes) {
    records.push_back(episode.record);
  }
  return records;
}

ordered_json extras_to_json(const EpisodeResult& e) {
  ordered_json out;
  out["floor_plan"] = e.floor_plan;
  out["instruction"] = e.instruction;
  out["end"] = std::string(episode_end_name(e.end));
  out["category"] = std::string(failure_category_name(e.category));
  out["failure_detail"] = e.failure_detail;
  out["failed_actions"] = e.failed_actions;
  out["subgoals_done"] = e.subgoals_done;
  out["subgoals_failed"] = e.subgoals_failed;
  out["wall_seconds"] = e.wall_seconds;
  out["agent_seconds"] = e.agent_seconds;
  return out;
}

// The run's modes are "oracle" or "learned".
std::string mode_member(const JsonFields& in, const json& object, const std::string& parent,
                        const std::string& key) {
  std::string mode = in.string_member(object, parent, key);
  if (mode != "oracle" && mode != "learned") {
    in.fail(JsonFields::join(parent, key),
            "expected \"oracle\" or \"learned\", got '" + mode + "'");
  }
  return mode;
}

void extras_from_json(const JsonFields& in, const json& object, const std::string& path,
                      EpisodeResult& e) {
  e.floor_plan = in.string_member(object, path, "floor_plan");
  e.instruction = in.string_member(object, path, "instruction");
  const std::string end = in.string_member(object, path, "end");
  try {
    e.end = parse_episode_end(end);
  } catch (const std::invalid_argument&) {
    in.fail(JsonFields::join(path, "end"), "unknown episode end '" + end + "'");
  }
  const std::string category = in.string_member(object, path, "category");
  try {
    e.category = parse_failure_category(category);
  } catch (const std::invalid_argument&) {
    in.fail(JsonFields::join(path, "category"), "unknown failure category '" + category + "'");
  }
  e.failure_detail = in.string_member(object, path, "failure_detail");
  e.failed_actions = in.count_member<int>(object, path, "failed_actions");
  e.subgoals_done = in.count_member<int>(object, path, "subgoals_done");
  e.subgoals_failed = in.count_member<int>(object, path, "subgoals_failed");
  e.wall_seconds = in.non_negative_number_member(object, path, "wall_seconds");
  e.agent_seconds = in.non_negative_number_member(object, path, "agent_seconds");
}

}  // namespace

std::string_view failure_category_name(FailureCategory category) {
  for (const auto& [value, name] : kCategoryNames) {
    if (value == category) {
      return name;
    }
  }
  throw std::invalid_argument("invalid FailureCategory value " +
                              std::to_string(static_cast<int>(category)));
}

FailureCategory parse_failure_category(std::string_view name) {
  for (const auto& [value, known] : kCategoryNames) {
    if (known == name) {
      return value;
    }
  }
  throw std::invalid_argument("unknown failure category '" + std::string(name) + "'");
}

std::string_view episode_end_name(EpisodeEnd end) {
  for (const auto& [value, name] : kEndNames) {
    if (value == end) {
      return name;
    }
  }
  throw std::invalid_argument("invalid EpisodeEnd value " + std::to_string(static_cast<int>(end)));
}

EpisodeEnd parse_episode_end(std::string_view name) {
  for (const auto& [value, known] : kEndNames) {
    if (known == name) {
      return value;
    }
  }
  throw std::invalid_argument("unknown episode end '" + std::string(name) + "'");
}

std::map<std::string, int> failure_counts(const EvalRun& run) {
  std::map<std::string, int> counts;
  for (const auto& [value, name] : kCategoryNames) {
    counts[std::string(name)] = 0;
  }
  for (const EpisodeResult& episode : run.episodes) {
    if (!episode.record.success) {
      ++counts[std::string(failure_category_name(episode.category))];
    }
  }
  return counts;
}

std::string eval_run_to_json(const EvalRun& run) {
  // The standard part comes from the results file's own writer, so the two never drift.
  ResultsFile results;
  results.episodes = records_of(run);
  results.metrics = compute_metrics(run.split, results.episodes);
  const ordered_json base = ordered_json::parse(results_to_json(results));

  long long steps = 0;
  long long failed_actions = 0;
  double agent_seconds = 0.0;
  for (const EpisodeResult& episode : run.episodes) {
    steps += episode.record.steps;
    failed_actions += episode.failed_actions;
    agent_seconds += episode.agent_seconds;
  }

  ordered_json run_json;
  run_json["split"] = run.split;
  run_json["perception"] = run.perception;
  run_json["subgoals"] = run.subgoals;
  run_json["seed"] = run.seed;
  run_json["per_trajectory"] = run.per_trajectory;
  run_json["shard"] = run.shard;

  ordered_json categories = ordered_json::object();
  const std::map<std::string, int> counts = failure_counts(run);
  for (const auto& [value, name] : kCategoryNames) {
    categories[std::string(name)] = counts.at(std::string(name));
  }

  // Same order as the plain file, with "run" after the split and the run totals after the
  // headline summary, so the file still reads top-down.
  ordered_json out;
  for (auto it = base.begin(); it != base.end(); ++it) {
    if (it.key() == "by_task_type") {
      out["steps"] = steps;
      out["failed_actions"] = failed_actions;
      out["wall_seconds"] = run.wall_seconds;
      out["agent_ms_per_step"] =
          steps > 0 ? agent_seconds / static_cast<double>(steps) * 1000.0 : 0.0;
      out["failure_categories"] = categories;
    }
    if (it.key() == "episode_records") {
      ordered_json records = ordered_json::array();
      for (std::size_t i = 0; i < run.episodes.size(); ++i) {
        ordered_json record = it.value().at(i);
        const ordered_json extras = extras_to_json(run.episodes[i]);
        for (auto e = extras.begin(); e != extras.end(); ++e) {
          record[e.key()] = e.value();
        }
        records.push_back(std::move(record));
      }
      out["episode_records"] = std::move(records);
      continue;
    }
    out[it.key()] = it.value();
    if (it.key() == "split") {
      out["run"] = run_json;
    }
  }
  try {
    return out.dump(2) + "\n";
  } catch (const ordered_json::type_error& e) {
    // Only non-UTF-8 text (an instruction, a detail) can make dumping fail.
    throw DataError("", "", std::string("cannot encode evaluation results as JSON: ") + e.what());
  }
}

EvalRun eval_run_from_json(const std::string& text, const std::string& name) {
  // Validates the standard part (and that the text is JSON with an object at the root).
  const ResultsFile results = results_from_json(text, name);
  const json root = json::parse(text);
  const JsonFields in(name);

  EvalRun run;
  const json& run_json = in.object_member(root, "", "run");
  run.split = in.string_member(run_json, "run", "split");
  if (run.split != results.metrics.split) {
    in.fail("run.split",
            "'" + run.split + "' differs from the top-level split '" + results.metrics.split + "'");
  }
  run.perception = mode_member(in, run_json, "run", "perception");
  run.subgoals = mode_member(in, run_json, "run", "subgoals");
  run.seed = in.count_member<std::uint64_t>(run_json, "run", "seed");
  run.per_trajectory = in.bool_member(run_json, "run", "per_trajectory");
  run.shard = in.string_member(run_json, "run", "shard");
  if (!valid_shard_label(run.shard)) {
    in.fail("run.shard",
            "expected \"i/n\" with 0 <= i < n, \"merged\" or \"merged i,j of n\", got '" +
                run.shard + "'");
  }

  // The run totals are derived from the episodes; like the metrics they are validated but
  // not recomputed (a writer recomputes them from the records).
  in.count_member<long long>(root, "", "steps");
  in.count_member<long long>(root, "", "failed_actions");
  run.wall_seconds = in.non_negative_number_member(root, "", "wall_seconds");
  in.non_negative_number_member(root, "", "agent_ms_per_step");
  const json& categories = in.object_member(root, "", "failure_categories");
  for (auto it = categories.begin(); it != categories.end(); ++it) {
    const std::string path = JsonFields::join("failure_categories", it.key());
    try {
      parse_failure_category(it.key());
    } catch (const std::invalid_argument&) {
      in.fail(path, "unknown failure category '" + it.key() + "'");
    }
    in.count_member<int>(categories, "failure_categories", it.key());
  }

  const json& records = root.at("episode_records");  // an array: results_from_json checked
  run.episodes.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EpisodeResult episode;
    episode.record = results.episodes[i];
    extras_from_json(in, records[i], JsonFields::index("episode_records", i), episode);
    run.episodes.push_back(std::move(episode));
  }
  return run;
}

void write_eval_run(const std::filesystem::path& path, const EvalRun& run) {
  write_file_atomically(path, eval_run_to_json(run));
}

EvalRun read_eval_run(const std::filesystem::path& path) {
  return eval_run_from_json(read_file(path), path.string());
}

EvalRun merge_eval_runs(const std::vector<EvalRun>& shards, const std::vector<std::string>& names) {
  if (shards.size() != names.size()) {
    throw Error("merge_eval_runs: " + std::to_string(shards.size()) + " shards but " +
                std::to_string(names.size()) + " names");
  }
  if (shards.empty()) {
    throw Error("merge_eval_runs: no shards to merge");
  }

  // Every shard must be one piece of the same run as the first.
  const EvalRun& first = shards.front();
  auto same = [&](std::size_t k, const char* field, const std::string& value,
                  const std::string& expected) {
    if (value != expected) {
      throw DataError(names[k], std::string("run.") + field,
                      "'" + value + "' differs from '" + expected + "' in " + names.front());
    }
  };
  std::vector<std::pair<int, std::size_t>> order;  // (shard index, position in `shards`)
  std::map<int, std::size_t> seen;                 // shard index -> position
  int count = 0;                                   // n of "i/n"
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const EvalRun& shard = shards[k];
    same(k, "split", shard.split, first.split);
    same(k, "perception", shard.perception, first.perception);
    same(k, "subgoals", shard.subgoals, first.subgoals);
    same(k, "seed", std::to_string(shard.seed), std::to_string(first.seed));
    same(k, "per_trajectory", shard.per_trajectory ? "true" : "false",
         first.per_trajectory ? "true" : "false");
    const auto label = parse_shard(shard.shard);
    if (!label) {
      // A merged run has lost its shard index, so merging it again could double count.
      throw DataError(names[k], "run.shard",
                      "expected \"i/n\" with 0 <= i < n, got '" + shard.shard + "'");
    }
    if (k == 0) {
      count = label->second;
    } else if (label->second != count) {
      throw DataError(names[k], "run.shard",
                      "'" + shard.shard + "' is a shard of " + std::to_string(label->second) +
                          ", but " + names.front() + " is a shard of " + std::to_string(count));
    }
    const auto [it, inserted] = seen.emplace(label->first, k);
    if (!inserted) {
      throw DataError(names[k], "run.shard",
                      "shard " + shard.shard + " already given by " + names[it->second]);
    }
    order.emplace_back(label->first, k);
  }
  std::sort(order.begin(), order.end());

  EvalRun merged;
  merged.split = first.split;
  merged.perception = first.perception;
  merged.subgoals = first.subgoals;
  merged.seed = first.seed;
  merged.per_trajectory = first.per_trajectory;
  // Compute time over all shards, not the elapsed time of parallel shards.
  merged.wall_seconds = 0.0;
  // Shards partition the episodes, so one episode in two shards means a misconfigured run.
  std::map<std::pair<std::string, int>, std::size_t> episode_owner;
  for (const auto& [index, k] : order) {
    merged.wall_seconds += shards[k].wall_seconds;
    for (const EpisodeResult& episode : shards[k].episodes) {
      const auto key = std::make_pair(episode.record.trajectory, episode.record.repeat_idx);
      const auto [it, inserted] = episode_owner.emplace(key, k);
      if (!inserted && it->second != k) {
        throw DataError(names[k], "episode_records",
                        "episode " + key.first + " (repeat_idx " + std::to_string(key.second) +
                            ") is also in " + names[it->second]);
      }
      merged.episodes.push_back(episode);
    }
  }

  // "merged" only when the result is the whole run; otherwise the label says which part.
  if (static_cast<int>(order.size()) == count) {
    merged.shard = "merged";
  } else {
    merged.shard = "merged ";
    for (std::size_t j = 0; j < order.size(); ++j) {
      merged.shard += (j > 0 ? "," : "") + std::to_string(order[j].first);
    }
    merged.shard += " of " + std::to_string(count);
  }
  return merged;
}

}  // namespace hlsm
