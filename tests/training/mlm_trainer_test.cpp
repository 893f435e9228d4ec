// MlmTrainer: BERT's masking proportions, learning on a tiny corpus, resume equivalence,
// refusal of a mismatched checkpoint, the loss CSV and plot, and a loadable model.

#include "hlsm/training/mlm_trainer.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hlsm/core/error.h"
#include "hlsm/core/png_image.h"
#include "hlsm/language/wordpiece_trainer.h"
#include "hlsm/nn/bert_checkpoint.h"
#include "hlsm/training/loss_curve.h"
#include "hlsm/training/mlm_masking.h"

#include "test_support.h"

namespace hlsm {
namespace {

std::vector<std::string> tiny_corpus() {
  return {"pick up the apple and put it in the fridge",
          "walk to the counter and pick up the knife",
          "put the knife in the sink",
          "turn around and walk to the table",
          "pick up the mug from the table",
          "put the mug in the microwave and turn it on",
          "open the fridge and take out the egg",
          "walk to the stove and put the pan on it",
          "slice the apple with the knife",
          "put the apple slice on the plate"};
}

Vocabulary tiny_vocabulary(int size = 120) {
  WordPieceTrainerOptions options;
  options.vocab_size = size;
  return train_wordpiece(tiny_corpus(), options).vocabulary;
}

BertConfig tiny_config(const Vocabulary& vocabulary) {
  BertConfig config;
  config.vocab_size = vocabulary.size();
  config.hidden_size = 32;
  config.num_hidden_layers = 2;
  config.num_attention_heads = 2;
  config.intermediate_size = 64;
  config.max_position_embeddings = 16;
  return config;
}

MlmTrainerOptions tiny_options() {
  MlmTrainerOptions options;
  options.batch_size = 4;
  options.max_length = 16;
  options.seed = 7;
  return options;
}

TEST(MlmMasking, ProportionsFollowBert) {
  const Vocabulary vocabulary = tiny_vocabulary();
  std::mt19937_64 draw(3);
  std::uniform_int_distribution<std::int64_t> token(5, vocabulary.size() - 1);
  const std::int64_t rows = 2000;
  const std::int64_t length = 50;
  torch::Tensor ids = torch::zeros({rows, length}, torch::kLong);
  torch::Tensor mask = torch::zeros({rows, length}, torch::kLong);
  for (std::int64_t r = 0; r < rows; ++r) {
    const std::int64_t used = 10 + r % 40;  // [CLS] pieces [SEP] then padding
    ids[r][0] = vocabulary.cls_id();
    for (std::int64_t t = 1; t < used - 1; ++t) {
      ids[r][t] = token(draw);
    }
    ids[r][used - 1] = vocabulary.sep_id();
    mask.index_put_({r, torch::indexing::Slice(0, used)}, 1);
  }
  std::mt19937_64 rng(11);
  const MaskedBatch batch = mask_tokens(ids, mask, vocabulary, rng);
  const torch::Tensor candidates =
      (mask == 1) & (ids != vocabulary.cls_id()) & (ids != vocabulary.sep_id());
  const torch::Tensor chosen = batch.labels != kIgnoreLabel;
  // Only non-special real tokens are chosen, and their labels are the originals.
  EXPECT_EQ((chosen & ~candidates).sum().item<std::int64_t>(), 0);
  EXPECT_TRUE(batch.labels.masked_select(chosen).equal(ids.masked_select(chosen)));
  const double n_candidates = candidates.sum().item<double>();
  const double n_chosen = chosen.sum().item<double>();
  const double n_mask = (chosen & (batch.input_ids == vocabulary.mask_id())).sum().item<double>();
  const double n_kept = (chosen & (batch.input_ids == ids)).sum().item<double>();
  const double n_random = n_chosen - n_mask - n_kept;
  // ~55,000 candidates: the fractions are within a few standard errors of BERT's.
  EXPECT_NEAR(n_chosen / n_candidates, 0.15, 0.01);
  EXPECT_NEAR(n_mask / n_chosen, 0.80, 0.02);
  EXPECT_NEAR(n_random / n_chosen, 0.10, 0.02);
  EXPECT_NEAR(n_kept / n_chosen, 0.10, 0.02);
  // Unchosen tokens are untouched; the same seed gives the same batch.
  EXPECT_TRUE(batch.input_ids.masked_select(~chosen).equal(ids.masked_select(~chosen)));
  std::mt19937_64 again(11);
  EXPECT_TRUE(mask_tokens(ids, mask, vocabulary, again).input_ids.equal(batch.input_ids));
}

TEST(MlmTrainer, LossFallsOnATinyCorpus) {
  torch::set_num_threads(1);
  const Vocabulary vocabulary = tiny_vocabulary();
  MlmTrainerOptions options = tiny_options();
  options.learning_rate = 3e-3;
  MlmTrainer trainer(tiny_config(vocabulary), vocabulary, tiny_corpus(), options);
  std::vector<double> losses;
  losses.reserve(400);
  for (int i = 0; i < 400; ++i) {
    losses.push_back(trainer.step().loss);
  }
  double first = 0.0;
  double last = 0.0;
  for (int i = 0; i < 20; ++i) {
    first += losses[i] / 20;
    last += losses[losses.size() - 1 - i] / 20;
  }
  // Starts near ln(vocabulary) and, learning ten sentences, falls by at least 40% (it
  // reaches about 2.05 from 4.29: a masked word is often ambiguous in its sentence).
  EXPECT_NEAR(first, std::log(vocabulary.size()), 1.0);
  EXPECT_LT(last, 0.6 * first) << "first 20 steps " << first << ", last 20 " << last;
}

TEST(MlmTrainer, ResumeMatchesAStraightRun) {
  torch::set_num_threads(1);
  const Vocabulary vocabulary = tiny_vocabulary();
  const testing::TempDir dir;
  MlmTrainer straight(tiny_config(vocabulary), vocabulary, tiny_corpus(), tiny_options());
  for (int i = 0; i < 6; ++i) {
    straight.step();
  }
  {
    MlmTrainer first(tiny_config(vocabulary), vocabulary, tiny_corpus(), tiny_options());
    for (int i = 0; i < 3; ++i) {
      first.step();
    }
    first.save_checkpoint(dir.path() / "checkpoint.safetensors");
  }
  MlmTrainer resumed(tiny_config(vocabulary), vocabulary, tiny_corpus(), tiny_options());
  resumed.load_checkpoint(dir.path() / "checkpoint.safetensors");
  EXPECT_EQ(resumed.steps_done(), 3);
  for (int i = 0; i < 3; ++i) {
    resumed.step();
  }
  ASSERT_EQ(straight.named_parameters().size(), resumed.named_parameters().size());
  for (std::size_t i = 0; i < straight.named_parameters().size(); ++i) {
    const auto& [name, a] = straight.named_parameters()[i];
    const torch::Tensor& b = resumed.named_parameters()[i].second;
    EXPECT_LE((a - b).abs().max().item<double>(), 1e-6) << name;
  }
}

TEST(MlmTrainer, RefusesACheckpointOfAnotherVocabulary) {
  const Vocabulary small = tiny_vocabulary(60);
  const Vocabulary large = tiny_vocabulary(120);
  ASSERT_NE(small.size(), large.size());
  const testing::TempDir dir;
  const auto path = dir.path() / "checkpoint.safetensors";
  MlmTrainer(tiny_config(small), small, tiny_corpus(), tiny_options()).save_checkpoint(path);
  MlmTrainer other(tiny_config(large), large, tiny_corpus(), tiny_options());
  try {
    other.load_checkpoint(path);
    FAIL() << "a checkpoint of another vocabulary size was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("bert.embeddings.word_embeddings.weight"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(other.steps_done(), 0);
}

TEST(MlmTrainer, SavedModelLoadsAsABertDirectory) {
  const Vocabulary vocabulary = tiny_vocabulary();
  const testing::TempDir dir;
  MlmTrainer trainer(tiny_config(vocabulary), vocabulary, tiny_corpus(), tiny_options());
  trainer.step();
  trainer.save_model(dir.path() / "model.safetensors");
  write_bert_config_json(dir.path() / "config.json", tiny_config(vocabulary));
  vocabulary.save(dir.path() / "vocab.txt");
  const BertDirectory loaded = load_bert_directory(dir.path());
  EXPECT_TRUE(loaded.encoder->embeddings->word_embeddings->weight.equal(
      trainer.encoder()->embeddings->word_embeddings->weight));
}

TEST(LossCurve, CsvAndPlotAreWritten) {
  const testing::TempDir dir;
  const std::vector<LossPoint> points = {
      {1, 7.5, 30.0, 0.3}, {2, 6.0, 31.0, 0.6}, {3, 4.25, 32.5, 0.9}};
  write_loss_csv(dir.path() / "loss.csv", points);
  const std::vector<LossPoint> read = read_loss_csv(dir.path() / "loss.csv");
  ASSERT_EQ(read.size(), points.size());
  EXPECT_EQ(read[2].step, 3);
  EXPECT_DOUBLE_EQ(read[2].loss, 4.25);
  EXPECT_DOUBLE_EQ(read[1].examples_per_second, 31.0);
  write_loss_png(dir.path() / "loss.png", points, 200, 100);
  int width = 0;
  int height = 0;
  const auto rgb = read_png_rgb(dir.path() / "loss.png", &width, &height);
  EXPECT_EQ(width, 200);
  EXPECT_EQ(height, 100);
  int blue = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    blue += rgb[i] == 30 && rgb[i + 1] == 80 && rgb[i + 2] == 200;
  }
  EXPECT_GT(blue, 50);  // the curve is drawn
}

}  // namespace
}  // namespace hlsm
