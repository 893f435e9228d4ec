// `hlsm data stats`, `hlsm data check` and `hlsm data subgoals`.

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hlsm/alfred/data_check.h"
#include "hlsm/alfred/dataset.h"
#include "hlsm/alfred/split_stats.h"
#include "hlsm/app/commands.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/progress.h"
#include "hlsm/learning/subgoal_dataset.h"
#include "hlsm/sim/assets/scene_library.h"

namespace hlsm {

namespace {

// 21023 -> "21,023".
std::string with_commas(long long n) {
  std::string digits = std::to_string(n < 0 ? -n : n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) {
      out += ',';
    }
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}

// ALFRED's usual order: train, valid, tests; any other split after them.
std::vector<const Split*> ordered_splits(const SplitFile& file) {
  static const std::vector<std::string> order = {"train", "valid_seen", "valid_unseen",
                                                 "tests_seen", "tests_unseen"};
  std::vector<const Split*> out;
  for (const std::string& name : order) {
    for (const Split& s : file.splits) {
      if (s.name == name) {
        out.push_back(&s);
      }
    }
  }
  for (const Split& s : file.splits) {
    if (std::find(order.begin(), order.end(), s.name) == order.end()) {
      out.push_back(&s);
    }
  }
  return out;
}

std::vector<SplitStats> gather_stats(const AlfredData& data) {
  std::vector<SplitStats> all;
  for (const Split* split_ptr : ordered_splits(data.split_file())) {
    const Split& split = *split_ptr;
    ProgressBar bar("loading " + split.name, split.trajectories().size());
    const auto trajectories =
        data.load_split(split.name, [&bar](std::size_t done) { bar.update(done); });
    bar.finish();
    all.push_back(compute_split_stats(split, trajectories));
  }
  return all;
}

nlohmann::json stats_to_json(const std::vector<SplitStats>& all) {
  nlohmann::json splits = nlohmann::json::object();
  for (const SplitStats& s : all) {
    nlohmann::json j = {
        {"trajectories", s.trajectories}, {"episodes", s.episodes}, {"floor_plans", s.floor_plans}};
    // Unknown for test splits: null, not zero.
    j["goal_conditions"] = s.goal_conditions ? nlohmann::json(*s.goal_conditions) : nullptr;
    j["expert_steps"] = s.expert_steps ? nlohmann::json(*s.expert_steps) : nullptr;
    j["task_types"] = s.task_types ? nlohmann::json(*s.task_types) : nullptr;
    splits[s.split] = std::move(j);
  }
  return {{"splits", splits}};
}

void print_stats(const std::vector<SplitStats>& all) {
  std::printf("%-14s %12s %10s %12s %16s %13s\n", "split", "trajectories", "episodes",
              "floor plans", "goal conditions", "expert steps");
  bool any_unknown = false;
  for (const SplitStats& s : all) {
    const std::string gc = s.goal_conditions ? with_commas(*s.goal_conditions) : "unknown*";
    const std::string steps = s.expert_steps ? with_commas(*s.expert_steps) : "unknown*";
    any_unknown = any_unknown || !s.goal_conditions;
    std::printf("%-14s %12s %10s %12d %16s %13s\n", s.split.c_str(),
                with_commas(s.trajectories).c_str(), with_commas(s.episodes).c_str(), s.floor_plans,
                gc.c_str(), steps.c_str());
  }
  if (any_unknown) {
    std::printf("* test splits carry no plan or task type, so these cannot be known locally\n");
  }
  std::printf("\nepisodes per task type\n");
  for (const SplitStats& s : all) {
    if (!s.task_types) {
      std::printf("  %-14s unknown*\n", s.split.c_str());
      continue;
    }
    std::printf("  %s\n", s.split.c_str());
    for (const auto& [type, count] : *s.task_types) {
      std::printf("    %-36s %8s\n", type.c_str(), with_commas(count).c_str());
    }
  }
}

struct SubgoalOptions {
  std::string data;
  std::string cache;
  std::string split = "train";
  std::size_t limit = 0;
  bool force = false;
  int show = 3;
};

void print_subgoal_example(const SubgoalExample& e) {
  std::string history;
  for (std::size_t i = 0; i < e.history_types.size(); ++i) {
    history += (i > 0 ? ", " : "") + std::string(subgoal_type_name(e.history_types[i]));
    if (e.history_classes[i] >= 0) {
      history += " " + std::string(class_name(e.history_classes[i]));
    }
  }
  std::printf(
      "  %s #%d (step %d): %s %s | inventory %s | map %zu voxels, %zu class values | "
      "mask %zu voxels | history [%s]\n",
      e.trajectory.c_str(), e.subgoal_index, e.low_action,
      std::string(subgoal_type_name(e.type)).c_str(),
      e.argument_class >= 0 ? std::string(class_name(e.argument_class)).c_str() : "-",
      e.inventory_class >= 0 ? std::string(class_name(e.inventory_class)).c_str() : "-",
      e.map.voxels.size(), e.map.values.size(), e.argument_voxels.size(), history.c_str());
}

// Builds (or reads) the subgoal dataset and prints what it holds.
void run_data_subgoals(const SubgoalOptions& o) {
  const auto shared = alfred_directory(o.data).parent_path();
  std::unique_ptr<ProgressBar> bar;
  const CachedSubgoalDataset cached = load_or_build_subgoal_dataset(
      shared, cache_directory(o.cache), o.limit, o.force,
      [&](std::size_t done, std::size_t n) {
        if (!bar) {
          bar = std::make_unique<ProgressBar>("subgoal dataset", n);
        }
        bar->update(done);
      },
      o.split);
  bar.reset();
  if (!cached.rebuild_reason.empty()) {
    std::printf("rebuilt the cached file: %s\n", cached.rebuild_reason.c_str());
  }
  const SubgoalDataset& d = cached.dataset;
  const auto bytes = std::filesystem::file_size(cached.path);
  std::array<int, kNumSubgoalTypes> by_type{};
  std::size_t masked = 0;
  std::size_t interactions = 0;
  for (const SubgoalExample& e : d.examples) {
    ++by_type[static_cast<int>(e.type)];
    if (e.type != SubgoalType::kStop) {
      ++interactions;
      masked += e.argument_voxels.empty() ? 0 : 1;
    }
  }
  for (int i = 0; i < std::min<int>(o.show, static_cast<int>(d.examples.size())); ++i) {
    print_subgoal_example(d.examples[i]);
  }
  std::printf(
      "subgoal dataset %s (%s): %zu trajectories (%zu skipped, a failed action), %s "
      "examples\n",
      cached.path.string().c_str(), cached.built ? "built" : "read from the cache", d.trajectories,
      d.skipped, with_commas(static_cast<long long>(d.examples.size())).c_str());
  for (int t = 0; t < kNumSubgoalTypes; ++t) {
    if (by_type[t] > 0) {
      std::printf("  %-10s %s\n",
                  std::string(subgoal_type_name(static_cast<SubgoalType>(t))).c_str(),
                  with_commas(by_type[t]).c_str());
    }
  }
  const std::size_t kept = d.trajectories - d.skipped;
  std::printf(
      "argument mask non-empty for %zu of %zu interactions; file %s bytes (%.0f per "
      "example)\n",
      masked, interactions, with_commas(static_cast<long long>(bytes)).c_str(),
      d.examples.empty() ? 0.0 : static_cast<double>(bytes) / d.examples.size());
  if (cached.built) {
    std::printf("built in %.1f s (%.3f s per trajectory, %zu kept)\n", cached.build_seconds,
                d.trajectories > 0 ? cached.build_seconds / d.trajectories : 0.0, kept);
  }
}

void add_subgoal_command(CLI::App* data) {
  auto o = std::make_shared<SubgoalOptions>();
  CLI::App* sub = data->add_subcommand(
      "subgoals", "Build (or read) the subgoal dataset of a split's expert replays");
  sub->add_option("--data", o->data, "ALFRED data directory, or the shared directory above it");
  sub->add_option("--cache", o->cache, "Cache directory (scenes and datasets)");
  sub->add_option("--split", o->split, "train (to fit), or valid_seen or valid_unseen (to measure)")
      ->capture_default_str();
  sub->add_option("--limit", o->limit, "Only the first N trajectories");
  sub->add_flag("--force", o->force, "Rebuild even if the cached file is current");
  sub->add_option("--show", o->show, "Print the first N examples")->capture_default_str();
  sub->callback([o] { run_data_subgoals(*o); });
}

}  // namespace

void add_data_commands(CLI::App& app) {
  CLI::App* data = app.add_subcommand("data", "Inspect and validate the ALFRED data");
  data->require_subcommand(1);

  struct Options {
    std::string dir;
    bool json = false;
  };
  auto options = std::make_shared<Options>();

  CLI::App* stats = data->add_subcommand("stats", "Per-split counts of the ALFRED data");
  stats->add_option("--data", options->dir,
                    "ALFRED data directory, or the shared directory above it "
                    "(default: $HLSM_SHARED, then ../shared)");
  stats->add_flag("--json", options->json, "Print JSON instead of a table");
  stats->callback([options] {
    const AlfredData data = AlfredData::open(alfred_directory(options->dir));
    const auto all = gather_stats(data);
    if (options->json) {
      std::printf("%s\n", stats_to_json(all).dump(2).c_str());
    } else {
      print_stats(all);
    }
  });

  CLI::App* check = data->add_subcommand("check", "Validate every ALFRED file; list what is wrong");
  check->add_option("--data", options->dir,
                    "ALFRED data directory, or the shared directory above it "
                    "(default: $HLSM_SHARED, then ../shared)");
  check->callback([options] {
    std::unique_ptr<ProgressBar> bar;
    std::string stage;
    const DataCheckReport report =
        check_alfred_data(alfred_directory(options->dir),
                          [&](const std::string& name, std::size_t done, std::size_t total) {
                            if (name != stage) {
                              bar = std::make_unique<ProgressBar>("checking " + name, total);
                              stage = name;
                            }
                            bar->update(done);
                          });
    bar.reset();
    std::printf("checked %s split entries, %s trajectory files, %d floor plans (%d layout files)\n",
                with_commas(report.split_entries).c_str(),
                with_commas(report.trajectory_files).c_str(), report.floor_plans,
                report.layout_files);
    for (const std::string& problem : report.problems) {
      std::printf("  %s\n", problem.c_str());
    }
    if (!report.ok()) {
      throw Error(std::to_string(report.problems.size()) + " problem(s) found");
    }
    std::printf("no problems found\n");
  });

  add_subgoal_command(data);
}

}  // namespace hlsm
