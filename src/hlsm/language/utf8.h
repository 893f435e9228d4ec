#pragma once
// UTF-8 to code points and back: the tokenizer works on characters, as BERT's does on
// Python strings.

#include <string>
#include <string_view>
#include <vector>

namespace hlsm {

// The replacement character, which stands for each byte of malformed UTF-8.
inline constexpr char32_t kReplacementChar = 0xFFFD;

// The code points of `text`; a malformed or truncated sequence decodes as kReplacementChar.
std::vector<char32_t> decode_utf8(std::string_view text);

// Appends the UTF-8 encoding of `cp` (a code point up to U+10FFFF) to `out`.
void append_utf8(std::string& out, char32_t cp);

// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or values past U+10FFFF).
bool is_valid_utf8(std::string_view text);

// The byte offset where each character of well-formed `text` starts, then text.size().
std::vector<std::size_t> utf8_boundaries(std::string_view text);

}  // namespace hlsm
