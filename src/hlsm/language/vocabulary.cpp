#include "hlsm/language/vocabulary.h"

#include <utility>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/language/utf8.h"

namespace hlsm {

namespace {

std::string line_field(std::size_t index) {
  return "line " + std::to_string(index + 1);
}

// Why `token` cannot be a vocabulary entry, or "" when it can.
std::string token_problem(const std::string& token) {
  if (token.empty()) {
    return "empty token";
  }
  if (!is_valid_utf8(token)) {
    return "token is not well-formed UTF-8";
  }
  for (const char c : token) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      return "token '" + token + "' holds whitespace";
    }
  }
  return "";
}

}  // namespace

Vocabulary Vocabulary::from_tokens(std::vector<std::string> tokens, const std::string& source) {
  Vocabulary vocab;
  vocab.ids_.reserve(tokens.size());
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (const std::string problem = token_problem(tokens[i]); !problem.empty()) {
      throw DataError(source, line_field(i), problem);
    }
    const auto [it, inserted] = vocab.ids_.emplace(tokens[i], static_cast<int>(i));
    if (!inserted) {
      throw DataError(source, line_field(i),
                      "duplicate token '" + tokens[i] + "' (first on " +
                          line_field(static_cast<std::size_t>(it->second)) + ")");
    }
  }
  vocab.tokens_ = std::move(tokens);
  const auto special = [&](std::string_view name) {
    const auto id = vocab.find(std::string(name));
    if (!id) {
      throw DataError(source, std::string(name), "special token missing from the vocabulary");
    }
    return *id;
  };
  if (const int pad = special(kPadToken); pad != 0) {
    throw DataError(source, line_field(static_cast<std::size_t>(pad)),
                    "[PAD] must be the first token (id 0)");
  }
  vocab.unk_id_ = special(kUnkToken);
  vocab.cls_id_ = special(kClsToken);
  vocab.sep_id_ = special(kSepToken);
  vocab.mask_id_ = special(kMaskToken);
  return vocab;
}

Vocabulary Vocabulary::parse(std::string_view text, const std::string& source) {
  std::vector<std::string> tokens;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      end = text.size();
    }
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
    }
    tokens.emplace_back(line);
    start = end + 1;
  }
  return from_tokens(std::move(tokens), source);
}

Vocabulary Vocabulary::load(const std::filesystem::path& path) {
  return parse(read_file(path), path.string());
}

std::string Vocabulary::to_text() const {
  std::string text;
  for (const std::string& token : tokens_) {
    text += token;
    text += '\n';
  }
  return text;
}

void Vocabulary::save(const std::filesystem::path& path) const {
  write_file_atomically(path, to_text());
}

const std::string& Vocabulary::token(int id) const {
  if (id < 0 || id >= size()) {
    throw Error("token id " + std::to_string(id) + " is outside the vocabulary (size " +
                std::to_string(size()) + ")");
  }
  return tokens_[static_cast<std::size_t>(id)];
}

std::optional<int> Vocabulary::find(const std::string& token) const {
  const auto it = ids_.find(token);
  if (it == ids_.end()) {
    return std::nullopt;
  }
  return it->second;
}

}  // namespace hlsm
