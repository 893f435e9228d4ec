#include "hlsm/training/mlm_trainer.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include <nlohmann/json.hpp>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/safetensors.h"
#include "hlsm/nn/bert_checkpoint.h"

namespace hlsm {
namespace {

constexpr const char* kCheckpointFormat = "hlsm-mlm-checkpoint-1";

// A tensor's values as a float vector, for the safetensors writer.
std::vector<float> to_floats(const torch::Tensor& tensor) {
  const torch::Tensor flat = tensor.detach().to(torch::kFloat).contiguous().view(-1);
  return std::vector<float>(flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel());
}

std::vector<std::int64_t> shape_of(const torch::Tensor& tensor) {
  return std::vector<std::int64_t>(tensor.sizes().begin(), tensor.sizes().end());
}

// The tensor `name` of `file` as a torch tensor of `like`'s shape (checked first).
torch::Tensor read_like(const SafeTensorsFile& file, const std::string& name,
                        const torch::Tensor& like) {
  const SafeTensor& tensor = file.at(name);
  expect_shape(tensor, shape_of(like), file.file());
  std::vector<float> values = tensor_floats(tensor, file.file());
  return torch::from_blob(values.data(), like.sizes(), torch::kFloat).clone();
}

// The metadata integer `key`; throws DataError naming the field when absent or not one.
std::int64_t metadata_int(const SafeTensorsFile& file, const std::string& key) {
  const auto it = file.metadata().find(key);
  if (it == file.metadata().end()) {
    throw DataError(file.file(), "__metadata__." + key, "missing");
  }
  try {
    std::size_t used = 0;
    const long long value = std::stoll(it->second, &used);
    if (used == it->second.size()) {
      return value;
    }
  } catch (const std::exception&) {
  }
  throw DataError(file.file(), "__metadata__." + key, "'" + it->second + "' is not an integer");
}

void expect_metadata(const SafeTensorsFile& file, const std::string& key, std::int64_t want) {
  const std::int64_t got = metadata_int(file, key);
  if (got != want) {
    throw DataError(file.file(), "__metadata__." + key,
                    "is " + std::to_string(got) + ", but this run's is " + std::to_string(want));
  }
}

// Adam's state key of a parameter (as torch::optim::Adam looks it up).
std::string state_key(const torch::Tensor& param) {
  return c10::guts::to_string(param.unsafeGetTensorImpl());
}

}  // namespace

MlmTrainer::MlmTrainer(const BertConfig& config, const Vocabulary& vocabulary,
                       const std::vector<std::string>& texts, const MlmTrainerOptions& options)
    : config_(config), vocabulary_(vocabulary), options_(options) {
  if (config.vocab_size != vocabulary.size()) {
    throw Error("MlmTrainer: config vocab_size " + std::to_string(config.vocab_size) +
                " but the vocabulary has " + std::to_string(vocabulary.size()) + " tokens");
  }
  if (options.batch_size <= 0 || options.max_length < 2 ||
      options.max_length > config.max_position_embeddings) {
    throw Error("MlmTrainer: batch_size must be positive and max_length in [2, " +
                std::to_string(config.max_position_embeddings) + "]");
  }
  const WordPieceTokenizer tokenizer(vocabulary);
  std::vector<std::int64_t> ids;
  std::vector<std::int64_t> mask;
  std::int64_t rows = 0;
  for (const std::string& text : texts) {
    const Encoding encoding = tokenizer.encode(text, options.max_length);
    if (encoding.num_pieces == 0) {
      continue;
    }
    ids.insert(ids.end(), encoding.ids.begin(), encoding.ids.end());
    mask.insert(mask.end(), encoding.attention_mask.begin(), encoding.attention_mask.end());
    ++rows;
  }
  if (rows == 0) {
    throw Error("MlmTrainer: no text to train on");
  }
  ids_ = torch::tensor(ids, torch::kLong).view({rows, options.max_length});
  attention_mask_ = torch::tensor(mask, torch::kLong).view({rows, options.max_length});
  torch::manual_seed(options.seed);
  encoder_ = BertEncoder(config);
  head_ = BertMlmHead(encoder_);
  for (auto& item : encoder_->named_parameters()) {
    parameters_.emplace_back("bert." + item.key(), item.value());
  }
  for (auto& item : head_->named_parameters()) {
    parameters_.emplace_back("cls.predictions." + item.key(), item.value());
  }
  std::vector<torch::Tensor> params;
  for (const auto& named : parameters_) {
    params.push_back(named.second);
  }
  optimizer_ = std::make_unique<torch::optim::Adam>(
      params, torch::optim::AdamOptions(options.learning_rate).weight_decay(options.weight_decay));
}

std::vector<std::int64_t> MlmTrainer::batch_indices(std::int64_t step) {
  const std::int64_t n = ids_.size(0);
  std::vector<std::int64_t> out;
  for (std::int64_t i = step * options_.batch_size; i < (step + 1) * options_.batch_size; ++i) {
    const std::int64_t epoch = i / n;
    if (epoch != epoch_) {
      order_.resize(n);
      std::iota(order_.begin(), order_.end(), 0);
      std::seed_seq seq{options_.seed, std::uint64_t{0}, static_cast<std::uint64_t>(epoch)};
      std::mt19937_64 rng(seq);
      std::shuffle(order_.begin(), order_.end(), rng);
      epoch_ = epoch;
    }
    out.push_back(order_[i % n]);
  }
  return out;
}

MlmStep MlmTrainer::step() {
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t s = steps_done_;
  const torch::Tensor index = torch::tensor(batch_indices(s), torch::kLong);
  std::seed_seq seq{options_.seed, std::uint64_t{1}, static_cast<std::uint64_t>(s)};
  std::mt19937_64 rng(seq);
  const MaskedBatch batch = mask_tokens(ids_.index_select(0, index),
                                        attention_mask_.index_select(0, index), vocabulary_, rng);
  // Dropout draws from torch's global generator: reseeded per step, so a resume matches.
  torch::manual_seed(options_.seed * 1000003ULL + static_cast<std::uint64_t>(s));
  encoder_->train();
  head_->train();
  optimizer_->zero_grad();
  const BertEncoding encoding = encoder_->forward(batch.input_ids, batch.attention_mask);
  const torch::Tensor loss = masked_lm_loss(head_->forward(encoding.hidden), batch.labels);
  loss.backward();
  optimizer_->step();
  ++steps_done_;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {loss.item<double>(), seconds};
}

std::map<std::string, std::string> MlmTrainer::metadata() const {
  std::int64_t adam_step = 0;
  const auto& state = optimizer_->state();
  if (const auto it = state.find(state_key(parameters_.front().second)); it != state.end()) {
    adam_step = static_cast<const torch::optim::AdamParamState&>(*it->second).step();
  }
  return {{"format", kCheckpointFormat},
          {"step", std::to_string(steps_done_)},
          {"seed", std::to_string(options_.seed)},
          {"batch_size", std::to_string(options_.batch_size)},
          {"max_length", std::to_string(options_.max_length)},
          {"vocab_size", std::to_string(config_.vocab_size)},
          {"learning_rate", std::to_string(options_.learning_rate)},
          {"weight_decay", std::to_string(options_.weight_decay)},
          {"adam_step", std::to_string(adam_step)}};
}

void MlmTrainer::save_checkpoint(const std::filesystem::path& path) const {
  std::vector<std::pair<std::string, std::vector<float>>> buffers;
  std::vector<std::vector<std::int64_t>> shapes;
  const auto& state = optimizer_->state();
  for (const auto& [name, param] : parameters_) {
    buffers.emplace_back(name, to_floats(param));
    shapes.push_back(shape_of(param));
    if (const auto it = state.find(state_key(param)); it != state.end()) {
      const auto& adam = static_cast<const torch::optim::AdamParamState&>(*it->second);
      buffers.emplace_back("optimizer.exp_avg." + name, to_floats(adam.exp_avg()));
      shapes.push_back(shape_of(param));
      buffers.emplace_back("optimizer.exp_avg_sq." + name, to_floats(adam.exp_avg_sq()));
      shapes.push_back(shape_of(param));
    }
  }
  std::vector<SafeTensor> tensors;
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    tensors.push_back(tensor_view(buffers[i].first, shapes[i], buffers[i].second));
  }
  write_safetensors(path, tensors, metadata());
}

