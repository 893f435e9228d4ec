#pragma once
// Loading BERT weights in HuggingFace's safetensors layout (bert-base-uncased's
// model.safetensors, or a checkpoint of the project's own in the same names) into
// BertEncoder and BertMlmHead (docs/language.md, docs/checkpoints.md).

#include <filesystem>
#include <string>

#include "hlsm/core/safetensors.h"
#include "hlsm/language/vocabulary.h"
#include "hlsm/nn/bert_config.h"
#include "hlsm/nn/bert_encoder.h"

namespace hlsm {

// Copies every parameter of `encoder` from `file`, where parameter P is named "bert." + P
// (as in BertForPreTraining) or P (as in BertModel); a LayerNorm's "weight" and "bias" may
// also be the original checkpoints' "gamma" and "beta". Other tensors (the pooler, the
// heads) are ignored. Throws DataError naming the file and the tensor when one is missing,
// is not a float dtype, or has another shape (both shapes named); nothing is half-loaded:
// every tensor is checked before the first is copied.
void load_bert_safetensors(BertEncoder& encoder, const SafeTensorsFile& file);
void load_bert_safetensors(BertEncoder& encoder, const std::filesystem::path& path);

// Copies the MLM head's "cls.predictions." tensors (transform.dense, transform.LayerNorm,
// bias) from `file`, checked as load_bert_safetensors does; the decoder is tied to the
// encoder's word embeddings, so "cls.predictions.decoder.weight" is not read.
void load_bert_mlm_head(BertMlmHead& head, const SafeTensorsFile& file);

// A BERT directory as HuggingFace saves one.
struct BertDirectory {
  BertConfig config;
  BertEncoder encoder;
  Vocabulary vocabulary;
};

// Reads `dir`/config.json, builds the encoder and loads `dir`/model.safetensors into it, and
// reads `dir`/vocab.txt (Vocabulary::load). Throws DataError naming the file: a missing file,
// a bad config field, a bad tensor, or a vocabulary whose size is not vocab_size. The
// encoder is returned in eval mode (no dropout).
BertDirectory load_bert_directory(const std::filesystem::path& dir);

// The checks and reads both model directories share: config.json, model.safetensors and
// vocab.txt must be there (`holds` completes the error: what writes such a directory), and
// the vocabulary's size must be config.json's vocab_size. Throws DataError naming the file.
std::pair<BertConfig, Vocabulary> read_config_and_vocabulary(const std::filesystem::path& dir,
                                                             const std::string& holds);

}  // namespace hlsm
