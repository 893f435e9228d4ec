#include "hlsm/language/vocabulary.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"

#include "test_support.h"

namespace hlsm {
namespace {

using testing::TempDir;

// The start of a bert-base-uncased vocab.txt, cut down: [PAD], unused slots, then the
// special tokens at their own ids (100..103 there), then ordinary pieces.
const char* const kBertLikeVocab =
    "[PAD]\n[unused0]\n[unused1]\n[UNK]\n[CLS]\n[SEP]\n[MASK]\n!\n\"\nthe\nput\n##s\n";

// Expects `fn` to throw a DataError naming `file` and `field`, whose problem holds `part`.
template <typename Fn>
void expect_data_error(Fn fn, const std::string& file, const std::string& field,
                       const std::string& part) {
  try {
    fn();
    ADD_FAILURE() << "no error for " << field;
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(e.problem().find(part), std::string::npos) << e.what();
  }
}

TEST(Vocabulary, LoadsABertVocabTxt) {
  TempDir dir;
  const Vocabulary vocab = Vocabulary::load(dir.write("vocab.txt", kBertLikeVocab));
  EXPECT_EQ(vocab.size(), 12);
  EXPECT_EQ(vocab.pad_id(), 0);
  EXPECT_EQ(vocab.unk_id(), 3);
  EXPECT_EQ(vocab.cls_id(), 4);
  EXPECT_EQ(vocab.sep_id(), 5);
  EXPECT_EQ(vocab.mask_id(), 6);
  EXPECT_EQ(vocab.find("the"), 9);
  EXPECT_EQ(vocab.find("##s"), 11);
  EXPECT_EQ(vocab.find("mug"), std::nullopt);
  EXPECT_EQ(vocab.token(10), "put");
  EXPECT_THROW(vocab.token(12), Error);
  EXPECT_THROW(vocab.token(-1), Error);
}

TEST(Vocabulary, RoundTripsThroughVocabTxt) {
  TempDir dir;
  const Vocabulary vocab = Vocabulary::parse(kBertLikeVocab);
  EXPECT_EQ(vocab.to_text(), kBertLikeVocab);
  const auto path = dir.path() / "sub" / "vocab.txt";
  vocab.save(path);
  EXPECT_EQ(read_file(path), kBertLikeVocab);
  EXPECT_EQ(Vocabulary::load(path).tokens(), vocab.tokens());
}

TEST(Vocabulary, AcceptsAMissingFinalNewlineAndCrlf) {
  const std::vector<std::string> expected{"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", "a"};
  EXPECT_EQ(Vocabulary::parse("[PAD]\n[UNK]\n[CLS]\n[SEP]\n[MASK]\na").tokens(), expected);
  EXPECT_EQ(Vocabulary::parse("[PAD]\r\n[UNK]\r\n[CLS]\r\n[SEP]\r\n[MASK]\r\na\r\n").tokens(),
            expected);
}

TEST(Vocabulary, BadFilesFailNamingTheFileAndLine) {
  TempDir dir;
  const std::string specials = "[PAD]\n[UNK]\n[CLS]\n[SEP]\n[MASK]\n";
  const auto fails = [&](const std::string& name, const std::string& text, const std::string& field,
                         const std::string& part) {
    const auto path = dir.write(name, text);
    expect_data_error([&] { Vocabulary::load(path); }, path.string(), field, part);
  };
  fails("duplicate.txt", specials + "the\nmug\nthe\n", "line 8",
        "duplicate token 'the' (first on line 6)");
  fails("empty_line.txt", specials + "the\n\nmug\n", "line 7", "empty token");
  fails("space.txt", specials + "the mug\n", "line 6", "whitespace");
  fails("utf8.txt", specials + "caf\xE9\n", "line 6", "UTF-8");
  fails("no_mask.txt", "[PAD]\n[UNK]\n[CLS]\n[SEP]\nthe\n", "[MASK]", "special token missing");
  fails("pad_late.txt", "[UNK]\n[PAD]\n[CLS]\n[SEP]\n[MASK]\n", "line 2",
        "[PAD] must be the first");
  fails("empty.txt", "", "[PAD]", "special token missing");
  expect_data_error([&] { Vocabulary::load(dir.path() / "absent.txt"); },
                    (dir.path() / "absent.txt").string(), "", "cannot open");
}

TEST(Vocabulary, FromTokensNamesTheSource) {
  expect_data_error(
      [] {
        Vocabulary::from_tokens({"[PAD]", "[PAD]"}, "mine");
      },
      "mine", "line 2", "duplicate");
}

}  // namespace
}  // namespace hlsm
