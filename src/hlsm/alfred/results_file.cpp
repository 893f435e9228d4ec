#include "hlsm/alfred/results_file.h"

#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

#include "hlsm/alfred/json_fields.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"

namespace hlsm {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// Ordered so the file reads top-down: split, headline metrics, sums, breakdown, episodes.
ordered_json summary_to_json(const MetricSummary& s) {
  ordered_json out;
  out["episodes"] = s.episodes;
  out["sr"] = s.sr;
  out["gc"] = s.gc;
  out["plw_sr"] = s.plw_sr;
  out["plw_gc"] = s.plw_gc;
  out["successes"] = s.successes;
  out["goal_conditions_met"] = s.goal_conditions_met;
  out["goal_conditions_total"] = s.goal_conditions_total;
  out["expert_steps"] = s.expert_steps;
  return out;
}

ordered_json record_to_json(const EpisodeRecord& r) {
  ordered_json out;
  out["trajectory"] = r.trajectory;
  out["repeat_idx"] = r.repeat_idx;
  out["task_type"] = std::string(task_type_name(r.task_type));
  out["success"] = r.success;
  out["goal_conditions_met"] = r.goal_conditions_met;
  out["goal_conditions_total"] = r.goal_conditions_total;
  out["expert_length"] = r.expert_length;
  out["steps"] = r.steps;
  return out;
}

MetricSummary summary_from_json(const JsonFields& in, const json& object, const std::string& path) {
  MetricSummary s;
  s.episodes = in.count_member<int>(object, path, "episodes");
  s.sr = in.number_member(object, path, "sr");
  s.gc = in.number_member(object, path, "gc");
  s.plw_sr = in.number_member(object, path, "plw_sr");
  s.plw_gc = in.number_member(object, path, "plw_gc");
  s.successes = in.count_member<int>(object, path, "successes");
  s.goal_conditions_met = in.count_member<long long>(object, path, "goal_conditions_met");
  s.goal_conditions_total = in.count_member<long long>(object, path, "goal_conditions_total");
  s.expert_steps = in.count_member<long long>(object, path, "expert_steps");
  return s;
}

EpisodeRecord record_from_json(const JsonFields& in, const json& object, const std::string& path) {
  in.require_object(object, path);
  EpisodeRecord r;
  r.trajectory = in.string_member(object, path, "trajectory");
  r.repeat_idx = in.count_member<int>(object, path, "repeat_idx");
  const std::string type = in.string_member(object, path, "task_type");
  const std::optional<TaskType> parsed = parse_task_type(type);
  if (!parsed) {
    in.fail(JsonFields::join(path, "task_type"), "unknown task type '" + type + "'");
  }
  r.task_type = *parsed;
  r.success = in.bool_member(object, path, "success");
  r.goal_conditions_met = in.count_member<int>(object, path, "goal_conditions_met");
  r.goal_conditions_total = in.count_member<int>(object, path, "goal_conditions_total");
  if (r.goal_conditions_met > r.goal_conditions_total) {
    in.fail(JsonFields::join(path, "goal_conditions_met"),
            "exceeds goal_conditions_total (" + std::to_string(r.goal_conditions_met) + " > " +
                std::to_string(r.goal_conditions_total) + ")");
  }
  r.expert_length = in.count_member<int>(object, path, "expert_length");
  r.steps = in.count_member<int>(object, path, "steps");
  return r;
}

}  // namespace

std::string results_to_json(const ResultsFile& results) {
  ordered_json out;
  out["split"] = results.metrics.split;
  // The overall summary's keys sit at the top level.
  const ordered_json overall = summary_to_json(results.metrics.overall);
  for (auto it = overall.begin(); it != overall.end(); ++it) {
    out[it.key()] = it.value();
  }
  ordered_json by_type = ordered_json::object();
  for (const auto& [name, summary] : results.metrics.by_task_type) {
    by_type[name] = summary_to_json(summary);
  }
  out["by_task_type"] = std::move(by_type);
  ordered_json records = ordered_json::array();
  for (const EpisodeRecord& record : results.episodes) {
    records.push_back(record_to_json(record));
  }
  out["episode_records"] = std::move(records);
  try {
    return out.dump(2) + "\n";
  } catch (const ordered_json::type_error& e) {
    // Only non-UTF-8 text (a trajectory or split name) can make dumping fail.
    throw DataError("", "", std::string("cannot encode results as JSON: ") + e.what());
  }
}

ResultsFile results_from_json(const std::string& text, const std::string& name) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw DataError(name, "", std::string("malformed JSON: ") + e.what());
  }
  const JsonFields in(name);
  in.require_object(root, "");

  ResultsFile results;
  results.metrics.split = in.string_member(root, "", "split");
  results.metrics.overall = summary_from_json(in, root, "");

  const json& by_type = in.object_member(root, "", "by_task_type");
  for (auto it = by_type.begin(); it != by_type.end(); ++it) {
    const std::string& type_name = it.key();
    const json& summary = it.value();
    const std::string path = JsonFields::join("by_task_type", type_name);
    if (!parse_task_type(type_name)) {
      in.fail(path, "unknown task type '" + type_name + "'");
    }
    in.require_object(summary, path);
    results.metrics.by_task_type.emplace(type_name, summary_from_json(in, summary, path));
  }

  const json& records = in.array_member(root, "", "episode_records");
  results.episodes.reserve(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    results.episodes.push_back(
        record_from_json(in, records[i], JsonFields::index("episode_records", i)));
  }
  return results;
}

void write_results(const std::filesystem::path& path, const ResultsFile& results) {
  write_file_atomically(path, results_to_json(results));
}

ResultsFile read_results(const std::filesystem::path& path) {
  return results_from_json(read_file(path), path.string());
}

}  // namespace hlsm
