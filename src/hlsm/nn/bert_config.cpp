#include "hlsm/nn/bert_config.h"

#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"

namespace hlsm {
namespace {

using Json = nlohmann::json;

// `json[field]` as a positive integer; `required` false: `fallback` when absent.
std::int64_t read_size(const Json& json, const char* field, const std::string& file, bool required,
                       std::int64_t fallback) {
  const auto it = json.find(field);
  if (it == json.end()) {
    if (required) {
      throw DataError(file, field, "missing");
    }
    return fallback;
  }
  if (!it->is_number_integer()) {
    throw DataError(file, field, "not an integer: " + it->dump());
  }
  return it->get<std::int64_t>();
}

// `json[field]` as a number, `fallback` when absent.
double read_number(const Json& json, const char* field, const std::string& file, double fallback) {
  const auto it = json.find(field);
  if (it == json.end()) {
    return fallback;
  }
  if (!it->is_number()) {
    throw DataError(file, field, "not a number: " + it->dump());
  }
  return it->get<double>();
}

}  // namespace

BertConfig BertConfig::bert_base() {
  return BertConfig{};
}

BertConfig BertConfig::cpu_small() {
  BertConfig config;
  config.vocab_size = 2000;
  config.hidden_size = 256;
  config.num_hidden_layers = 4;
  config.num_attention_heads = 4;
  config.intermediate_size = 1024;
  config.max_position_embeddings = 64;
  return config;
}

BertConfig BertConfig::from_json_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw DataError(file, "", "cannot open");
  }
  std::stringstream text;
  text << in.rdbuf();
  Json json;
  try {
    json = Json::parse(text.str());
  } catch (const Json::parse_error& e) {
    throw DataError(file, "", std::string("not JSON: ") + e.what());
  }
  if (!json.is_object()) {
    throw DataError(file, "", "not a JSON object");
  }
  if (const auto act = json.find("hidden_act"); act != json.end() && *act != "gelu") {
    throw DataError(file, "hidden_act",
                    "only \"gelu\" (the erf form) is supported, not " + act->dump());
  }
  const BertConfig base;
  BertConfig config;
  config.vocab_size = read_size(json, "vocab_size", file, true, 0);
  config.hidden_size = read_size(json, "hidden_size", file, true, 0);
  config.num_hidden_layers = read_size(json, "num_hidden_layers", file, true, 0);
  config.num_attention_heads = read_size(json, "num_attention_heads", file, true, 0);
  config.intermediate_size = read_size(json, "intermediate_size", file, true, 0);
  config.max_position_embeddings = read_size(json, "max_position_embeddings", file, true, 0);
  config.type_vocab_size = read_size(json, "type_vocab_size", file, false, base.type_vocab_size);
  config.layer_norm_eps = read_number(json, "layer_norm_eps", file, base.layer_norm_eps);
  config.hidden_dropout = read_number(json, "hidden_dropout_prob", file, base.hidden_dropout);
  config.validate(file);
  return config;
}

void BertConfig::validate(const std::string& file) const {
  const std::pair<const char*, std::int64_t> sizes[] = {
      {"vocab_size", vocab_size},
      {"hidden_size", hidden_size},
      {"num_hidden_layers", num_hidden_layers},
      {"num_attention_heads", num_attention_heads},
      {"intermediate_size", intermediate_size},
      {"max_position_embeddings", max_position_embeddings},
      {"type_vocab_size", type_vocab_size}};
  for (const auto& [field, value] : sizes) {
    if (value <= 0) {
      throw DataError(file, field, "must be positive, not " + std::to_string(value));
    }
  }
  if (hidden_size % num_attention_heads != 0) {
    throw DataError(file, "num_attention_heads",
                    "hidden_size " + std::to_string(hidden_size) + " is not a multiple of " +
                        std::to_string(num_attention_heads) + " heads");
  }
  if (!(layer_norm_eps > 0)) {
    throw DataError(file, "layer_norm_eps", "must be positive");
  }
  if (!(hidden_dropout >= 0 && hidden_dropout < 1)) {
    throw DataError(file, "hidden_dropout_prob", "must be in [0, 1)");
  }
}

void write_bert_config_json(const std::filesystem::path& path, const BertConfig& config) {
  const nlohmann::json json = {{"architectures", {"BertForMaskedLM"}},
                               {"model_type", "bert"},
                               {"hidden_act", "gelu"},
                               {"vocab_size", config.vocab_size},
                               {"hidden_size", config.hidden_size},
                               {"num_hidden_layers", config.num_hidden_layers},
                               {"num_attention_heads", config.num_attention_heads},
                               {"intermediate_size", config.intermediate_size},
                               {"max_position_embeddings", config.max_position_embeddings},
                               {"type_vocab_size", config.type_vocab_size},
                               {"layer_norm_eps", config.layer_norm_eps},
                               {"hidden_dropout_prob", config.hidden_dropout},
                               {"attention_probs_dropout_prob", config.hidden_dropout},
                               {"pad_token_id", 0}};
  write_file_atomically(path, json.dump(2) + "\n");
}

}  // namespace hlsm
