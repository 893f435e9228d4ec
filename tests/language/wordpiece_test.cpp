#include "hlsm/language/wordpiece.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/error.h"
#include "hlsm/language/basic_tokenizer.h"

namespace hlsm {
namespace {

using Pieces = std::vector<std::string>;

// BERT's own WordpieceTokenizer test vocabulary, with the special tokens it leaves out,
// and a few pieces for the longest-match and character-boundary cases.
WordPieceTokenizer hand_written() {
  std::vector<std::string> tokens{"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]"};  // 0..4
  for (const char* piece : {"want", "##want", "##ed", "wa", "un", "runn", "##ing", ","}) {
    tokens.emplace_back(piece);  // 5..12
  }
  for (const char* piece :
       {"a", "ab", "abc", "##c", "##d", "##cd", "stra", "##\u00DF", "##e", "x", "##bx"}) {
    tokens.emplace_back(piece);  // 13..23
  }
  return WordPieceTokenizer(Vocabulary::from_tokens(tokens));
}

TEST(WordPiece, SplitsAsBertsWordpieceTokenizer) {
  const WordPieceTokenizer tok = hand_written();
  EXPECT_EQ(tok.tokenize("unwanted running"), (Pieces{"un", "##want", "##ed", "runn", "##ing"}));
  EXPECT_EQ(tok.tokenize("unwantedX running"), (Pieces{"[UNK]", "runn", "##ing"}));
  EXPECT_EQ(tok.tokenize("UNwanted,running"),
            (Pieces{"un", "##want", "##ed", ",", "runn", "##ing"}));
  EXPECT_TRUE(tok.tokenize("").empty());
}

TEST(WordPiece, TakesTheLongestMatchFirst) {
  const WordPieceTokenizer tok = hand_written();
  EXPECT_EQ(tok.word_pieces("abcd"), (Pieces{"abc", "##d"}));
  EXPECT_EQ(tok.word_pieces("abd"), (Pieces{"ab", "##d"}));
  EXPECT_EQ(tok.word_pieces("acd"), (Pieces{"a", "##cd"}));
  EXPECT_EQ(tok.word_pieces("abce"), (Pieces{"abc", "##e"}));
  // Greedy, not exhaustive: "ab" leaves "x", which has no "##" piece, so the word is [UNK]
  // though "a ##bx" would do.
  EXPECT_EQ(tok.word_pieces("abx"), (Pieces{"[UNK]"}));
  EXPECT_EQ(tok.word_pieces("ba"), (Pieces{"[UNK]"}));
}

TEST(WordPiece, CutsAtCharactersNotBytes) {
  const WordPieceTokenizer tok = hand_written();
  EXPECT_EQ(tok.tokenize("Stra\u00DFe"), (Pieces{"stra", "##\u00DF", "##e"}));
}

TEST(WordPiece, AWordOverAHundredCharactersIsUnknown) {
  const WordPieceTokenizer tok = hand_written();
  EXPECT_EQ(tok.word_pieces("a" + std::string(99, 'd')).size(), 100u);
  EXPECT_EQ(tok.word_pieces("a" + std::string(100, 'd')), (Pieces{"[UNK]"}));
}

TEST(WordPiece, EncodesWithClsSepPaddingAndMask) {
  const WordPieceTokenizer tok = hand_written();
  const Encoding enc = tok.encode("unwanted running", 10);
  EXPECT_EQ(enc.ids, (std::vector<int>{2, 9, 6, 7, 10, 11, 3, 0, 0, 0}));
  EXPECT_EQ(enc.attention_mask, (std::vector<int>{1, 1, 1, 1, 1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(enc.num_pieces, 5);
  EXPECT_FALSE(enc.truncated);
  EXPECT_EQ(tok.token_ids("unwanted running"), (std::vector<int>{9, 6, 7, 10, 11}));
  // The default length is HLSM's 50.
  EXPECT_EQ(tok.encode("x").ids.size(), 50u);
  EXPECT_EQ(tok.encode("x").attention_mask, [] {
    std::vector<int> mask(50, 0);
    mask[0] = mask[1] = mask[2] = 1;
    return mask;
  }());
  // Empty text: just [CLS] [SEP].
  EXPECT_EQ(tok.encode("", 3).ids, (std::vector<int>{2, 3, 0}));
}

TEST(WordPiece, TruncatesToMaxLength) {
  const WordPieceTokenizer tok = hand_written();
  const Encoding exact = tok.encode("unwanted running", 7);
  EXPECT_EQ(exact.ids, (std::vector<int>{2, 9, 6, 7, 10, 11, 3}));
  EXPECT_FALSE(exact.truncated);
  const Encoding cut = tok.encode("unwanted running", 4);
  EXPECT_EQ(cut.ids, (std::vector<int>{2, 9, 6, 3}));
  EXPECT_EQ(cut.attention_mask, (std::vector<int>{1, 1, 1, 1}));
  EXPECT_EQ(cut.num_pieces, 5);
  EXPECT_TRUE(cut.truncated);
  EXPECT_EQ(tok.encode("unwanted", 2).ids, (std::vector<int>{2, 3}));
  EXPECT_THROW(tok.encode("unwanted", 1), Error);
}

TEST(WordPiece, DecodesBackToTheNormalisedText) {
  const WordPieceTokenizer tok = hand_written();
  const std::string text = "Unwanted,  RUNNING abcd";
  EXPECT_EQ(tok.decode(tok.encode(text).ids), normalize_text(text));
  EXPECT_EQ(tok.decode(tok.encode(text).ids), "unwanted , running abcd");
  EXPECT_EQ(tok.decode(tok.encode("unwantedX running").ids), "[UNK] running");
  EXPECT_EQ(tok.decode({}), "");
  EXPECT_THROW(tok.decode({2, 24}), Error);
}

}  // namespace
}  // namespace hlsm
