// `hlsm train language`: the WordPiece vocabulary, then masked-language-model pretraining
// of the cpu_small BERT encoder on train's text (docs/language.md, "Pretraining").
// `hlsm train subgoals`: the subgoal model on train's subgoal dataset, built into the cache
// on first use, with the language encoder fine-tuned (docs/subgoal_model.md, "Training").

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hlsm/alfred/dataset.h"
#include "hlsm/app/commands.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/progress.h"
#include "hlsm/language/train_text.h"
#include "hlsm/language/wordpiece_trainer.h"
#include "hlsm/learning/subgoal_dataset.h"
#include "hlsm/nn/bert_checkpoint.h"
#include "hlsm/nn/compute_threads.h"
#include "hlsm/training/mlm_trainer.h"
#include "hlsm/training/subgoal_trainer.h"
#include "hlsm/training/training_loop.h"

namespace hlsm {
namespace {

// What every training command takes.
struct CommonTrainOptions {
  std::string out;
  std::string data;
  std::string cache;
  std::int64_t steps = 0;
  std::uint64_t seed = 1;
  bool resume = false;
  double checkpoint_minutes = 10.0;
  int threads = 0;  // LibTorch's intra-op threads; 0: its default (the cores)
};

struct TrainLanguageOptions {
  CommonTrainOptions common;
  int batch = 32;
};

struct TrainSubgoalOptions {
  CommonTrainOptions common;
  std::string language_model;
  std::size_t limit = 0;
};

void add_common_options(CLI::App* app, CommonTrainOptions* o, const std::string& default_out) {
  app->add_option("--out", o->out,
                  "Output directory (default: <cache>/models/" + default_out + ")");
  app->add_option("--data", o->data, "ALFRED data directory, or the shared directory above it");
  app->add_option("--cache", o->cache, "Cache directory (datasets, the default --out)");
  app->add_option("--steps", o->steps, "Optimiser steps in all")->capture_default_str();
  app->add_option("--seed", o->seed, "Seed of every random draw")->capture_default_str();
  app->add_flag("--resume", o->resume, "Continue from DIR/checkpoint.safetensors");
  app->add_option("--checkpoint-every-minutes", o->checkpoint_minutes,
                  "Minutes between checkpoints")
      ->capture_default_str();
  app->add_option("--threads", o->threads, "LibTorch threads (0: one per core)");
}

// The output directory (created), after checking the options; sets the threads.
std::filesystem::path prepare(const CommonTrainOptions& o, const std::string& name) {
  if (o.steps < 0 || o.checkpoint_minutes <= 0) {
    throw Error("train " + name + ": --steps must be >= 0 and --checkpoint-every-minutes positive");
  }
  const std::filesystem::path dir =
      o.out.empty() ? cache_directory(o.cache) / "models" / name : std::filesystem::path(o.out);
  std::filesystem::create_directories(dir);
  set_compute_threads(o.threads);
  return dir;
}

// Restores DIR/checkpoint.safetensors with `load`, and the curve up to its step.
template <typename Trainer>
std::vector<LossPoint> resume_from(Trainer& trainer, const std::filesystem::path& dir) {
  const auto checkpoint = dir / "checkpoint.safetensors";
  if (!std::filesystem::is_regular_file(checkpoint)) {
    std::printf("no checkpoint in %s: starting at step 0\n", dir.string().c_str());
    return {};
  }
  trainer.load_checkpoint(checkpoint);
  std::printf("resumed from %s at step %lld\n", checkpoint.string().c_str(),
              static_cast<long long>(trainer.steps_done()));
  return resumed_loss_curve(dir, trainer.steps_done());
}

void print_end(const std::vector<LossPoint>& points, const std::filesystem::path& dir,
               const char* files) {
  if (!points.empty()) {
    std::printf("step %lld: loss %.4f, %s of training\n",
                static_cast<long long>(points.back().step), points.back().loss,
                duration_text(points.back().seconds).c_str());
  }
  std::printf("wrote %s (%s)\n", dir.string().c_str(), files);
}

// The vocabulary: DIR/vocab.txt when resuming from it, else trained on `texts` and saved.
Vocabulary language_vocabulary(const std::filesystem::path& dir,
                               const std::vector<std::string>& texts, bool resume) {
  const auto path = dir / "vocab.txt";
  if (resume && std::filesystem::is_regular_file(path)) {
    return Vocabulary::load(path);
  }
  const WordPieceTraining training = train_wordpiece(texts);
  training.vocabulary.save(path);
  std::printf("vocabulary: %d tokens from %lld words (%d distinct) -> %s\n",
              training.vocabulary.size(), training.words, training.distinct_words,
              path.string().c_str());
  return training.vocabulary;
}

void run_train_language(const TrainLanguageOptions& options) {
  const CommonTrainOptions& o = options.common;
  if (options.batch <= 0) {
    throw Error("train language: --batch must be positive");
  }
  const std::filesystem::path dir = prepare(o, "language");
  const AlfredData data = AlfredData::open(alfred_directory(o.data));
  const std::vector<std::string> texts = train_split_text(data);
  const Vocabulary vocabulary = language_vocabulary(dir, texts, o.resume);
  BertConfig config = BertConfig::cpu_small();
  config.vocab_size = vocabulary.size();
  write_bert_config_json(dir / "config.json", config);

  MlmTrainerOptions trainer_options;
  trainer_options.batch_size = options.batch;
  trainer_options.seed = o.seed;
  MlmTrainer trainer(config, vocabulary, texts, trainer_options);
  std::printf("%lld sentences of train's text; batch %d, %lld steps\n",
              static_cast<long long>(trainer.sentence_count()), options.batch,
              static_cast<long long>(o.steps));
  std::vector<LossPoint> points = o.resume ? resume_from(trainer, dir) : std::vector<LossPoint>();
  TrainingLoop loop;
  loop.label = "pretraining";
  loop.steps = o.steps;
  loop.checkpoint_minutes = o.checkpoint_minutes;
  loop.steps_done = [&] { return trainer.steps_done(); };
  loop.step = [&] {
    const MlmStep s = trainer.step();
    return TrainingStep{s.loss, static_cast<double>(options.batch), s.seconds};
  };
  loop.save_checkpoint = [&] { trainer.save_checkpoint(dir / "checkpoint.safetensors"); };
  run_training_loop(loop, dir, points);
  trainer.save_model(dir / "model.safetensors");
  print_end(points, dir,
            "config.json, vocab.txt, model.safetensors, checkpoint.safetensors, loss.csv, "
            "loss.png");
}

// The train split's subgoal dataset, built into the cache on first use.
std::vector<SubgoalExample> train_subgoal_examples(const CommonTrainOptions& o, std::size_t limit) {
  const auto shared = alfred_directory(o.data).parent_path();
  std::unique_ptr<ProgressBar> bar;
  CachedSubgoalDataset cached = load_or_build_subgoal_dataset(
      shared, cache_directory(o.cache), limit, false, [&](std::size_t done, std::size_t n) {
        if (!bar) {
          bar = std::make_unique<ProgressBar>("subgoal dataset", n);
        }
        bar->update(done);
      });
  bar.reset();
  std::printf("subgoal dataset %s: %zu examples of %zu trajectories (%s)\n",
              cached.path.string().c_str(), cached.dataset.examples.size(),
              cached.dataset.trajectories - cached.dataset.skipped,
              cached.built ? ("built in " + duration_text(cached.build_seconds)).c_str()
                           : "read from the cache");
  return std::move(cached.dataset.examples);
}

void run_train_subgoals(const TrainSubgoalOptions& options) {
  const CommonTrainOptions& o = options.common;
  const std::filesystem::path dir = prepare(o, "subgoals");
  const std::filesystem::path language = options.language_model.empty()
                                             ? cache_directory(o.cache) / "models" / "language"
                                             : std::filesystem::path(options.language_model);
  BertDirectory bert = load_bert_directory(language);
  std::printf("language encoder %s: %lld layers of width %lld, %d tokens\n",
              language.string().c_str(), static_cast<long long>(bert.config.num_hidden_layers),
              static_cast<long long>(bert.config.hidden_size), bert.vocabulary.size());
  const AlfredData data = AlfredData::open(alfred_directory(o.data));
  std::vector<SubgoalRollout> rollouts =
      make_subgoal_rollouts(train_subgoal_examples(o, options.limit), split_goals(data, "train"));
  torch::manual_seed(o.seed);
  SubgoalModelBundle bundle =
      SubgoalModelBundle::create(bert.config, std::move(bert.vocabulary), std::move(bert.encoder));
  SubgoalTrainerOptions trainer_options;
  trainer_options.seed = o.seed;
  SubgoalTrainer trainer(std::move(bundle), std::move(rollouts), trainer_options);
  std::printf("%zu rollouts; %lld steps (%.2f epochs)\n", trainer.rollout_count(),
              static_cast<long long>(o.steps),
              static_cast<double>(o.steps) / static_cast<double>(trainer.rollout_count()));
  std::vector<LossPoint> points = o.resume ? resume_from(trainer, dir) : std::vector<LossPoint>();
  TrainingLoop loop;
  loop.label = "subgoal model";
  loop.steps = o.steps;
  loop.checkpoint_minutes = o.checkpoint_minutes;
  loop.steps_done = [&] { return trainer.steps_done(); };
  loop.step = [&] {
    const SubgoalStep s = trainer.step();
    return TrainingStep{s.loss, static_cast<double>(s.examples), s.seconds};
  };
  loop.save_checkpoint = [&] { trainer.save_checkpoint(dir / "checkpoint.safetensors"); };
  run_training_loop(loop, dir, points);
  save_subgoal_model(dir, trainer.bundle());
  print_end(points, dir,
            "config.json, vocab.txt, model.safetensors, checkpoint.safetensors, loss.csv, "
            "loss.png");
}

}  // namespace

void add_train_commands(CLI::App& app) {
  CLI::App* train = app.add_subcommand("train", "Train the networks");
  train->require_subcommand(1);

  auto lang = std::make_shared<TrainLanguageOptions>();
  lang->common.steps = 10000;
  CLI::App* language = train->add_subcommand(
      "language", "WordPiece vocabulary, then masked-language-model pretraining of BERT");
  add_common_options(language, &lang->common, "language");
  language->add_option("--batch", lang->batch, "Sentences per batch")->capture_default_str();
  language->callback([lang] { run_train_language(*lang); });

  auto sub = std::make_shared<TrainSubgoalOptions>();
  sub->common.steps = 40000;
  CLI::App* subgoals = train->add_subcommand(
      "subgoals", "The subgoal model on train's subgoal dataset (built on first use)");
  add_common_options(subgoals, &sub->common, "subgoals");
  subgoals->add_option("--language-model", sub->language_model,
                       "BERT directory (config.json, vocab.txt, model.safetensors) to start the "
                       "encoder from (default: <cache>/models/language)");
  subgoals->add_option("--limit", sub->limit, "Only the first N train trajectories");
  subgoals->callback([sub] { run_train_subgoals(*sub); });
}

}  // namespace hlsm
