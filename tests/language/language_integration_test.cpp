// The tokenizer on ALFRED's language: trained on train's text alone (the data rule), it
// round-trips train and reports its [UNK] rate on valid_unseen. Skips without the shared data.

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/alfred/dataset.h"
#include "hlsm/language/basic_tokenizer.h"
#include "hlsm/language/train_text.h"
#include "hlsm/language/wordpiece.h"
#include "hlsm/language/wordpiece_trainer.h"

#include "test_support.h"

namespace hlsm {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Train's text and the tokenizer trained on it at the default size, once per test program.
struct Trained {
  std::unique_ptr<AlfredData> data;
  std::vector<std::string> text;
  std::optional<WordPieceTraining> training;
  std::unique_ptr<WordPieceTokenizer> tokenizer;
};

const Trained& trained(const std::filesystem::path& shared) {
  static const std::unique_ptr<Trained> cached = [&] {
    auto t = std::make_unique<Trained>();
    t->data = std::make_unique<AlfredData>(AlfredData::open(shared / "alfred"));
    const auto load_start = Clock::now();
    t->text = train_split_text(*t->data);
    const double load_s = seconds_since(load_start);
    const auto train_start = Clock::now();
    t->training = train_wordpiece(t->text);
    const double train_s = seconds_since(train_start);
    t->tokenizer = std::make_unique<WordPieceTokenizer>(t->training->vocabulary);
    std::cout << "train text: " << t->text.size() << " descriptions, " << t->training->words
              << " words, " << t->training->distinct_words << " distinct, alphabet "
              << t->training->alphabet << " (loaded in " << load_s << " s)\n"
              << "vocabulary: " << t->training->vocabulary.size() << " pieces, "
              << t->training->merges << " merges, trained in " << train_s << " s\n";
    return t;
  }();
  return *cached;
}

std::vector<std::string> task_descs(const std::vector<Trajectory>& trajectories) {
  std::vector<std::string> descs;
  for (const Trajectory& trajectory : trajectories) {
    for (const Annotation& annotation : trajectory.annotations) {
      descs.push_back(annotation.task_desc);
    }
  }
  return descs;
}

TEST(LanguageIntegration, TrainSplitTextIsTrainsAnnotations) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  const Trained& t = trained(shared);
  std::vector<std::string> expected;
  for (const Trajectory& trajectory : t.data->load_split("train")) {
    for (const Annotation& annotation : trajectory.annotations) {
      expected.push_back(annotation.task_desc);
      expected.insert(expected.end(), annotation.high_descs.begin(), annotation.high_descs.end());
    }
  }
  EXPECT_EQ(t.text, expected);
  EXPECT_GT(t.text.size(), 100000u);
}

TEST(LanguageIntegration, RoundTripsTrainsTextWithoutUnknowns) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  const Trained& t = trained(shared);
  const WordPieceTokenizer& tok = *t.tokenizer;
  EXPECT_EQ(t.training->vocabulary.size(), kDefaultVocabSize);
  int longest = 0;
  int truncated = 0;
  for (const std::string& text : t.text) {
    const std::vector<int> ids = tok.token_ids(text);
    ASSERT_EQ(std::count(ids.begin(), ids.end(), tok.vocabulary().unk_id()), 0) << text;
    ASSERT_EQ(tok.decode(ids), normalize_text(text)) << text;
    longest = std::max(longest, static_cast<int>(ids.size()));
    truncated += ids.size() > static_cast<std::size_t>(kDefaultMaxLength - 2) ? 1 : 0;
  }
  std::cout << "train descriptions: longest " << longest << " pieces; " << truncated
            << " longer than the " << kDefaultMaxLength - 2 << " that fit in " << kDefaultMaxLength
            << " tokens with [CLS] and [SEP]\n";
  // Every goal (task_desc) fits HLSM's 50 tokens and decodes back to its normalised text
  // (train loaded again: train_split_text interleaves the goals with the high_descs).
  for (const std::string& desc : task_descs(t.data->load_split("train"))) {
    const Encoding enc = tok.encode(desc);
    ASSERT_FALSE(enc.truncated) << desc;
    ASSERT_EQ(tok.decode(enc.ids), normalize_text(desc)) << desc;
  }
}

TEST(LanguageIntegration, SavedVocabularyLoadsBackTheSame) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  const Trained& t = trained(shared);
  testing::TempDir dir;
  t.training->vocabulary.save(dir.path() / "vocab.txt");
  const WordPieceTokenizer loaded(Vocabulary::load(dir.path() / "vocab.txt"));
  EXPECT_EQ(loaded.vocabulary().tokens(), t.training->vocabulary.tokens());
  for (std::size_t i = 0; i < t.text.size(); i += 97) {
    EXPECT_EQ(loaded.encode(t.text[i]).ids, t.tokenizer->encode(t.text[i]).ids);
  }
  // Training again gives the same vocabulary.
  EXPECT_EQ(train_wordpiece(t.text).vocabulary.tokens(), t.training->vocabulary.tokens());
}

TEST(LanguageIntegration, ReportsTheUnknownRateOnValidUnseen) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  const Trained& t = trained(shared);
  const WordPieceTokenizer& tok = *t.tokenizer;
  long long words = 0;
  long long pieces = 0;
  long long unknown = 0;
  long long whole = 0;
  int truncated = 0;
  const std::vector<std::string> descs = task_descs(t.data->load_split("valid_unseen"));
  for (const std::string& desc : descs) {
    for (const std::string& word : basic_tokenize(desc)) {
      const std::vector<std::string> word_pieces = tok.word_pieces(word);
      ++words;
      pieces += static_cast<long long>(word_pieces.size());
      unknown += word_pieces.front() == kUnkToken ? 1 : 0;
      whole += word_pieces.size() == 1 && word_pieces.front() != kUnkToken ? 1 : 0;
    }
    truncated += tok.encode(desc).truncated ? 1 : 0;
  }
  ASSERT_GT(pieces, 0);
  const double unk_rate = static_cast<double>(unknown) / static_cast<double>(pieces);
  std::cout << "valid_unseen task_descs: " << descs.size() << ", " << words << " words, " << pieces
            << " pieces (" << static_cast<double>(pieces) / static_cast<double>(words)
            << " a word; " << static_cast<double>(whole) / static_cast<double>(words)
            << " of words one piece), [UNK] " << unknown << " = " << unk_rate
            << " of pieces, truncated at " << kDefaultMaxLength << ": " << truncated << "\n";
  EXPECT_LT(unk_rate, 0.01);  // a sanity bound: every character of train is a piece
}

}  // namespace
}  // namespace hlsm
