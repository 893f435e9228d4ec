#pragma once
// A BERT encoder (Devlin et al. 2019) in LibTorch, post-LN exactly as bert-base-uncased, with
// its parameters named as HuggingFace's BertModel names them (without the "bert." prefix),
// so that bert_checkpoint.h loads bert-base-uncased's model.safetensors; and BERT's masked
// language model head, for pretraining on ALFRED's text.

#include <cstdint>

#include <torch/torch.h>

#include "hlsm/nn/bert_config.h"

namespace hlsm {

// The encoder's outputs: every token's final hidden state [B, T, H] and the [CLS] (first)
// token's [B, H], which HLSM projects to its 128-wide goal vector.
struct BertEncoding {
  torch::Tensor hidden;
  torch::Tensor cls;
};

// Word + position + token-type embeddings, then LayerNorm and dropout.
class BertEmbeddingsImpl : public torch::nn::Module {
 public:
  explicit BertEmbeddingsImpl(const BertConfig& config);
  // input_ids and token_type_ids: [B, T] int64, T at most max_position_embeddings.
  torch::Tensor forward(const torch::Tensor& input_ids, const torch::Tensor& token_type_ids);

  torch::nn::Embedding word_embeddings{nullptr};
  torch::nn::Embedding position_embeddings{nullptr};
  torch::nn::Embedding token_type_embeddings{nullptr};
  torch::nn::LayerNorm layer_norm{nullptr};
  torch::nn::Dropout dropout{nullptr};
};
TORCH_MODULE(BertEmbeddings);

// Multi-head scaled dot-product self-attention ("attention.self": query, key, value).
class BertSelfAttentionImpl : public torch::nn::Module {
 public:
  explicit BertSelfAttentionImpl(const BertConfig& config);
  // x: [B, T, H]; additive_mask: [B, 1, 1, T] (0 where attended, a huge negative where not),
  // or undefined to attend to every token.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& additive_mask);

  torch::nn::Linear query{nullptr};
  torch::nn::Linear key{nullptr};
  torch::nn::Linear value{nullptr};
  torch::nn::Dropout dropout{nullptr};
  std::int64_t heads = 0;
};
TORCH_MODULE(BertSelfAttention);

// Dense, dropout, then LayerNorm of the sum with the residual: "attention.output" and
// "output" of a BERT layer (in_features the width of what the dense reads).
class BertResidualOutputImpl : public torch::nn::Module {
 public:
  BertResidualOutputImpl(const BertConfig& config, std::int64_t in_features);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& residual);

  torch::nn::Linear dense{nullptr};
  torch::nn::LayerNorm layer_norm{nullptr};
  torch::nn::Dropout dropout{nullptr};
};
TORCH_MODULE(BertResidualOutput);

// One post-LN transformer layer: "attention" (self, output), "intermediate" (dense, then the
// erf GELU) and "output".
class BertLayerImpl : public torch::nn::Module {
 public:
  explicit BertLayerImpl(const BertConfig& config);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& additive_mask);

  BertSelfAttention self_attention{nullptr};
  BertResidualOutput attention_output{nullptr};
  torch::nn::Linear intermediate{nullptr};
  BertResidualOutput output{nullptr};
};
TORCH_MODULE(BertLayer);

// The encoder: "embeddings", then "encoder.layer.<i>" for each layer.
class BertEncoderImpl : public torch::nn::Module {
 public:
  explicit BertEncoderImpl(const BertConfig& config);

  // input_ids: [B, T] int64 ([CLS] first). attention_mask: [B, T], 1 for real tokens and 0
  // for padding, which no token then attends to; undefined: every token attended (so
  // padding changes the result). token_type_ids: [B, T], undefined for all 0. Throws
  // hlsm::Error for a bad shape or a T over max_position_embeddings.
  BertEncoding forward(const torch::Tensor& input_ids, const torch::Tensor& attention_mask = {},
                       const torch::Tensor& token_type_ids = {});

  const BertConfig& config() const { return config_; }
  // The word embedding matrix [vocab_size, H], which the MLM head's decoder shares.
  const torch::Tensor& word_embedding_weight() const { return embeddings->word_embeddings->weight; }

  BertEmbeddings embeddings{nullptr};
  torch::nn::ModuleList layers{nullptr};

 private:
  BertConfig config_;
};
TORCH_MODULE(BertEncoder);

// The additive attention mask [B, 1, 1, T] of a 0/1 mask [B, T]: 0 where 1, the lowest
// float where 0, so a padded key's softmax weight is exactly 0.
torch::Tensor additive_attention_mask(const torch::Tensor& attention_mask);

// BERT's masked language model head ("cls.predictions"): "transform" (dense, erf GELU,
// LayerNorm), then the decoder, tied to the encoder's word embeddings, plus "bias".
class BertMlmHeadImpl : public torch::nn::Module {
 public:
  // Shares `encoder`'s word embedding tensor (not registered here, so an optimiser over both
  // modules' parameters sees it once).
  explicit BertMlmHeadImpl(const BertEncoder& encoder);
  // hidden: [B, T, H] -> logits [B, T, vocab_size].
  torch::Tensor forward(const torch::Tensor& hidden);

  torch::nn::Linear dense{nullptr};
  torch::nn::LayerNorm layer_norm{nullptr};
  torch::Tensor bias;

 private:
  torch::Tensor decoder_weight_;
};
TORCH_MODULE(BertMlmHead);

// The number of scalars in `module`'s parameters.
std::int64_t parameter_count(const torch::nn::Module& module);

// The label of a token the MLM loss ignores (HuggingFace's -100).
inline constexpr std::int64_t kIgnoreLabel = -100;
// Mean cross-entropy of logits [B, T, V] against labels [B, T], ignoring kIgnoreLabel.
torch::Tensor masked_lm_loss(const torch::Tensor& logits, const torch::Tensor& labels);

}  // namespace hlsm
