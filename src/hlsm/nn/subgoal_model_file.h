#pragma once
// The trained high level as one directory (docs/checkpoints.md): the language encoder's
// config.json and vocab.txt, and model.safetensors holding the fine-tuned encoder ("bert.")
// and the subgoal model ("subgoal."), with the subgoal model's sizes in its metadata.

#include <filesystem>
#include <string>

#include "hlsm/language/vocabulary.h"
#include "hlsm/language/wordpiece.h"
#include "hlsm/nn/bert_config.h"
#include "hlsm/nn/bert_encoder.h"
#include "hlsm/nn/parameter_file.h"
#include "hlsm/nn/subgoal_model.h"

namespace hlsm {

inline constexpr const char* kSubgoalModelFormat = "hlsm-subgoal-model-1";

struct SubgoalModelBundle {
  BertConfig language_config;
  Vocabulary vocabulary;
  BertEncoder encoder{nullptr};
  SubgoalModelConfig config;
  SubgoalModel model{nullptr};

  // A fresh bundle around a language encoder (the model's language width is its width).
  static SubgoalModelBundle create(BertConfig language_config, Vocabulary vocabulary,
                                   BertEncoder encoder, SubgoalModelConfig config = {});
  // The encoder's ("bert.") then the model's ("subgoal.") parameters.
  NamedTensors parameters() const;
  // The sizes of `config` as metadata, and back (each field required, checked).
  std::map<std::string, std::string> metadata() const;
  void eval();
};

// The goal's tokens [1, T] and attention mask [1, T], cut after its last real token (with
// a proper attention mask, padding changes nothing, so it is not computed).
std::pair<torch::Tensor, torch::Tensor> encode_goal(const WordPieceTokenizer& tokenizer,
                                                    const std::string& goal, int max_length);

// Writes config.json, vocab.txt and model.safetensors into `dir`, each atomically.
void save_subgoal_model(const std::filesystem::path& dir, const SubgoalModelBundle& bundle);

// Reads a save_subgoal_model directory; throws DataError naming the file and the field or
// tensor (a missing file, another format, a vocabulary of another size than the config's,
// a tensor of another shape). Returned in eval mode.
SubgoalModelBundle load_subgoal_model(const std::filesystem::path& dir);

}  // namespace hlsm
