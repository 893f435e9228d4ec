#pragma once
// The shape of a BERT-style encoder, as HuggingFace's config.json names it. No LibTorch
// here, so code that only reads a configuration compiles quickly.

#include <cstdint>
#include <filesystem>
#include <string>

namespace hlsm {

struct BertConfig {
  std::int64_t vocab_size = 30522;
  std::int64_t hidden_size = 768;
  std::int64_t num_hidden_layers = 12;
  std::int64_t num_attention_heads = 12;
  std::int64_t intermediate_size = 3072;
  std::int64_t max_position_embeddings = 512;
  std::int64_t type_vocab_size = 2;
  double layer_norm_eps = 1e-12;
  // HuggingFace's hidden_dropout_prob; used for the attention probabilities as well.
  double hidden_dropout = 0.1;

  // bert-base-uncased (the defaults above).
  static BertConfig bert_base();
  // The CPU-sized encoder: 4 layers of width 256, 4 heads, feed-forward 1024, 64 positions
  // (the goal is at most 50 tokens), over the project's 2,000-piece vocabulary.
  static BertConfig cpu_small();

  // Reads HuggingFace's config.json: the fields above (hidden_dropout from
  // hidden_dropout_prob), each required except type_vocab_size, layer_norm_eps and
  // hidden_dropout_prob, which default as bert-base-uncased. Throws DataError naming the file
  // and the field when one is missing, of the wrong type, or out of range; a
  // hidden_act other than "gelu" is refused the same way.
  static BertConfig from_json_file(const std::filesystem::path& path);

  // Throws DataError naming `file` and the first bad field: sizes must be positive, the
  // width a multiple of the heads, the dropout in [0, 1).
  void validate(const std::string& file = "") const;
};

// Writes HuggingFace's config.json for `config` (model_type "bert", hidden_act "gelu"),
// atomically, so that BertConfig::from_json_file reads it back.
void write_bert_config_json(const std::filesystem::path& path, const BertConfig& config);

}  // namespace hlsm
