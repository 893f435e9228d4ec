#include "hlsm/nn/bert_checkpoint.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/error.h"
#include "hlsm/core/safetensors.h"

#include "nn/bert_fixtures.h"
#include "test_support.h"

namespace hlsm {
namespace {

using testing::max_abs_diff;
using testing::TempDir;
using testing::tiny_bert_config;
using BertCheckpointTest = testing::TorchTest;

// HuggingFace's config.json of the tiny configuration.
std::string tiny_config_json(int vocab_size = 30) {
  return R"({"architectures": ["BertForMaskedLM"], "model_type": "bert", "hidden_act": "gelu",
  "vocab_size": )" +
         std::to_string(vocab_size) + R"(, "hidden_size": 16, "num_hidden_layers": 2,
  "num_attention_heads": 2, "intermediate_size": 32, "max_position_embeddings": 16,
  "type_vocab_size": 2, "layer_norm_eps": 1e-12, "hidden_dropout_prob": 0.1,
  "attention_probs_dropout_prob": 0.1, "pad_token_id": 0})";
}

// The five special tokens and words up to `size` tokens.
std::string tiny_vocab_text(int size = 30) {
  std::string text = "[PAD]\n[UNK]\n[CLS]\n[SEP]\n[MASK]\n";
  for (int i = 5; i < size; ++i) {
    text += "word" + std::to_string(i) + "\n";
  }
  return text;
}

// The module's parameters as float vectors named `prefix` + name (HuggingFace's names),
// plus `extra` tensors a real checkpoint holds beside them (the pooler).
struct NamedValues {
  std::vector<std::string> names;
  std::vector<std::vector<std::int64_t>> shapes;
  std::vector<std::vector<float>> values;

  void add(const std::string& name, const torch::Tensor& t) {
    const auto c = t.detach().contiguous();
    names.push_back(name);
    shapes.emplace_back(c.sizes().begin(), c.sizes().end());
    values.emplace_back(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  std::vector<SafeTensor> views(const std::string& skip = "") const {
    std::vector<SafeTensor> out;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] != skip) {
        out.push_back(tensor_view(names[i], shapes[i], values[i]));
      }
    }
    return out;
  }
};

NamedValues hf_tensors(BertEncoder& encoder, BertMlmHead& head) {
  NamedValues named;
  for (const auto& item : encoder->named_parameters()) {
    named.add("bert." + item.key(), item.value());
  }
  for (const auto& item : head->named_parameters()) {
    named.add("cls.predictions." + item.key(), item.value());
  }
  named.add("bert.pooler.dense.weight", torch::randn({16, 16}));
  named.add("bert.pooler.dense.bias", torch::randn({16}));
  return named;
}

// A BERT directory of `encoder`'s weights in `dir`.
void write_directory(const TempDir& dir, const NamedValues& named, const std::string& skip = "") {
  dir.write("config.json", tiny_config_json());
  dir.write("vocab.txt", tiny_vocab_text());
  write_safetensors(dir.path() / "model.safetensors", named.views(skip));
}

torch::Tensor sample_ids() {
  return torch::tensor({2, 7, 8, 9, 3, 0, 2, 10, 11, 12, 13, 3}, torch::kLong).view({2, 6});
}

TEST_F(BertCheckpointTest, DirectoryLoadsTheWrittenWeights) {
  BertEncoder original(tiny_bert_config());
  BertMlmHead original_head(original);
  original->eval();
  TempDir dir;
  write_directory(dir, hf_tensors(original, original_head));

  BertDirectory loaded = load_bert_directory(dir.path());
  EXPECT_EQ(loaded.config.hidden_size, 16);
  EXPECT_EQ(loaded.vocabulary.size(), 30);
  EXPECT_FALSE(loaded.encoder->is_training());
  const auto ids = sample_ids();
  const auto mask = ids.ne(0);
  torch::NoGradGuard no_grad;
  const auto expected = original(ids, mask);
  const auto actual = loaded.encoder(ids, mask);
  EXPECT_EQ(max_abs_diff(actual.hidden, expected.hidden), 0.0);
  EXPECT_EQ(max_abs_diff(actual.cls, expected.cls), 0.0);

  BertMlmHead head(loaded.encoder);
  load_bert_mlm_head(head, SafeTensorsFile::load(dir.path() / "model.safetensors"));
  EXPECT_EQ(max_abs_diff(head(actual.hidden), original_head(expected.hidden)), 0.0);
}

// BertModel's names (no "bert." prefix) and the original checkpoints' gamma/beta load too.
TEST_F(BertCheckpointTest, AcceptsUnprefixedAndLegacyNames) {
  BertEncoder original(tiny_bert_config());
  original->eval();
  NamedValues named;
  for (const auto& item : original->named_parameters()) {
    std::string name = item.key();
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"LayerNorm.weight", "LayerNorm.gamma"},
          {"LayerNorm.bias", "LayerNorm.beta"}}) {
      if (const auto at = name.find(from); at != std::string::npos) {
        name.replace(at, from.size(), to);
      }
    }
    named.add(name, item.value());
  }
  TempDir dir;
  write_safetensors(dir.path() / "model.safetensors", named.views());
  BertEncoder loaded(tiny_bert_config());
  loaded->eval();
  load_bert_safetensors(loaded, dir.path() / "model.safetensors");
  const auto ids = sample_ids();
  torch::NoGradGuard no_grad;
  EXPECT_EQ(max_abs_diff(loaded(ids).hidden, original(ids).hidden), 0.0);
}

