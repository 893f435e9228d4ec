#include "hlsm/language/wordpiece_trainer.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/language/basic_tokenizer.h"
#include "hlsm/language/wordpiece.h"

namespace hlsm {
namespace {

using Tokens = std::vector<std::string>;

// A few ALFRED-like instructions.
const std::vector<std::string> kCorpus{
    "Put a washed apple in the fridge.",
    "Turn left and walk to the counter, then pick up the apple.",
    "Rinse the apple in the sink, then put it in the fridge.",
    "Pick up the knife on the counter and slice the apple.",
    "Walk to the fridge, open it, put the apple inside and close it.",
    "Place a clean mug in the coffee machine.",
    "Turn right, walk to the sink; wash the mug.",
};

// The tokens after the special tokens and the alphabet: the merged pieces, in order.
Tokens merged_pieces(const WordPieceTraining& training) {
  const Tokens& tokens = training.vocabulary.tokens();
  return Tokens(tokens.begin() + 5 + 2 * training.alphabet, tokens.end());
}

TEST(WordPieceTrainer, StartsWithSpecialTokensThenTheAlphabetInBothForms) {
  const WordPieceTraining training = train_wordpiece({"Ab ba, b\u00E9!"}, {/*vocab_size=*/0});
  EXPECT_EQ(training.vocabulary.tokens(),
            (Tokens{"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", "!", ",", "a", "b", "e", "##!",
                    "##,", "##a", "##b", "##e"}));
  EXPECT_EQ(training.words, 5);
  EXPECT_EQ(training.distinct_words, 5);
  EXPECT_EQ(training.alphabet, 5);  // e from \u00E9
  EXPECT_EQ(training.merges, 0);
}

TEST(WordPieceTrainer, MergesTheMostFrequentPairFirst) {
  // Hugging Face's BPE example: hug x10, pug x5, pun x12, bun x4, hugs x5. The pair counts
  // start at (##u, ##g) 20, (p, ##u) 17, (##u, ##n) 16, (h, ##u) 15.
  std::vector<std::string> texts;
  const auto add = [&](const std::string& word, int times) {
    texts.insert(texts.end(), times, word);
  };
  add("hug", 10), add("pug", 5), add("pun", 12), add("bun", 4), add("hugs", 5);
  WordPieceTrainerOptions options;
  options.vocab_size = 5 + 2 * 7 + 3;  // the alphabet: b g h n p s u
  const WordPieceTraining training = train_wordpiece(texts, options);
  EXPECT_EQ(merged_pieces(training), (Tokens{"##ug", "##un", "hug"}));
}

TEST(WordPieceTrainer, BreaksTiesByThePiecesOrder) {
  // Every pair once: the first merge goes to the pair that sorts first, (a, ##b).
  WordPieceTrainerOptions options;
  options.vocab_size = 5 + 2 * 4 + 1;
  options.min_frequency = 1;
  EXPECT_EQ(merged_pieces(train_wordpiece({"cd ab"}, options)), (Tokens{"ab"}));
  options.min_frequency = 2;
  EXPECT_TRUE(merged_pieces(train_wordpiece({"cd ab"}, options)).empty());
}

TEST(WordPieceTrainer, IsDeterministicAndIndependentOfTextOrder) {
  WordPieceTrainerOptions options;
  options.vocab_size = 120;
  options.min_frequency = 1;
  const WordPieceTraining first = train_wordpiece(kCorpus, options);
  std::vector<std::string> reversed(kCorpus.rbegin(), kCorpus.rend());
  EXPECT_EQ(train_wordpiece(kCorpus, options).vocabulary.tokens(), first.vocabulary.tokens());
  EXPECT_EQ(train_wordpiece(reversed, options).vocabulary.tokens(), first.vocabulary.tokens());
  EXPECT_EQ(first.vocabulary.size(), 120);
}

TEST(WordPieceTrainer, EncodesItsCorpusWithoutUnknowns) {
  for (const int size : {0, 60, 100, 1000}) {
    WordPieceTrainerOptions options;
    options.vocab_size = size;
    options.min_frequency = 1;
    const WordPieceTraining training = train_wordpiece(kCorpus, options);
    EXPECT_LE(training.vocabulary.size(), std::max(size, 5 + 2 * training.alphabet));
    const WordPieceTokenizer tok(training.vocabulary);
    for (const std::string& text : kCorpus) {
      const Tokens pieces = tok.tokenize(text);
      EXPECT_EQ(std::count(pieces.begin(), pieces.end(), "[UNK]"), 0) << text;
      EXPECT_EQ(tok.decode(tok.token_ids(text)), normalize_text(text)) << text;
    }
  }
}

TEST(WordPieceTrainer, AFullVocabularyKeepsEveryWordWhole) {
  // With room to spare every word ends as one piece, the frequent ones first.
  WordPieceTrainerOptions options;
  options.vocab_size = 10000;
  options.min_frequency = 1;
  const WordPieceTraining training = train_wordpiece(kCorpus, options);
  EXPECT_LT(training.vocabulary.size(), 10000);
  const WordPieceTokenizer tok(training.vocabulary);
  for (const std::string& text : kCorpus) {
    EXPECT_EQ(tok.tokenize(text), basic_tokenize(text));
  }
  const Tokens merged = merged_pieces(training);
  const auto position = [&](const std::string& piece) {
    return std::find(merged.begin(), merged.end(), piece) - merged.begin();
  };
  EXPECT_LT(position("the"), position("coffee"));
}

}  // namespace
}  // namespace hlsm
