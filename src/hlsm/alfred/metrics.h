#pragma once
// ALFRED's metrics (models/eval/eval_task.py; docs/results_format.md): SR, GC, and their
// path-length-weighted forms, overall and per task type, from per-episode records.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hlsm/alfred/task_type.h"

namespace hlsm {

// What an evaluation records of one episode (a trajectory x repeat_idx).
struct EpisodeRecord {
  std::string trajectory;  // the split key, "<task dir>/<trial>"
  int repeat_idx = 0;
  TaskType task_type = TaskType::kPickAndPlaceSimple;
  bool success = false;
  int goal_conditions_met = 0;
  int goal_conditions_total = 0;
  int expert_length = 0;  // L*: len(low_actions) of the expert
  int steps = 0;          // T: actions taken, failed ones included
};

struct MetricSummary {
  int episodes = 0;
  double sr = 0.0;
  double gc = 0.0;
  double plw_sr = 0.0;
  double plw_gc = 0.0;
  // The sums behind the ratios, so summaries can be checked and merged.
  int successes = 0;
  long long goal_conditions_met = 0;
  long long goal_conditions_total = 0;
  long long expert_steps = 0;
};

struct Metrics {
  std::string split;
  MetricSummary overall;
  std::map<std::string, MetricSummary> by_task_type;  // keyed by ALFRED's task type name
};

// The path-length weight of one episode, min(1, L*/T) (1 when T is 0).
double path_length_weight(const EpisodeRecord& record);

MetricSummary summarize(const std::vector<EpisodeRecord>& records);
Metrics compute_metrics(const std::string& split, const std::vector<EpisodeRecord>& records);

}  // namespace hlsm
