#include "hlsm/nn/bert_encoder.h"

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "hlsm/core/error.h"

namespace hlsm {
namespace {

namespace F = torch::nn::functional;

torch::nn::LayerNorm make_layer_norm(const BertConfig& config) {
  return torch::nn::LayerNorm(
      torch::nn::LayerNormOptions({config.hidden_size}).eps(config.layer_norm_eps));
}

// BERT's initialisation: weights N(0, 0.02), biases 0, LayerNorm 1 and 0.
void init_bert_weights(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  for (auto& item : module.named_parameters()) {
    const std::string& name = item.key();
    torch::Tensor& param = item.value();
    const bool is_norm = name.find("LayerNorm") != std::string::npos;
    const bool is_bias = name.size() >= 4 && name.compare(name.size() - 4, 4, "bias") == 0;
    if (is_bias) {
      param.zero_();
    } else if (is_norm) {
      param.fill_(1.0);
    } else {
      param.normal_(0.0, 0.02);
    }
  }
}

// A parent module with no parameters of its own, giving its children's names a prefix
// ("encoder", "attention", "transform") as HuggingFace's module tree does.
std::shared_ptr<torch::nn::Module> name_scope(torch::nn::Module& parent, const std::string& name) {
  return parent.register_module(name, std::make_shared<torch::nn::Module>());
}

}  // namespace

BertEmbeddingsImpl::BertEmbeddingsImpl(const BertConfig& config) {
  word_embeddings = register_module("word_embeddings",
                                    torch::nn::Embedding(config.vocab_size, config.hidden_size));
  position_embeddings =
      register_module("position_embeddings",
                      torch::nn::Embedding(config.max_position_embeddings, config.hidden_size));
  token_type_embeddings = register_module(
      "token_type_embeddings", torch::nn::Embedding(config.type_vocab_size, config.hidden_size));
  layer_norm = register_module("LayerNorm", make_layer_norm(config));
  dropout = register_module("dropout", torch::nn::Dropout(config.hidden_dropout));
}

torch::Tensor BertEmbeddingsImpl::forward(const torch::Tensor& input_ids,
                                          const torch::Tensor& token_type_ids) {
  const auto positions =
      torch::arange(input_ids.size(1), input_ids.options().dtype(torch::kLong)).unsqueeze(0);
  const auto sum = word_embeddings(input_ids) + position_embeddings(positions) +
                   token_type_embeddings(token_type_ids);
  return dropout(layer_norm(sum));
}

BertSelfAttentionImpl::BertSelfAttentionImpl(const BertConfig& config)
    : heads(config.num_attention_heads) {
  const auto h = config.hidden_size;
  query = register_module("query", torch::nn::Linear(h, h));
  key = register_module("key", torch::nn::Linear(h, h));
  value = register_module("value", torch::nn::Linear(h, h));
  dropout = register_module("dropout", torch::nn::Dropout(config.hidden_dropout));
}

torch::Tensor BertSelfAttentionImpl::forward(const torch::Tensor& x,
                                             const torch::Tensor& additive_mask) {
  const auto batch = x.size(0);
  const auto length = x.size(1);
  const auto head_size = x.size(2) / heads;
  // [B, T, H] -> [B, heads, T, head_size]
  const auto split = [&](const torch::Tensor& t) {
    return t.view({batch, length, heads, head_size}).transpose(1, 2);
  };
  const auto q = split(query(x));
  const auto k = split(key(x));
  const auto v = split(value(x));
  auto scores = torch::matmul(q, k.transpose(-1, -2)) / std::sqrt(static_cast<double>(head_size));
  if (additive_mask.defined()) {
    scores = scores + additive_mask;
  }
  const auto probs = dropout(torch::softmax(scores, -1));
  return torch::matmul(probs, v).transpose(1, 2).reshape({batch, length, heads * head_size});
}

BertResidualOutputImpl::BertResidualOutputImpl(const BertConfig& config, std::int64_t in_features) {
  dense = register_module("dense", torch::nn::Linear(in_features, config.hidden_size));
  layer_norm = register_module("LayerNorm", make_layer_norm(config));
  dropout = register_module("dropout", torch::nn::Dropout(config.hidden_dropout));
}

torch::Tensor BertResidualOutputImpl::forward(const torch::Tensor& x,
                                              const torch::Tensor& residual) {
  return layer_norm(dropout(dense(x)) + residual);
}

BertLayerImpl::BertLayerImpl(const BertConfig& config) {
  const auto attention = name_scope(*this, "attention");
  self_attention = attention->register_module("self", BertSelfAttention(config));
  attention_output =
      attention->register_module("output", BertResidualOutput(config, config.hidden_size));
  intermediate = name_scope(*this, "intermediate")
                     ->register_module(
                         "dense", torch::nn::Linear(config.hidden_size, config.intermediate_size));
  output = register_module("output", BertResidualOutput(config, config.intermediate_size));
}

torch::Tensor BertLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& additive_mask) {
  const auto attended = attention_output(self_attention(x, additive_mask), x);
  // torch::gelu's default is the exact (erf) form, as BERT's "gelu".
  return output(torch::gelu(intermediate(attended)), attended);
}

