#include "hlsm/nn/bert_checkpoint.h"

#include <string>
#include <utility>
#include <vector>

#include "hlsm/core/error.h"

namespace hlsm {
namespace {

// `name` with its final ".weight"/".bias" of a LayerNorm as ".gamma"/".beta", or "" when
// it is not a LayerNorm's.
std::string legacy_layer_norm_name(const std::string& name) {
  const std::pair<std::string, std::string> renames[] = {{"LayerNorm.weight", "LayerNorm.gamma"},
                                                         {"LayerNorm.bias", "LayerNorm.beta"}};
  for (const auto& [modern, legacy] : renames) {
    if (name.size() >= modern.size() &&
        name.compare(name.size() - modern.size(), modern.size(), modern) == 0) {
      return name.substr(0, name.size() - modern.size()) + legacy;
    }
  }
  return "";
}

// The file's tensor for `name` under any of `prefixes` (and its legacy LayerNorm name);
// throws DataError naming the first candidate when there is none.
const SafeTensor& find_tensor(const SafeTensorsFile& file, const std::string& name,
                              const std::vector<std::string>& prefixes) {
  const std::string legacy = legacy_layer_norm_name(name);
  for (const auto& prefix : prefixes) {
    for (const auto* candidate : {&name, &legacy}) {
      if (!candidate->empty() && file.contains(prefix + *candidate)) {
        return file.at(prefix + *candidate);
      }
    }
  }
  std::string tried;
  for (const auto& prefix : prefixes) {
    tried.append(tried.empty() ? "" : ", ").append(prefix).append(name);
  }
  throw DataError(
      file.file(), prefixes.front() + name,
      "missing tensor (looked for " + tried + (legacy.empty() ? "" : ", with gamma/beta") + ")");
}

// Checks every parameter of `module` against `file`, then copies them all.
void load_parameters(torch::nn::Module& module, const SafeTensorsFile& file,
                     const std::vector<std::string>& prefixes) {
  std::vector<std::pair<torch::Tensor, const SafeTensor*>> pairs;
  for (auto& item : module.named_parameters()) {
    const SafeTensor& tensor = find_tensor(file, item.key(), prefixes);
    const auto sizes = item.value().sizes();
    expect_shape(tensor, std::vector<std::int64_t>(sizes.begin(), sizes.end()), file.file());
    if (tensor.dtype != DType::kF32 && tensor.dtype != DType::kF16 &&
        tensor.dtype != DType::kBF16) {
      throw DataError(file.file(), tensor.name,
                      "dtype " + std::string(dtype_name(tensor.dtype)) + " is not a float type");
    }
    pairs.emplace_back(item.value(), &tensor);
  }
  torch::NoGradGuard no_grad;
  for (auto& [param, tensor] : pairs) {
    std::vector<float> values = tensor_floats(*tensor, file.file());
    param.copy_(torch::from_blob(values.data(), param.sizes(), torch::kFloat));
  }
}

}  // namespace

void load_bert_safetensors(BertEncoder& encoder, const SafeTensorsFile& file) {
  load_parameters(*encoder, file, {"bert.", ""});
}

void load_bert_safetensors(BertEncoder& encoder, const std::filesystem::path& path) {
  load_bert_safetensors(encoder, SafeTensorsFile::load(path));
}

void load_bert_mlm_head(BertMlmHead& head, const SafeTensorsFile& file) {
  load_parameters(*head, file, {"cls.predictions."});
}

std::pair<BertConfig, Vocabulary> read_config_and_vocabulary(const std::filesystem::path& dir,
                                                             const std::string& holds) {
  for (const char* name : {"config.json", "model.safetensors", "vocab.txt"}) {
    if (!std::filesystem::is_regular_file(dir / name)) {
      throw DataError((dir / name).string(), "", "missing (" + holds + ")");
    }
  }
  BertConfig config = BertConfig::from_json_file(dir / "config.json");
  Vocabulary vocabulary = Vocabulary::load(dir / "vocab.txt");
  if (vocabulary.size() != config.vocab_size) {
    throw DataError((dir / "vocab.txt").string(), "",
                    std::to_string(vocabulary.size()) +
                        " tokens, but config.json's vocab_size is " +
                        std::to_string(config.vocab_size));
  }
  return {config, std::move(vocabulary)};
}

BertDirectory load_bert_directory(const std::filesystem::path& dir) {
  auto [config, vocabulary] = read_config_and_vocabulary(
      dir, "a BERT directory needs config.json, model.safetensors and vocab.txt");
  BertEncoder encoder(config);
  load_bert_safetensors(encoder, dir / "model.safetensors");
  encoder->eval();
  return {config, std::move(encoder), std::move(vocabulary)};
}

}  // namespace hlsm
