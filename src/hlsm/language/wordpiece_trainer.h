#pragma once
// Learning a WordPiece vocabulary from text: BPE merges rendered as "##" pieces, as Hugging
// Face's WordPieceTrainer does (it is their BpeTrainer with the "##" continuation prefix).

#include <string>
#include <vector>

#include "hlsm/language/vocabulary.h"

namespace hlsm {

// The vocabulary size trained by default (docs/language.md says why).
inline constexpr int kDefaultVocabSize = 2000;

struct WordPieceTrainerOptions {
  // The size to stop at, counting the 5 special tokens and the alphabet; the alphabet is
  // always kept whole, so a target below it gives special tokens + alphabet.
  int vocab_size = kDefaultVocabSize;
  // A merge needs its pair of pieces seen at least this often in the text.
  long long min_frequency = 2;
};

struct WordPieceTraining {
  Vocabulary vocabulary;
  long long words = 0;     // word occurrences in the text (basic_tokenize's words)
  int distinct_words = 0;  // of them distinct, at most kMaxWordChars characters long
  int alphabet = 0;        // distinct characters, each kept as "c" and "##c"
  int merges = 0;          // merges applied (one may re-create a piece already there)
};

// Trains on `texts` (each normalised with basic_tokenize): the vocabulary holds [PAD],
// [UNK], [CLS], [SEP], [MASK], then every character seen as a word start and as a "##"
// continuation (in code point order), then the merged pieces in the order learned. Each
// step merges the adjacent pair of pieces seen most often over all words (weighted by word
// count); ties go to the pair whose pieces come first in byte order, so the result depends on
// the text alone. Every word of `texts` then encodes without [UNK].
WordPieceTraining train_wordpiece(const std::vector<std::string>& texts,
                                  const WordPieceTrainerOptions& options = {});

}  // namespace hlsm
