#pragma once
// BERT's BasicTokenizer for bert-base-uncased (do_lower_case): cleaning, lower-casing,
// accent stripping and splitting on whitespace and punctuation, before WordPiece.

#include <string>
#include <string_view>
#include <vector>

namespace hlsm {

// The words of `text`, as BERT's BasicTokenizer gives them: NUL, U+FFFD (and so malformed
// UTF-8) and control characters dropped; whitespace separates words; letters lower-cased
// and accents stripped (ASCII, Latin-1, Latin Extended-A, basic Greek and Cyrillic); each
// punctuation character (ASCII symbols and Unicode punctuation) and each CJK ideograph its
// own word. Special tokens in the text ("[CLS]") are split like any other text.
std::vector<std::string> basic_tokenize(std::string_view text);

// The normalised text: basic_tokenize's words joined by single spaces. What
// WordPieceTokenizer::decode gives back for text it encodes without [UNK] or truncation.
std::string normalize_text(std::string_view text);

}  // namespace hlsm
