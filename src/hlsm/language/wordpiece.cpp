#include "hlsm/language/wordpiece.h"

#include <algorithm>

#include "hlsm/core/error.h"
#include "hlsm/language/basic_tokenizer.h"
#include "hlsm/language/utf8.h"

namespace hlsm {

std::vector<std::string> WordPieceTokenizer::word_pieces(std::string_view word) const {
  const std::vector<std::size_t> bounds = utf8_boundaries(word);
  const std::size_t chars = bounds.size() - 1;
  if (chars > static_cast<std::size_t>(kMaxWordChars)) {
    return {std::string(kUnkToken)};
  }
  std::vector<std::string> pieces;
  std::string candidate;
  for (std::size_t start = 0; start < chars;) {
    // Longest match first: shrink the end until the piece is in the vocabulary.
    std::size_t end = chars;
    for (; end > start; --end) {
      candidate = start > 0 ? std::string(kContinuationPrefix) : std::string();
      candidate.append(word.substr(bounds[start], bounds[end] - bounds[start]));
      if (vocab_.contains(candidate)) {
        break;
      }
    }
    if (end == start) {
      return {std::string(kUnkToken)};  // no piece from here: the whole word is unknown
    }
    pieces.push_back(candidate);
    start = end;
  }
  return pieces;
}

std::vector<std::string> WordPieceTokenizer::tokenize(std::string_view text) const {
  std::vector<std::string> pieces;
  for (const std::string& word : basic_tokenize(text)) {
    for (std::string& piece : word_pieces(word)) {
      pieces.push_back(std::move(piece));
    }
  }
  return pieces;
}

std::vector<int> WordPieceTokenizer::token_ids(std::string_view text) const {
  std::vector<int> ids;
  for (const std::string& piece : tokenize(text)) {
    ids.push_back(*vocab_.find(piece));
  }
  return ids;
}

Encoding WordPieceTokenizer::encode(std::string_view text, int max_length) const {
  if (max_length < 2) {
    throw Error("encode: max_length " + std::to_string(max_length) +
                " leaves no room for [CLS] and [SEP]");
  }
  const std::vector<int> pieces = token_ids(text);
  const std::size_t room = static_cast<std::size_t>(max_length) - 2;
  const std::size_t kept = std::min(pieces.size(), room);
  Encoding encoding;
  encoding.num_pieces = static_cast<int>(pieces.size());
  encoding.truncated = pieces.size() > room;
  encoding.ids.reserve(static_cast<std::size_t>(max_length));
  encoding.ids.push_back(vocab_.cls_id());
  encoding.ids.insert(encoding.ids.end(), pieces.begin(), pieces.begin() + kept);
  encoding.ids.push_back(vocab_.sep_id());
  encoding.attention_mask.assign(encoding.ids.size(), 1);
  encoding.ids.resize(static_cast<std::size_t>(max_length), vocab_.pad_id());
  encoding.attention_mask.resize(static_cast<std::size_t>(max_length), 0);
  return encoding;
}

std::string WordPieceTokenizer::decode(const std::vector<int>& ids) const {
  std::string text;
  for (const int id : ids) {
    const std::string& piece = vocab_.token(id);
    if (id == vocab_.pad_id() || id == vocab_.cls_id() || id == vocab_.sep_id()) {
      continue;
    }
    const std::string_view prefix = kContinuationPrefix;
    if (piece.size() > prefix.size() && piece.compare(0, prefix.size(), prefix) == 0 &&
        !text.empty()) {
      text.append(piece, prefix.size(), std::string::npos);
      continue;
    }
    if (!text.empty()) {
      text += ' ';
    }
    text += piece;
  }
  return text;
}

}  // namespace hlsm
