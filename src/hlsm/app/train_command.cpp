// `hlsm train language`: the WordPiece vocabulary, then masked-language-model pretraining
// of the cpu_small BERT encoder on train's text (docs/language.md, "Pretraining").

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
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
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/training/loss_curve.h"
#include "hlsm/training/mlm_trainer.h"

namespace hlsm {
namespace {

struct TrainLanguageOptions {
  std::string out;
  std::string data;
  std::string cache;
  std::int64_t steps = 10000;
  int batch = 32;
  std::uint64_t seed = 1;
  bool resume = false;
  double checkpoint_minutes = 10.0;
  int threads = 0;  // LibTorch's intra-op threads; 0: its default (the cores)
};

// "1h02m", "5m03s" or "42s".
std::string duration_text(double seconds) {
  const long long s = std::llround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof(text), "%lldh%02lldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof(text), "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%llds", s);
  }
  return text;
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

// The checkpoint, the loss CSV and its plot, each written atomically.
void write_checkpoint(const MlmTrainer& trainer, const std::filesystem::path& dir,
                      const std::vector<LossPoint>& points) {
  trainer.save_checkpoint(dir / "checkpoint.safetensors");
  write_loss_csv(dir / "loss.csv", points);
  write_loss_png(dir / "loss.png", points);
}

// Restores DIR/checkpoint.safetensors and the loss rows up to its step, if present.
std::vector<LossPoint> resume_from(MlmTrainer& trainer, const std::filesystem::path& dir) {
  const auto checkpoint = dir / "checkpoint.safetensors";
  if (!std::filesystem::is_regular_file(checkpoint)) {
    std::printf("no checkpoint in %s: starting at step 0\n", dir.string().c_str());
    return {};
  }
  trainer.load_checkpoint(checkpoint);
  std::vector<LossPoint> points;
  if (std::filesystem::is_regular_file(dir / "loss.csv")) {
    for (const LossPoint& p : read_loss_csv(dir / "loss.csv")) {
      if (p.step <= trainer.steps_done()) {
        points.push_back(p);
      }
    }
  }
  std::printf("resumed from %s at step %lld\n", checkpoint.string().c_str(),
              static_cast<long long>(trainer.steps_done()));
  return points;
}

// Steps until options.steps, checkpointing every options.checkpoint_minutes.
void train_loop(MlmTrainer& trainer, const TrainLanguageOptions& options,
                const std::filesystem::path& dir, std::vector<LossPoint>& points) {
  const std::int64_t first = trainer.steps_done();
  ProgressBar bar("pretraining", static_cast<std::size_t>(options.steps));
  bar.update(static_cast<std::size_t>(first));
  double seconds = points.empty() ? 0.0 : points.back().seconds;
  double run_seconds = 0.0;
  auto last_checkpoint = std::chrono::steady_clock::now();
  while (trainer.steps_done() < options.steps) {
    const MlmStep step = trainer.step();
    seconds += step.seconds;
    run_seconds += step.seconds;
    points.push_back({trainer.steps_done(), step.loss, options.batch / step.seconds, seconds});
    const double rate = (trainer.steps_done() - first) * options.batch / run_seconds;
    const double eta = (options.steps - trainer.steps_done()) * options.batch / rate;
    char status[96];
    std::snprintf(status, sizeof(status), "loss %.3f %.1f ex/s ETA %s", step.loss, rate,
                  duration_text(eta).c_str());
    bar.set_status(status);
    bar.update(static_cast<std::size_t>(trainer.steps_done()));
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_checkpoint).count() >=
        options.checkpoint_minutes * 60.0) {
      write_checkpoint(trainer, dir, points);
      last_checkpoint = now;
      std::printf("checkpoint at step %lld: loss %.4f, %.1f examples/s\n",
                  static_cast<long long>(trainer.steps_done()), step.loss, rate);
      std::fflush(stdout);
    }
  }
  bar.finish();
}

void run_train_language(const TrainLanguageOptions& options) {
  if (options.steps < 0 || options.batch <= 0 || options.checkpoint_minutes <= 0) {
    throw Error(
        "train language: --steps must be >= 0, --batch and "
        "--checkpoint-every-minutes positive");
  }
  const std::filesystem::path dir = options.out.empty()
                                        ? cache_directory(options.cache) / "models" / "language"
                                        : std::filesystem::path(options.out);
  std::filesystem::create_directories(dir);
  if (options.threads > 0) {
    torch::set_num_threads(options.threads);
  }
  const AlfredData data = AlfredData::open(alfred_directory(options.data));
  const std::vector<std::string> texts = train_split_text(data);
  const Vocabulary vocabulary = language_vocabulary(dir, texts, options.resume);
  BertConfig config = BertConfig::cpu_small();
  config.vocab_size = vocabulary.size();
  write_bert_config_json(dir / "config.json", config);

  MlmTrainerOptions trainer_options;
  trainer_options.batch_size = options.batch;
  trainer_options.seed = options.seed;
  MlmTrainer trainer(config, vocabulary, texts, trainer_options);
  std::printf("%lld sentences of train's text; batch %d, %lld steps\n",
              static_cast<long long>(trainer.sentence_count()), options.batch,
              static_cast<long long>(options.steps));
  std::vector<LossPoint> points;
  if (options.resume) {
    points = resume_from(trainer, dir);
  }
  train_loop(trainer, options, dir, points);
  write_checkpoint(trainer, dir, points);
  trainer.save_model(dir / "model.safetensors");
  if (!points.empty()) {
    std::printf("step %lld: loss %.4f, %.1f s of training\n",
                static_cast<long long>(points.back().step), points.back().loss,
                points.back().seconds);
  }
  std::printf(
      "wrote %s (config.json, vocab.txt, model.safetensors, checkpoint.safetensors, "
      "loss.csv, loss.png)\n",
      dir.string().c_str());
}

}  // namespace

void add_train_commands(CLI::App& app) {
  CLI::App* train = app.add_subcommand("train", "Train the networks");
  train->require_subcommand(1);
  auto o = std::make_shared<TrainLanguageOptions>();
  CLI::App* language = train->add_subcommand(
      "language", "WordPiece vocabulary, then masked-language-model pretraining of BERT");
  language->add_option("--out", o->out, "Output directory (default: <cache>/models/language)");
  language->add_option("--data", o->data,
                       "ALFRED data directory, or the shared directory above it");
  language->add_option("--cache", o->cache, "Cache directory (for the default --out)");
  language->add_option("--steps", o->steps, "Optimiser steps in all")->capture_default_str();
  language->add_option("--batch", o->batch, "Sentences per batch")->capture_default_str();
  language->add_option("--seed", o->seed, "Seed of every random draw")->capture_default_str();
  language->add_flag("--resume", o->resume, "Continue from DIR/checkpoint.safetensors");
  language
      ->add_option("--checkpoint-every-minutes", o->checkpoint_minutes,
                   "Minutes between checkpoints")
      ->capture_default_str();
  language->add_option("--threads", o->threads, "LibTorch threads (0: one per core)");
  language->callback([o] { run_train_language(*o); });
}

}  // namespace hlsm
