#include "hlsm/language/basic_tokenizer.h"

#include "hlsm/language/utf8.h"

namespace hlsm {

namespace {

// What separates words: BERT's _is_whitespace (space, tab, newline, carriage return,
// Unicode category Zs) and the line and paragraph separators its str.split() splits on.
bool is_whitespace(char32_t cp) {
  return cp == U' ' || cp == U'\t' || cp == U'\n' || cp == U'\r' || cp == 0xA0 || cp == 0x1680 ||
         (cp >= 0x2000 && cp <= 0x200A) || cp == 0x2028 || cp == 0x2029 || cp == 0x202F ||
         cp == 0x205F || cp == 0x3000;
}

// BERT's _is_control: Unicode category C* (control, format, private use), tab, newline
// and carriage return excepted (they are whitespace).
bool is_control(char32_t cp) {
  if (cp == U'\t' || cp == U'\n' || cp == U'\r') {
    return false;
  }
  return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0xAD || (cp >= 0x600 && cp <= 0x605) ||
         cp == 0x61C || cp == 0x6DD || cp == 0x70F || cp == 0x180E ||
         (cp >= 0x200B && cp <= 0x200F) || (cp >= 0x202A && cp <= 0x202E) ||
         (cp >= 0x2060 && cp <= 0x206F) || cp == 0xFEFF || cp == 0xFF00 ||
         (cp >= 0xFFF9 && cp <= 0xFFFB) || (cp >= 0xE000 && cp <= 0xF8FF) || cp >= 0xF0000;
}

// BERT's _is_punctuation: every non-alphanumeric printable ASCII character, and Unicode
// category P* (Latin-1's, General Punctuation's, CJK and full-width punctuation).
bool is_punctuation(char32_t cp) {
  if ((cp >= 33 && cp <= 47) || (cp >= 58 && cp <= 64) || (cp >= 91 && cp <= 96) ||
      (cp >= 123 && cp <= 126)) {
    return true;
  }
  return cp == 0xA1 || cp == 0xA7 || cp == 0xAB || cp == 0xB6 || cp == 0xB7 || cp == 0xBB ||
         cp == 0xBF || (cp >= 0x2010 && cp <= 0x2027) || (cp >= 0x2030 && cp <= 0x2043) ||
         (cp >= 0x2045 && cp <= 0x2051) || (cp >= 0x2053 && cp <= 0x205E) ||
         (cp >= 0x3001 && cp <= 0x3003) || (cp >= 0x3008 && cp <= 0x3011) ||
         (cp >= 0x3014 && cp <= 0x301F) || cp == 0x3030 || cp == 0x303D ||
         (cp >= 0xFF01 && cp <= 0xFF03) || (cp >= 0xFF05 && cp <= 0xFF0A) ||
         (cp >= 0xFF0C && cp <= 0xFF0F) || cp == 0xFF1A || cp == 0xFF1B || cp == 0xFF1F ||
         cp == 0xFF20 || (cp >= 0xFF3B && cp <= 0xFF3D) || cp == 0xFF3F || cp == 0xFF5B ||
         cp == 0xFF5D || (cp >= 0xFF5F && cp <= 0xFF65);
}

// BERT's _is_chinese_char: the CJK Unified Ideographs blocks, each character its own word.
bool is_cjk(char32_t cp) {
  return (cp >= 0x4E00 && cp <= 0x9FFF) || (cp >= 0x3400 && cp <= 0x4DBF) ||
         (cp >= 0x20000 && cp <= 0x2A6DF) || (cp >= 0x2A700 && cp <= 0x2B73F) ||
         (cp >= 0x2B740 && cp <= 0x2B81F) || (cp >= 0x2B820 && cp <= 0x2CEAF) ||
         (cp >= 0xF900 && cp <= 0xFAFF) || (cp >= 0x2F800 && cp <= 0x2FA1F);
}

// Python's str.lower for ASCII, Latin-1, Latin Extended-A and full-width Latin; of Greek
// and Cyrillic, the capitals of the basic alphabets only.
// U+0130 (İ) lowers to "i" + U+0307, whose accent stripping then drops: "i" here.
char32_t to_lower(char32_t cp) {
  if ((cp >= U'A' && cp <= U'Z') || (cp >= 0xC0 && cp <= 0xDE && cp != 0xD7) ||
      (cp >= 0xFF21 && cp <= 0xFF3A)) {
    return cp + 0x20;
  }
  if (cp == 0x130) {
    return U'i';
  }
  if (cp == 0x178) {
    return 0xFF;
  }
  const bool even_upper =
      (cp >= 0x100 && cp <= 0x12F) || (cp >= 0x132 && cp <= 0x137) || (cp >= 0x14A && cp <= 0x177);
  const bool odd_upper = (cp >= 0x139 && cp <= 0x148) || (cp >= 0x179 && cp <= 0x17E);
  if ((even_upper && cp % 2 == 0) || (odd_upper && cp % 2 == 1)) {
    return cp + 1;
  }
  if ((cp >= 0x391 && cp <= 0x3A9 && cp != 0x3A2) || (cp >= 0x410 && cp <= 0x42F)) {
    return cp + 0x20;
  }
  if (cp >= 0x400 && cp <= 0x40F) {
    return cp + 0x50;
  }
  return cp;
}

// The base letter of each character U+0100..U+017F under NFD; '.' where NFD keeps it.
constexpr std::string_view kLatinExtendedABase =
    "aaaaaaccccccccdd..eeeeeeeeeegggggggghh..iiiiiiiii...jjkk.llllll....nnnnnn...oooooo.."
    "rrrrrrsssssssstttt..uuuuuuuuuuuuwwyyyzzzzzz.";

// BERT's _run_strip_accents for one lower-case character: its NFD base letter (Latin-1 and
// Latin Extended-A), or 0 for a combining mark (category Mn: U+0300..U+036F and the
// ideographic tone marks), which is dropped.
char32_t strip_accent(char32_t cp) {
  if ((cp >= 0x300 && cp <= 0x36F) || (cp >= 0x302A && cp <= 0x302D)) {
    return 0;
  }
  if (cp >= 0xE0 && cp <= 0xFF) {
    // The Latin-1 lower-case letters à..ÿ; '.' where NFD keeps the letter (æ ð ÷ ø þ).
    constexpr std::string_view kBase = "aaaaaa.ceeeeiiii.nooooo..uuuuy.y";
    const char base = kBase[cp - 0xE0];
    return base == '.' ? cp : static_cast<char32_t>(base);
  }
  if (cp >= 0x100 && cp <= 0x17F) {
    const char base = kLatinExtendedABase[cp - 0x100];
    return base == '.' ? cp : static_cast<char32_t>(base);
  }
  return cp;
}

}  // namespace

std::vector<std::string> basic_tokenize(std::string_view text) {
  std::vector<std::string> words;
  std::string word;
  const auto end_word = [&] {
    if (!word.empty()) {
      words.push_back(std::move(word));
      word.clear();
    }
  };
  for (char32_t cp : decode_utf8(text)) {
    if (cp == 0 || cp == kReplacementChar || is_control(cp)) {
      continue;
    }
    if (is_whitespace(cp)) {
      end_word();
      continue;
    }
    cp = is_cjk(cp) ? cp : strip_accent(to_lower(cp));
    if (cp == 0) {
      continue;
    }
    if (is_cjk(cp) || is_punctuation(cp)) {
      end_word();
      append_utf8(word, cp);
      end_word();
      continue;
    }
    append_utf8(word, cp);
  }
  end_word();
  return words;
}

std::string normalize_text(std::string_view text) {
  std::string out;
  for (const std::string& word : basic_tokenize(text)) {
    if (!out.empty()) {
      out += ' ';
    }
    out += word;
  }
  return out;
}

}  // namespace hlsm
