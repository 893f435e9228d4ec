#pragma once
// Shared set-up of the nn tests: one thread and a fixed seed (determinism), and the tiny
// BERT configuration the tests build.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hlsm/nn/bert_config.h"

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

// The maximum absolute difference of two tensors.
inline double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

}  // namespace hlsm::testing
