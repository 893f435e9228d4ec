#include "hlsm/nn/subgoal_model_file.h"

#include <algorithm>

#include "hlsm/core/error.h"
#include "hlsm/nn/bert_checkpoint.h"

namespace hlsm {

SubgoalModelBundle SubgoalModelBundle::create(BertConfig language_config, Vocabulary vocabulary,
                                              BertEncoder encoder, SubgoalModelConfig config) {
  config.language_width = language_config.hidden_size;
  config.lingunet.context = config.width;
  return {language_config, std::move(vocabulary), std::move(encoder), config, SubgoalModel(config)};
}

NamedTensors SubgoalModelBundle::parameters() const {
  NamedTensors out = prefixed_parameters(*encoder.ptr(), "bert.");
  for (auto& named : prefixed_parameters(*model.ptr(), "subgoal.")) {
    out.push_back(std::move(named));
  }
  return out;
}

std::map<std::string, std::string> SubgoalModelBundle::metadata() const {
  return {{"format", kSubgoalModelFormat},
          {"width", std::to_string(config.width)},
          {"history_layers", std::to_string(config.history_layers)},
          {"history_heads", std::to_string(config.history_heads)},
          {"history_feedforward", std::to_string(config.history_feedforward)},
          {"lingunet_hidden", std::to_string(config.lingunet.hidden)},
          {"lingunet_bottleneck", std::to_string(config.lingunet.bottleneck)},
          {"vocab_size", std::to_string(language_config.vocab_size)}};
}

void SubgoalModelBundle::eval() {
  encoder->eval();
  model->eval();
}

std::pair<torch::Tensor, torch::Tensor> encode_goal(const WordPieceTokenizer& tokenizer,
                                                    const std::string& goal, int max_length) {
  const Encoding encoding = tokenizer.encode(goal, max_length);
  const auto used = static_cast<std::int64_t>(
      std::count(encoding.attention_mask.begin(), encoding.attention_mask.end(), 1));
  std::vector<std::int64_t> ids(encoding.ids.begin(), encoding.ids.begin() + used);
  return {torch::tensor(ids, torch::kLong).unsqueeze(0), torch::ones({1, used}, torch::kLong)};
}

void save_subgoal_model(const std::filesystem::path& dir, const SubgoalModelBundle& bundle) {
  std::filesystem::create_directories(dir);
  write_bert_config_json(dir / "config.json", bundle.language_config);
  bundle.vocabulary.save(dir / "vocab.txt");
  save_parameters(dir / "model.safetensors", bundle.parameters(), bundle.metadata());
}

SubgoalModelBundle load_subgoal_model(const std::filesystem::path& dir) {
  auto [language, vocabulary] = read_config_and_vocabulary(
      dir,
      "a subgoal model directory holds config.json, vocab.txt and model.safetensors, as "
      "`hlsm train subgoals` writes them");
  const SafeTensorsFile file = SafeTensorsFile::load(dir / "model.safetensors");
  const auto format = file.metadata().find("format");
  if (format == file.metadata().end() || format->second != kSubgoalModelFormat) {
    throw DataError(file.file(), "__metadata__.format",
                    std::string("not ") + kSubgoalModelFormat + " (is it a subgoal model?)");
  }
  expect_metadata(file, "vocab_size", language.vocab_size);
  SubgoalModelConfig config;
  config.width = metadata_int(file, "width");
  config.history_layers = metadata_int(file, "history_layers");
  config.history_heads = metadata_int(file, "history_heads");
  config.history_feedforward = metadata_int(file, "history_feedforward");
  config.lingunet.hidden = metadata_int(file, "lingunet_hidden");
  config.lingunet.bottleneck = metadata_int(file, "lingunet_bottleneck");
  if (config.width <= 0 || config.history_heads <= 0 || config.width % config.history_heads != 0 ||
      config.history_layers <= 0 || config.history_feedforward <= 0 ||
      config.lingunet.hidden <= 0 || config.lingunet.bottleneck <= 0) {
    throw DataError(file.file(), "__metadata__.width",
                    "the subgoal model's sizes must be positive, width a multiple of the heads");
  }
  SubgoalModelBundle bundle =
      SubgoalModelBundle::create(language, std::move(vocabulary), BertEncoder(language), config);
  load_parameters(file, bundle.parameters());
  bundle.eval();
  return bundle;
}

}  // namespace hlsm
