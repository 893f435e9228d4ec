#pragma once
// BERT's full tokenizer: BasicTokenizer's words, then WordPiece's greedy longest-match-first
// pieces, then [CLS] ... [SEP] padded or truncated to a fixed length.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hlsm/language/vocabulary.h"

namespace hlsm {

// HLSM's language encoder reads 50 tokens of the goal (reference §3).
inline constexpr int kDefaultMaxLength = 50;
// BERT's max_input_chars_per_word: a longer word is [UNK].
inline constexpr int kMaxWordChars = 100;

// One encoded text: ids and attention mask of max_length each.
struct Encoding {
  std::vector<int> ids;             // [CLS] pieces [SEP] then [PAD]s
  std::vector<int> attention_mask;  // 1 for [CLS], the pieces and [SEP]; 0 for padding
  int num_pieces = 0;               // the text's pieces before truncation
  bool truncated = false;           // whether pieces were dropped to fit max_length
};

class WordPieceTokenizer {
 public:
  explicit WordPieceTokenizer(Vocabulary vocab) : vocab_(std::move(vocab)) {}

  const Vocabulary& vocabulary() const { return vocab_; }

  // The pieces of one word, as BERT's WordpieceTokenizer: from each position the longest
  // vocabulary entry ("##"-prefixed after the first), or just [UNK] when some position has
  // none or the word is longer than kMaxWordChars characters.
  std::vector<std::string> word_pieces(std::string_view word) const;

  // The pieces of `text` (basic_tokenize, then word_pieces of each word).
  std::vector<std::string> tokenize(std::string_view text) const;

  // The ids of tokenize(text), without special tokens.
  std::vector<int> token_ids(std::string_view text) const;

  // [CLS] + the first max_length - 2 pieces + [SEP], padded with [PAD] to max_length (as
  // Hugging Face's padding="max_length", truncation=True). Throws hlsm::Error when
  // max_length < 2.
  Encoding encode(std::string_view text, int max_length = kDefaultMaxLength) const;

  // The text of `ids`: [PAD], [CLS] and [SEP] skipped, a "##" piece joined to the one before
  // it, words separated by single spaces. decode(encode(x).ids) == normalize_text(x) when x
  // encodes without [UNK] or truncation. Throws hlsm::Error for an id out of range.
  std::string decode(const std::vector<int>& ids) const;

 private:
  Vocabulary vocab_;
};

}  // namespace hlsm
