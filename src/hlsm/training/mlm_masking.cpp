#include "hlsm/training/mlm_masking.h"

#include <vector>

#include "hlsm/core/error.h"
#include "hlsm/nn/bert_encoder.h"

namespace hlsm {
namespace {

bool is_special(const Vocabulary& vocabulary, std::int64_t id) {
  return id == vocabulary.pad_id() || id == vocabulary.cls_id() || id == vocabulary.sep_id() ||
         id == vocabulary.unk_id() || id == vocabulary.mask_id();
}

// A uniformly drawn id that is not a special token (the vocabulary has some besides them).
std::int64_t random_token(const Vocabulary& vocabulary, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::int64_t> pick(0, vocabulary.size() - 1);
  for (;;) {
    const std::int64_t id = pick(rng);
    if (!is_special(vocabulary, id)) {
      return id;
    }
  }
}

}  // namespace

MaskedBatch mask_tokens(const torch::Tensor& ids, const torch::Tensor& attention_mask,
                        const Vocabulary& vocabulary, std::mt19937_64& rng,
                        const MaskingOptions& options) {
  if (ids.dim() != 2 || !attention_mask.sizes().equals(ids.sizes())) {
    throw Error("mask_tokens: ids and attention_mask must both be [B, T]");
  }
  if (vocabulary.size() <= 5) {
    throw Error("mask_tokens: the vocabulary has only special tokens");
  }
  const torch::Tensor source = ids.to(torch::kLong).contiguous();
  const torch::Tensor mask = attention_mask.to(torch::kLong).contiguous();
  torch::Tensor input = source.clone();
  torch::Tensor labels = torch::full_like(source, kIgnoreLabel);
  const std::int64_t n = source.numel();
  const std::int64_t* src = source.data_ptr<std::int64_t>();
  const std::int64_t* att = mask.data_ptr<std::int64_t>();
  std::int64_t* in = input.data_ptr<std::int64_t>();
  std::int64_t* lab = labels.data_ptr<std::int64_t>();
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::int64_t chosen = 0;
  std::int64_t first_candidate = -1;
  for (std::int64_t i = 0; i < n; ++i) {
    if (att[i] == 0 || is_special(vocabulary, src[i])) {
      continue;
    }
    if (first_candidate < 0) {
      first_candidate = i;
    }
    if (uniform(rng) >= options.select_probability) {
      continue;
    }
    ++chosen;
    lab[i] = src[i];
    const double r = uniform(rng);
    if (r < options.mask_fraction) {
      in[i] = vocabulary.mask_id();
    } else if (r < options.mask_fraction + options.random_fraction) {
      in[i] = random_token(vocabulary, rng);
    }
  }
  if (chosen == 0 && first_candidate >= 0) {
    lab[first_candidate] = src[first_candidate];
    in[first_candidate] = vocabulary.mask_id();
  }
  return {input, mask, labels};
}

}  // namespace hlsm
