#pragma once
// Masked-language-model pretraining of the BERT encoder (docs/language.md, "Pretraining"):
// batches of train's sentences encoded to 50 tokens, BERT's masking (mlm_masking.h), Adam.
// Every random draw of step s (the batch order, the masking, dropout) is a function of the
// seed and s alone, so a run resumed from a checkpoint at step s continues exactly.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "hlsm/language/wordpiece.h"
#include "hlsm/nn/bert_config.h"
#include "hlsm/nn/bert_encoder.h"
#include "hlsm/training/mlm_masking.h"

namespace hlsm {

struct MlmTrainerOptions {
  int batch_size = 32;
  int max_length = kDefaultMaxLength;
  double learning_rate = 1e-4;
  // Adam's L2 weight decay: small, as the reference's (which trains with Adam and ~1e-6).
  double weight_decay = 1e-6;
  std::uint64_t seed = 1;
};

struct MlmStep {
  double loss = 0.0;
  double seconds = 0.0;  // wall time of the step (batch, forward, backward, update)
};

class MlmTrainer {
 public:
  // Encodes every text of `texts` with `vocabulary` (empty ones dropped) and builds a fresh
  // encoder and head of `config` (whose vocab_size must be the vocabulary's), both seeded
  // from options.seed. Throws hlsm::Error when there is no text or the sizes disagree.
  MlmTrainer(const BertConfig& config, const Vocabulary& vocabulary,
             const std::vector<std::string>& texts, const MlmTrainerOptions& options = {});

  // One optimiser step on the next batch; returns its loss.
  MlmStep step();
  // Optimiser steps done so far (a resumed run counts the checkpoint's).
  std::int64_t steps_done() const { return steps_done_; }
  std::int64_t sentence_count() const { return ids_.size(0); }

  // The checkpoint: the encoder's ("bert.") and head's ("cls.predictions.") weights in
  // HuggingFace's names, Adam's exp_avg and exp_avg_sq of each ("optimizer.exp_avg.<name>",
  // "optimizer.exp_avg_sq.<name>"), and in __metadata__ the step, seed, batch size, max
  // length, vocabulary size, learning rate, weight decay and Adam's step; written atomically.
  void save_checkpoint(const std::filesystem::path& path) const;
  // Restores a save_checkpoint file: weights, Adam state and the step. Throws DataError
  // naming the file and the tensor (or __metadata__ field) when a shape, the vocabulary
  // size, the seed or the batch size does not match this trainer's; nothing is used before
  // the weights are checked.
  void load_checkpoint(const std::filesystem::path& path);
  // The weights alone (no optimiser state), loadable by load_bert_directory.
  void save_model(const std::filesystem::path& path) const;

  BertEncoder& encoder() { return encoder_; }
  BertMlmHead& head() { return head_; }
  // Every trained parameter with its HuggingFace name, encoder first.
  const std::vector<std::pair<std::string, torch::Tensor>>& named_parameters() const {
    return parameters_;
  }

 private:
  // The sentence indices of step `step`'s batch: the epoch's seeded permutation, in order.
  std::vector<std::int64_t> batch_indices(std::int64_t step);
  std::map<std::string, std::string> metadata() const;

  BertConfig config_;
  Vocabulary vocabulary_;
  MlmTrainerOptions options_;
  torch::Tensor ids_;             // [N, T] int64
  torch::Tensor attention_mask_;  // [N, T] int64
  BertEncoder encoder_{nullptr};
  BertMlmHead head_{nullptr};
  std::vector<std::pair<std::string, torch::Tensor>> parameters_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::int64_t steps_done_ = 0;
  std::int64_t epoch_ = -1;  // the epoch whose permutation is in order_
  std::vector<std::int64_t> order_;
};

}  // namespace hlsm
