#pragma once
// A WordPiece vocabulary in BERT's vocab.txt format: one token per line, its id the line
// number counted from 0, so a bert-base-uncased vocab.txt loads as well as a trained one.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace hlsm {

// BERT's special tokens. [PAD] must be id 0 (padding and attention masks rely on it).
inline constexpr std::string_view kPadToken = "[PAD]";
inline constexpr std::string_view kUnkToken = "[UNK]";
inline constexpr std::string_view kClsToken = "[CLS]";
inline constexpr std::string_view kSepToken = "[SEP]";
inline constexpr std::string_view kMaskToken = "[MASK]";
// The prefix of a piece that continues a word ("##ing").
inline constexpr std::string_view kContinuationPrefix = "##";

class Vocabulary {
 public:
  // Checks `tokens` (id = index): each non-empty well-formed UTF-8 without whitespace, none
  // twice, the five special tokens present and [PAD] first. Throws DataError naming
  // `source` (a file name, or "" for <input>) and the 1-based line.
  static Vocabulary from_tokens(std::vector<std::string> tokens, const std::string& source = "");

  // Parses vocab.txt text ('\n'-separated lines, a final newline optional, a '\r' before
  // it dropped) and checks it as from_tokens does.
  static Vocabulary parse(std::string_view text, const std::string& source = "");

  // Reads and checks a vocab.txt file; errors name the file and line.
  static Vocabulary load(const std::filesystem::path& path);

  // The vocab.txt text: each token followed by a newline.
  std::string to_text() const;

  // Writes vocab.txt atomically (a reader never sees half of it).
  void save(const std::filesystem::path& path) const;

  int size() const { return static_cast<int>(tokens_.size()); }
  const std::vector<std::string>& tokens() const { return tokens_; }
  // The token of `id`; throws hlsm::Error when out of range.
  const std::string& token(int id) const;
  // The id of `token`, if present.
  std::optional<int> find(const std::string& token) const;
  bool contains(const std::string& token) const { return ids_.count(token) != 0; }

  int pad_id() const { return 0; }
  int unk_id() const { return unk_id_; }
  int cls_id() const { return cls_id_; }
  int sep_id() const { return sep_id_; }
  int mask_id() const { return mask_id_; }

 private:
  Vocabulary() = default;  // only through from_tokens, so every vocabulary is checked

  std::vector<std::string> tokens_;
  std::unordered_map<std::string, int> ids_;
  int unk_id_ = -1;
  int cls_id_ = -1;
  int sep_id_ = -1;
  int mask_id_ = -1;
};

}  // namespace hlsm
