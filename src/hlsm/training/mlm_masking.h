#pragma once
// BERT's masking rule for masked-language-model pretraining (Devlin et al. 2019, §3.1):
// 15% of the non-special tokens are chosen; of them 80% become [MASK], 10% a random
// token, 10% stay; the loss reads only the chosen ones.

#include <cstdint>
#include <random>

#include <torch/torch.h>

#include "hlsm/language/vocabulary.h"

namespace hlsm {

struct MaskingOptions {
  double select_probability = 0.15;
  double mask_fraction = 0.8;    // of the chosen: replaced by [MASK]
  double random_fraction = 0.1;  // of the chosen: replaced by a random non-special token
};

// One batch ready for the MLM loss.
struct MaskedBatch {
  torch::Tensor input_ids;       // [B, T] int64, the chosen tokens replaced
  torch::Tensor attention_mask;  // [B, T] int64, as given
  torch::Tensor labels;          // [B, T] int64, the original id where chosen, else kIgnoreLabel
};

// Applies the rule to `ids` [B, T] (int64, [CLS] ... [SEP] [PAD]...) with `attention_mask`
// [B, T]: [PAD], [CLS], [SEP], [UNK] and [MASK] are never chosen. The draws come from
// `rng` alone, so a seed fixes the result. When no token is chosen, the first candidate
// is, so that the loss is defined.
MaskedBatch mask_tokens(const torch::Tensor& ids, const torch::Tensor& attention_mask,
                        const Vocabulary& vocabulary, std::mt19937_64& rng,
                        const MaskingOptions& options = {});

}  // namespace hlsm