BertEncoderImpl::BertEncoderImpl(const BertConfig& config) : config_(config) {
  config_.validate();
  embeddings = register_module("embeddings", BertEmbeddings(config));
  layers = name_scope(*this, "encoder")->register_module("layer", torch::nn::ModuleList());
  for (std::int64_t i = 0; i < config.num_hidden_layers; ++i) {
    layers->push_back(BertLayer(config));
  }
  init_bert_weights(*this);
}

BertEncoding BertEncoderImpl::forward(const torch::Tensor& input_ids,
                                      const torch::Tensor& attention_mask,
                                      const torch::Tensor& token_type_ids) {
  if (input_ids.dim() != 2 || input_ids.size(1) == 0) {
    throw Error("BertEncoder: input_ids must be [B, T] with T > 0, not " +
                std::to_string(input_ids.dim()) + "-dimensional");
  }
  if (input_ids.size(1) > config_.max_position_embeddings) {
    throw Error("BertEncoder: " + std::to_string(input_ids.size(1)) + " tokens exceed the " +
                std::to_string(config_.max_position_embeddings) + " positions");
  }
  for (const auto* t : {&attention_mask, &token_type_ids}) {
    if (t->defined() && t->sizes() != input_ids.sizes()) {
      throw Error("BertEncoder: attention_mask and token_type_ids must be shaped as input_ids");
    }
  }
  const auto types = token_type_ids.defined() ? token_type_ids : torch::zeros_like(input_ids);
  // The original HLSM passes no attention mask to BERT, so its goal tokens attend to the
  // [PAD]s after them and the encoding depends on the padded length: a bug fixed here.
  const auto mask =
      attention_mask.defined() ? additive_attention_mask(attention_mask) : torch::Tensor();
  auto hidden = embeddings(input_ids, types);
  for (const auto& layer : *layers) {
    hidden = layer->as<BertLayer>()->forward(hidden, mask);
  }
  return {hidden, hidden.select(1, 0)};
}

torch::Tensor additive_attention_mask(const torch::Tensor& attention_mask) {
  const auto keep = attention_mask.to(torch::kFloat).unsqueeze(1).unsqueeze(2);
  return (1.0 - keep) * std::numeric_limits<float>::lowest();
}

BertMlmHeadImpl::BertMlmHeadImpl(const BertEncoder& encoder)
    : decoder_weight_(encoder->word_embedding_weight()) {
  const auto& config = encoder->config();
  const auto transform = name_scope(*this, "transform");
  dense = transform->register_module("dense",
                                     torch::nn::Linear(config.hidden_size, config.hidden_size));
  layer_norm = transform->register_module("LayerNorm", make_layer_norm(config));
  bias = register_parameter("bias", torch::zeros({config.vocab_size}));
  init_bert_weights(*this);
}

torch::Tensor BertMlmHeadImpl::forward(const torch::Tensor& hidden) {
  const auto transformed = layer_norm(torch::gelu(dense(hidden)));
  return torch::matmul(transformed, decoder_weight_.t()) + bias;
}

std::int64_t parameter_count(const torch::nn::Module& module) {
  std::int64_t count = 0;
  for (const auto& param : module.parameters()) {
    count += param.numel();
  }
  return count;
}

torch::Tensor masked_lm_loss(const torch::Tensor& logits, const torch::Tensor& labels) {
  return F::cross_entropy(logits.reshape({-1, logits.size(-1)}), labels.reshape({-1}),
                          F::CrossEntropyFuncOptions().ignore_index(kIgnoreLabel));
}

}  // namespace hlsm