// The error's message, or "" if `load` did not throw DataError.
template <typename F>
std::string data_error(F load) {
  try {
    load();
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST_F(BertCheckpointTest, TruncatedFileNamesTheTensor) {
  BertEncoder original(tiny_bert_config());
  BertMlmHead head(original);
  TempDir dir;
  const NamedValues named = hf_tensors(original, head);
  write_directory(dir, named);
  const auto path = dir.path() / "model.safetensors";
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);
  const std::string message = data_error([&] { load_bert_directory(dir.path()); });
  EXPECT_NE(message.find("model.safetensors"), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  // The tensor whose bytes the file cuts short (the last in the file's layout).
  bool names_a_tensor = false;
  for (const auto& name : named.names) {
    names_a_tensor |= message.find("'" + name + ".data_offsets'") != std::string::npos;
  }
  EXPECT_TRUE(names_a_tensor) << message;
}

TEST_F(BertCheckpointTest, MissingTensorIsNamed) {
  BertEncoder original(tiny_bert_config());
  BertMlmHead head(original);
  TempDir dir;
  const std::string missing = "bert.encoder.layer.1.attention.self.key.weight";
  write_directory(dir, hf_tensors(original, head), missing);
  const std::string message = data_error([&] { load_bert_directory(dir.path()); });
  EXPECT_NE(message.find(missing), std::string::npos) << message;
  EXPECT_NE(message.find("missing tensor"), std::string::npos) << message;
}

TEST_F(BertCheckpointTest, WrongShapeNamesTheTensorAndBothShapes) {
  BertEncoder original(tiny_bert_config());
  BertMlmHead head(original);
  NamedValues named = hf_tensors(original, head);
  const std::string name = "bert.encoder.layer.0.intermediate.dense.weight";
  for (std::size_t i = 0; i < named.names.size(); ++i) {
    if (named.names[i] == name) {
      named.shapes[i] = {16, 32};  // transposed: [32, 16] expected
    }
  }
  TempDir dir;
  write_directory(dir, named);
  const std::string message = data_error([&] { load_bert_directory(dir.path()); });
  EXPECT_NE(message.find(name), std::string::npos) << message;
  EXPECT_NE(message.find("16"), std::string::npos) << message;
  EXPECT_NE(message.find("32"), std::string::npos) << message;
}

TEST_F(BertCheckpointTest, VocabularyMustMatchTheConfig) {
  BertEncoder original(tiny_bert_config());
  BertMlmHead head(original);
  TempDir dir;
  write_directory(dir, hf_tensors(original, head));
  dir.write("vocab.txt", tiny_vocab_text(29));
  const std::string message = data_error([&] { load_bert_directory(dir.path()); });
  EXPECT_NE(message.find("vocab.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("29"), std::string::npos) << message;

  std::filesystem::remove(dir.path() / "vocab.txt");
  EXPECT_NE(data_error([&] { load_bert_directory(dir.path()); }).find("vocab.txt"),
            std::string::npos);
}

TEST_F(BertCheckpointTest, ConfigJsonFieldsAndErrors) {
  TempDir dir;
  const auto config = BertConfig::from_json_file(dir.write("config.json", tiny_config_json()));
  EXPECT_EQ(config.vocab_size, 30);
  EXPECT_EQ(config.num_hidden_layers, 2);
  EXPECT_EQ(config.intermediate_size, 32);
  EXPECT_DOUBLE_EQ(config.hidden_dropout, 0.1);

  const auto error_of = [&](const std::string& json) {
    return data_error([&] { BertConfig::from_json_file(dir.write("bad.json", json)); });
  };
  EXPECT_NE(error_of(R"({"hidden_size": 16})").find("'vocab_size': missing"), std::string::npos);
  std::string text = tiny_config_json();
  text.replace(text.find("\"hidden_size\": 16"), 17, "\"hidden_size\": \"16\"");
  EXPECT_NE(error_of(text).find("'hidden_size': not an integer"), std::string::npos);
  text = tiny_config_json();
  text.replace(text.find("\"num_attention_heads\": 2"), 24, "\"num_attention_heads\": 3");
  EXPECT_NE(error_of(text).find("'num_attention_heads'"), std::string::npos);
  EXPECT_NE(error_of(text).find("bad.json"), std::string::npos);
  text = tiny_config_json();
  text.replace(text.find("\"gelu\""), 6, "\"relu\"");
  EXPECT_NE(error_of(text).find("'hidden_act'"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("not a JSON object"), std::string::npos);
}

TEST(BertConfigTest, CpuSmall) {
  const auto config = BertConfig::cpu_small();
  EXPECT_EQ(config.num_hidden_layers, 4);
  EXPECT_EQ(config.hidden_size, 256);
  EXPECT_EQ(config.num_attention_heads, 4);
  EXPECT_EQ(config.intermediate_size, 1024);
  EXPECT_EQ(config.max_position_embeddings, 64);
  EXPECT_NO_THROW(config.validate());
}

}  // namespace
}  // namespace hlsm