void MlmTrainer::save_model(const std::filesystem::path& path) const {
  std::vector<std::vector<float>> buffers;
  std::vector<SafeTensor> tensors;
  buffers.reserve(parameters_.size());
  for (const auto& [name, param] : parameters_) {
    buffers.push_back(to_floats(param));
    tensors.push_back(tensor_view(name, shape_of(param), buffers.back()));
  }
  write_safetensors(path, tensors, {{"format", "pt"}});
}

void MlmTrainer::load_checkpoint(const std::filesystem::path& path) {
  const SafeTensorsFile file = SafeTensorsFile::load(path);
  // The weights' names and shapes first: a different vocabulary shows as the word
  // embeddings' shape, named by the loader's error.
  std::vector<torch::Tensor> weights;
  for (const auto& [name, param] : parameters_) {
    weights.push_back(read_like(file, name, param));
  }
  expect_metadata(file, "vocab_size", config_.vocab_size);
  expect_metadata(file, "max_length", options_.max_length);
  expect_metadata(file, "seed", static_cast<std::int64_t>(options_.seed));
  expect_metadata(file, "batch_size", options_.batch_size);
  const std::int64_t step = metadata_int(file, "step");
  const std::int64_t adam_step = metadata_int(file, "adam_step");
  std::vector<std::pair<torch::Tensor, torch::Tensor>> moments;
  if (adam_step > 0) {
    for (const auto& [name, param] : parameters_) {
      moments.emplace_back(read_like(file, "optimizer.exp_avg." + name, param),
                           read_like(file, "optimizer.exp_avg_sq." + name, param));
    }
  }
  torch::NoGradGuard no_grad;
  auto& state = optimizer_->state();
  state.clear();
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const torch::Tensor& param = parameters_[i].second;
    param.copy_(weights[i]);
    if (adam_step > 0) {
      auto adam = std::make_unique<torch::optim::AdamParamState>();
      adam->step(adam_step);
      adam->exp_avg(moments[i].first);
      adam->exp_avg_sq(moments[i].second);
      state[state_key(param)] = std::move(adam);
    }
  }
  steps_done_ = step;
  epoch_ = -1;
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
