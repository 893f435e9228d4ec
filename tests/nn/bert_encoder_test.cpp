#include "hlsm/nn/bert_encoder.h"

#include <cmath>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/error.h"

#include "nn/bert_fixtures.h"

namespace hlsm {
namespace {

using testing::max_abs_diff;
using testing::tiny_bert_config;
using BertEncoderTest = testing::TorchTest;

// Two sentences of 5 tokens ([CLS] first) and their all-ones mask.
torch::Tensor sample_ids() {
  return torch::tensor({2, 7, 8, 9, 3, 2, 10, 11, 12, 3}, torch::kLong).view({2, 5});
}

TEST_F(BertEncoderTest, OutputShapes) {
  BertEncoder encoder(tiny_bert_config());
  encoder->eval();
  const auto ids = sample_ids();
  const auto out = encoder(ids, torch::ones_like(ids));
  EXPECT_EQ(out.hidden.sizes(), (std::vector<std::int64_t>{2, 5, 16}));
  EXPECT_EQ(out.cls.sizes(), (std::vector<std::int64_t>{2, 16}));
  EXPECT_EQ(max_abs_diff(out.cls, out.hidden.select(1, 0)), 0.0);

  BertMlmHead head(encoder);
  EXPECT_EQ(head(out.hidden).sizes(), (std::vector<std::int64_t>{2, 5, 30}));
}

// Parameter counts (docs/language.md): bert-base-uncased's encoder without its pooler is
// 108,891,648 (HuggingFace's 109,482,240 less the pooler's 590,592).
TEST_F(BertEncoderTest, ParameterCounts) {
  BertEncoder small(BertConfig::cpu_small());
  EXPECT_EQ(parameter_count(*small), 3'688'448);
  EXPECT_EQ(parameter_count(*small->embeddings), 529'408);
  EXPECT_EQ(parameter_count(*BertMlmHead(small)), 68'304);  // the decoder is shared
  EXPECT_EQ(parameter_count(*BertEncoder(BertConfig::bert_base())), 108'891'648);
}

TEST_F(BertEncoderTest, RefusesBadInputs) {
  BertEncoder encoder(tiny_bert_config());
  EXPECT_THROW(encoder(torch::zeros({2, 17}, torch::kLong)), Error);  // over 16 positions
  EXPECT_THROW(encoder(torch::zeros({5}, torch::kLong)), Error);
  EXPECT_THROW(encoder(sample_ids(), torch::ones({2, 4})), Error);
}

// HuggingFace's names, without the "bert." prefix: what load_bert_safetensors looks up.
TEST_F(BertEncoderTest, ParameterNamesAreHuggingFaces) {
  BertEncoder encoder(tiny_bert_config());
  std::set<std::string> names;
  for (const auto& item : encoder->named_parameters()) {
    names.insert(item.key());
  }
  std::set<std::string> expected = {"embeddings.word_embeddings.weight",
                                    "embeddings.position_embeddings.weight",
                                    "embeddings.token_type_embeddings.weight",
                                    "embeddings.LayerNorm.weight", "embeddings.LayerNorm.bias"};
  for (const std::string layer : {"encoder.layer.0.", "encoder.layer.1."}) {
    for (const std::string part :
         {"attention.self.query", "attention.self.key", "attention.self.value",
          "attention.output.dense", "attention.output.LayerNorm", "intermediate.dense",
          "output.dense", "output.LayerNorm"}) {
      expected.insert(layer + part + ".weight");
      expected.insert(layer + part + ".bias");
    }
  }
  EXPECT_EQ(names, expected);

  BertMlmHead head(encoder);
  std::set<std::string> head_names;
  for (const auto& item : head->named_parameters()) {
    head_names.insert(item.key());
  }
  EXPECT_EQ(head_names, (std::set<std::string>{"transform.dense.weight", "transform.dense.bias",
                                               "transform.LayerNorm.weight",
                                               "transform.LayerNorm.bias", "bias"}));
}

// Padding (mask 0) appended to a sentence leaves its tokens' states and [CLS] unchanged;
// without the mask (the original HLSM) it changes them.
TEST_F(BertEncoderTest, AttentionMaskIgnoresPadding) {
  BertEncoder encoder(tiny_bert_config());
  encoder->eval();
  torch::NoGradGuard no_grad;
  const auto ids = sample_ids();
  const auto padded = torch::cat({ids, torch::zeros({2, 4}, torch::kLong)}, 1);
  const auto mask = torch::cat({torch::ones({2, 5}), torch::zeros({2, 4})}, 1);

  const auto short_out = encoder(ids, torch::ones_like(ids));
  const auto padded_out = encoder(padded, mask);
  EXPECT_LT(max_abs_diff(padded_out.hidden.narrow(1, 0, 5), short_out.hidden), 1e-5);
  EXPECT_LT(max_abs_diff(padded_out.cls, short_out.cls), 1e-5);
  // No mask means every token is attended: the same as an all-ones mask.
  EXPECT_LT(max_abs_diff(encoder(ids).cls, short_out.cls), 1e-6);

  const auto unmasked_out = encoder(padded);
  EXPECT_GT(max_abs_diff(unmasked_out.cls, short_out.cls), 1e-3);

  // Sentences of different lengths in one batch: each as if encoded alone.
  const auto ragged_mask = torch::tensor({1, 1, 1, 1, 1, 1, 1, 1, 0, 0}).view({2, 5});
  const auto ragged = encoder(ids, ragged_mask);
  const auto second_alone = encoder(ids.narrow(0, 1, 1).narrow(1, 0, 3));
  EXPECT_LT(max_abs_diff(ragged.cls.narrow(0, 1, 1), second_alone.cls), 1e-5);
}

TEST_F(BertEncoderTest, DropoutOnlyInTraining) {
  BertEncoder encoder(tiny_bert_config());
  const auto ids = sample_ids();
  encoder->eval();
  EXPECT_EQ(max_abs_diff(encoder(ids).cls, encoder(ids).cls), 0.0);
  encoder->train();
  EXPECT_GT(max_abs_diff(encoder(ids).cls, encoder(ids).cls), 0.0);
}

// The MLM head's decoder is the word embedding matrix itself: one tensor, trained once.
TEST_F(BertEncoderTest, MlmDecoderTiedToWordEmbeddings) {
  BertEncoder encoder(tiny_bert_config());
  BertMlmHead head(encoder);
  const auto ids = sample_ids();
  auto labels = torch::full_like(ids, kIgnoreLabel);
  labels.index_put_({0, 2}, 8);
  masked_lm_loss(head(encoder(ids).hidden), labels).backward();
  const auto& weight = encoder->word_embedding_weight();
  ASSERT_TRUE(weight.grad().defined());
  // Word 20 never occurs in the input, so its gradient comes from the decoder alone.
  EXPECT_GT(weight.grad()[20].abs().sum().item<double>(), 0.0);
}

// A handful of masked sentences, overfitted by the tiny encoder and MLM head: the loss
// starts near ln(30) = 3.4 and falls below 0.05 within 100 Adam steps (35 with seed 0).
TEST_F(BertEncoderTest, MlmOverfitsAFewSentences) {
  BertConfig config = tiny_bert_config();
  config.hidden_dropout = 0.0;
  BertEncoder encoder(config);
  BertMlmHead head(encoder);
  // [CLS] w w w w [SEP], ids 5..29 as words; each sentence masks ([MASK] = 4) one word.
  const auto ids = torch::tensor({2, 5, 6,  4,  8,  3, 2, 9,  4,  11, 12, 3,
                                  2, 4, 14, 15, 16, 3, 2, 17, 18, 19, 4,  3},
                                 torch::kLong)
                       .view({4, 6});
  auto labels = torch::full_like(ids, kIgnoreLabel);
  labels.index_put_({0, 3}, 7);
  labels.index_put_({1, 2}, 10);
  labels.index_put_({2, 1}, 13);
  labels.index_put_({3, 4}, 20);

  std::vector<torch::Tensor> params = encoder->parameters();
  for (const auto& p : head->parameters()) {
    params.push_back(p);
  }
  torch::optim::Adam adam(params, torch::optim::AdamOptions(1e-2));
  const double first = masked_lm_loss(head(encoder(ids).hidden), labels).item<double>();
  double loss = first;
  int steps = 0;
  for (; steps < 100 && loss >= 0.05; ++steps) {
    adam.zero_grad();
    const auto l = masked_lm_loss(head(encoder(ids).hidden), labels);
    l.backward();
    adam.step();
    loss = l.item<double>();
  }
  EXPECT_NEAR(first, std::log(30.0), 0.5);
  EXPECT_LT(loss, 0.05) << "after " << steps << " steps";
  std::cout << "MLM loss " << first << " -> " << loss << " in " << steps << " steps\n";
}

}  // namespace
}  // namespace hlsm
