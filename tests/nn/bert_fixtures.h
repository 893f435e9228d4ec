#pragma once
// Shared set-up of the nn tests: one thread and a fixed seed (determinism), and the tiny
// BERT and subgoal model configurations the tests build.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hlsm/nn/bert_config.h"
#include "hlsm/nn/subgoal_model.h"

namespace hlsm::testing {

// Every nn test runs single-threaded from seed 0, so its figures repeat exactly.
class TorchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    torch::manual_seed(0);
  }
};

// Hidden 16, 2 layers, 2 heads, vocabulary 30, 16 positions: fast enough for every test.
inline BertConfig tiny_bert_config() {
  BertConfig config;
  config.vocab_size = 30;
  config.hidden_size = 16;
  config.num_hidden_layers = 2;
  config.num_attention_heads = 2;
  config.intermediate_size = 32;
  config.max_position_embeddings = 16;
  return config;
}

// The subgoal model at width 32 (4 heads, feed-forward 32, LingUNet 8/4), without dropout,
// over a `language_width` encoder: small enough to fit a few rollouts in seconds.
inline SubgoalModelConfig tiny_subgoal_config(std::int64_t language_width = 16) {
  SubgoalModelConfig config;
  config.language_width = language_width;
  config.width = 32;
  config.history_heads = 4;
  config.history_feedforward = 32;
  config.dropout = 0.0;
  config.lingunet.hidden = 8;
  config.lingunet.bottleneck = 4;
  config.lingunet.dropout = 0.0;
  return config;
}

// The maximum absolute difference of two tensors.
inline double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

}  // namespace hlsm::testing
