// `hlsm subgoals eval`: teacher-forced measures of a subgoal model on a valid split's
// subgoal dataset (built into the cache on first use): type, argument and joint accuracy,
// whole-plan exact match and the refined mask's mass on the target (docs/subgoal_model.md).

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hlsm/alfred/dataset.h"
#include "hlsm/app/commands.h"
#include "hlsm/app/subgoal_model_options.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/progress.h"
#include "hlsm/learning/subgoal_dataset.h"
#include "hlsm/nn/compute_threads.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/training/subgoal_evaluation.h"

namespace hlsm {
namespace {

struct SubgoalEvalOptions {
  std::string data;
  std::string cache;
  std::string split = "valid_unseen";
  std::string model;
  std::string json;
  std::string ablate;
  std::size_t limit = 0;
  int threads = 0;
};

nlohmann::ordered_json metrics_json(const SubgoalEvalOptions& o, const std::string& model,
                                    const SubgoalMetrics& m) {
  return {{"split", o.split},
          {"model", model},
          {"ablate", o.ablate.empty() ? "none" : o.ablate},
          {"trajectories_limit", o.limit},
          {"episodes", m.episodes},
          {"subgoals", m.subgoals},
          {"subgoals_with_argument", m.with_argument},
          {"subgoals_with_mask", m.with_mask},
          {"type_accuracy", m.type_accuracy},
          {"arg_accuracy", m.arg_accuracy},
          {"joint_accuracy", m.joint_accuracy},
          {"plan_exact_match", m.plan_exact_match},
          {"mask_target_mass", m.mask_target_mass}};
}

void run_subgoals_eval(const SubgoalEvalOptions& o) {
  if (o.split == "train") {
    std::fprintf(stderr,
                 "note: train fitted the model; its figures measure the fit, not a result\n");
  }
  set_compute_threads(o.threads > 0 ? o.threads : 1);
  const SubgoalAblation ablation = parse_ablation(o.ablate);
  const std::filesystem::path model_dir = subgoal_model_directory(o.model);
  SubgoalModelBundle bundle = load_subgoal_model(model_dir);
  const auto alfred = alfred_directory(o.data);
  std::unique_ptr<ProgressBar> bar;
  const CachedSubgoalDataset cached = load_or_build_subgoal_dataset(
      alfred.parent_path(), cache_directory(o.cache), o.limit, false,
      [&](std::size_t done, std::size_t n) {
        if (!bar) {
          bar = std::make_unique<ProgressBar>("subgoal dataset " + o.split, n);
        }
        bar->update(done);
      },
      o.split);
  bar.reset();
  const AlfredData data = AlfredData::open(alfred);
  const std::vector<SubgoalRollout> rollouts =
      make_subgoal_rollouts(cached.dataset.examples, split_goals(data, o.split));
  const SubgoalMetrics m =
      evaluate_subgoal_model(bundle, rollouts, ablation, [&](std::size_t done, std::size_t n) {
        if (!bar) {
          bar = std::make_unique<ProgressBar>("subgoals eval " + o.split, n);
        }
        bar->update(done);
      });
  bar.reset();
  const nlohmann::ordered_json json = metrics_json(o, model_dir.string(), m);
  if (!o.json.empty()) {
    write_file_atomically(o.json, json.dump(2) + "\n");
  }
  std::printf(
      "%s (%zu episodes, %zu subgoals%s): type %.4f, argument %.4f, joint %.4f, plan exact "
      "%.4f, mask target mass %.4f\n",
      o.split.c_str(), m.episodes, m.subgoals,
      o.ablate.empty() ? "" : (", ablated " + o.ablate).c_str(), m.type_accuracy, m.arg_accuracy,
      m.joint_accuracy, m.plan_exact_match, m.mask_target_mass);
}

}  // namespace

void add_subgoals_commands(CLI::App& app) {
  CLI::App* subgoals = app.add_subcommand("subgoals", "Measure the learned high level");
  subgoals->require_subcommand(1);
  auto o = std::make_shared<SubgoalEvalOptions>();
  CLI::App* eval = subgoals->add_subcommand(
      "eval", "Teacher-forced accuracy of a subgoal model on a valid split's subgoal dataset");
  eval->add_option("--data", o->data, "ALFRED data directory, or the shared directory above it");
  eval->add_option("--cache", o->cache, "Cache directory (datasets)");
  eval->add_option("--split", o->split, "valid_seen | valid_unseen")->capture_default_str();
  eval->add_option("--subgoal-model,--model", o->model,
                   "Subgoal model directory (default: the shipped models/subgoals)");
  eval->add_option("--json", o->json, "Write the measures here");
  eval->add_option("--ablate", o->ablate, "language | history | state (comma-separated)");
  eval->add_option("--limit", o->limit, "Only the first N trajectories");
  eval->add_option("--threads", o->threads, "LibTorch threads (default 1)");
  eval->callback([o] { run_subgoals_eval(*o); });
}

}  // namespace hlsm
