#include "hlsm/language/basic_tokenizer.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/language/utf8.h"

namespace hlsm {
namespace {

using Words = std::vector<std::string>;

TEST(BasicTokenizer, LowerCasesAndSplitsOnWhitespace) {
  EXPECT_EQ(basic_tokenize("  Put the\tMUG\n in  the Sink\r\n"),
            (Words{"put", "the", "mug", "in", "the", "sink"}));
  EXPECT_TRUE(basic_tokenize("").empty());
  EXPECT_TRUE(basic_tokenize(" \t\n ").empty());
}

TEST(BasicTokenizer, EachPunctuationCharacterIsItsOwnWord) {
  EXPECT_EQ(basic_tokenize("Hello, world!"), (Words{"hello", ",", "world", "!"}));
  EXPECT_EQ(basic_tokenize("don't"), (Words{"don", "'", "t"}));
  EXPECT_EQ(basic_tokenize("...3.5"), (Words{".", ".", ".", "3", ".", "5"}));
  // BERT counts every non-alphanumeric printable ASCII character as punctuation.
  EXPECT_EQ(basic_tokenize("$5+x=y|z~"), (Words{"$", "5", "+", "x", "=", "y", "|", "z", "~"}));
  // Unicode punctuation: curly quotes, en dash, ellipsis, inverted question mark.
  EXPECT_EQ(basic_tokenize("\u201Cit\u2019s\u201D a\u2013b\u2026 \u00BFque?"),
            (Words{"\u201C", "it", "\u2019", "s", "\u201D", "a", "\u2013", "b", "\u2026", "\u00BF",
                   "que", "?"}));
}

TEST(BasicTokenizer, StripsAccents) {
  EXPECT_EQ(basic_tokenize("Caf\u00E9 \u00D1and\u00FA na\u00EFve fa\u00C7ade"),
            (Words{"cafe", "nandu", "naive", "facade"}));
  // Latin Extended-A, and a decomposed accent (e + U+0301).
  EXPECT_EQ(basic_tokenize("\u0141\u00F3d\u017A \u0160koda \u0130stanbul cafe\u0301"),
            (Words{"\u0142odz", "skoda", "istanbul", "cafe"}));
  // Letters that NFD keeps whole stay, lower-cased.
  EXPECT_EQ(basic_tokenize("Stra\u00DFe \u00C6ON \u00D8re"),
            (Words{"stra\u00DFe", "\u00E6on", "\u00F8re"}));
}

TEST(BasicTokenizer, LowerCasesGreekAndCyrillic) {
  EXPECT_EQ(basic_tokenize("\u0391\u0392\u0393 \u0416\u0401"),
            (Words{"\u03B1\u03B2\u03B3", "\u0436\u0451"}));
}

TEST(BasicTokenizer, CleansControlCharacters) {
  // Backspace (ALFRED's text holds some), NUL, DEL, soft hyphen and zero-width space dropped.
  EXPECT_EQ(basic_tokenize(std::string("mu\bg a\0b c\x7F"
                                       "d",
                                       12)),
            (Words{"mug", "ab", "cd"}));
  EXPECT_EQ(basic_tokenize("soft\u00ADhy zero\u200Bwidth"), (Words{"softhy", "zerowidth"}));
  // Malformed UTF-8 decodes as U+FFFD, which cleaning drops.
  EXPECT_EQ(basic_tokenize("a\xFF"
                           "b \xC3"),
            (Words{"ab"}));
  // Unicode spaces separate words.
  EXPECT_EQ(basic_tokenize("a\u00A0b\u2009c\u3000d"), (Words{"a", "b", "c", "d"}));
}

TEST(BasicTokenizer, CjkIdeographsAreWordsOfTheirOwn) {
  EXPECT_EQ(basic_tokenize("ab\u4E2D\u6587cd"), (Words{"ab", "\u4E2D", "\u6587", "cd"}));
}

TEST(BasicTokenizer, NormalizedTextJoinsTheWordsBySingleSpaces) {
  EXPECT_EQ(normalize_text("  Put the   Mug, in the Sink. "), "put the mug , in the sink .");
  EXPECT_EQ(normalize_text(""), "");
}

TEST(Utf8, DecodesEncodesAndFindsBoundaries) {
  const std::string text = "a\u00E9\u4E2D\U0001F600";
  EXPECT_EQ(decode_utf8(text), (std::vector<char32_t>{U'a', 0xE9, 0x4E2D, 0x1F600}));
  std::string encoded;
  for (const char32_t cp : decode_utf8(text)) {
    append_utf8(encoded, cp);
  }
  EXPECT_EQ(encoded, text);
  EXPECT_EQ(utf8_boundaries(text), (std::vector<std::size_t>{0, 1, 3, 6, 10}));
  EXPECT_TRUE(is_valid_utf8(text));
  EXPECT_TRUE(is_valid_utf8("\uFFFD"));
  // Stray continuation byte, overlong '/', a surrogate, truncated sequence.
  for (const std::string bad : {"\x80", "\xC0\xAF", "\xED\xA0\x80", "\xE4\xB8"}) {
    EXPECT_FALSE(is_valid_utf8(bad)) << bad;
  }
  EXPECT_EQ(decode_utf8("\xE4\xB8"), (std::vector<char32_t>{kReplacementChar, kReplacementChar}));
}

}  // namespace
}  // namespace hlsm
