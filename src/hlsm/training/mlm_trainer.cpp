#include "hlsm/training/mlm_trainer.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "hlsm/core/error.h"
#include "hlsm/core/safetensors.h"
#include "hlsm/nn/bert_checkpoint.h"
#include "hlsm/nn/parameter_file.h"

namespace hlsm {
namespace {

constexpr const char* kCheckpointFormat = "hlsm-mlm-checkpoint-1";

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
  parameters_ = prefixed_parameters(*encoder_, "bert.");
  for (auto& named : prefixed_parameters(*head_, "cls.predictions.")) {
    parameters_.push_back(std::move(named));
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
  return {{"format", kCheckpointFormat},
          {"step", std::to_string(steps_done_)},
          {"seed", std::to_string(options_.seed)},
          {"batch_size", std::to_string(options_.batch_size)},
          {"max_length", std::to_string(options_.max_length)},
          {"vocab_size", std::to_string(config_.vocab_size)},
          {"learning_rate", std::to_string(options_.learning_rate)},
          {"weight_decay", std::to_string(options_.weight_decay)}};
}

void MlmTrainer::save_checkpoint(const std::filesystem::path& path) const {
  save_parameters(path, parameters_, metadata(), optimizer_.get());
}

void MlmTrainer::save_model(const std::filesystem::path& path) const {
  save_parameters(path, parameters_, {{"format", "pt"}});
}

void MlmTrainer::load_checkpoint(const std::filesystem::path& path) {
  const SafeTensorsFile file = SafeTensorsFile::load(path);
  // The weights' names and shapes first: a different vocabulary shows as the word
  // embeddings' shape, named by the loader's error.
  check_parameters(file, parameters_);
  expect_metadata(file, "vocab_size", config_.vocab_size);
  expect_metadata(file, "max_length", options_.max_length);
  expect_metadata(file, "seed", static_cast<std::int64_t>(options_.seed));
  expect_metadata(file, "batch_size", options_.batch_size);
  const std::int64_t step = metadata_int(file, "step");
  load_parameters(file, parameters_, optimizer_.get());
  steps_done_ = step;
  epoch_ = -1;
}

}  // namespace hlsm
