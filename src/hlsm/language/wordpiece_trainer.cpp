#include "hlsm/language/wordpiece_trainer.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <queue>
#include <set>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "hlsm/language/basic_tokenizer.h"
#include "hlsm/language/utf8.h"
#include "hlsm/language/wordpiece.h"

namespace hlsm {

namespace {

using PairKey = std::uint64_t;

PairKey pair_key(int first, int second) {
  return (static_cast<PairKey>(static_cast<std::uint32_t>(first)) << 32) |
         static_cast<std::uint32_t>(second);
}

struct Word {
  std::vector<int> symbols;  // piece ids
  long long count = 0;
};

struct Candidate {
  long long count = 0;
  int first = 0;
  int second = 0;
};

// The BPE merge loop over the distinct words, with pair counts kept up to date per merge
// and a heap of candidates whose stale entries (count since changed) are skipped.
class Merger {
 public:
  Merger(std::vector<Word> words, std::vector<std::string> tokens)
      : words_(std::move(words)), tokens_(std::move(tokens)), heap_(Order{&tokens_}) {
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      ids_.emplace(tokens_[i], static_cast<int>(i));
    }
    std::vector<PairKey> touched;
    for (std::size_t w = 0; w < words_.size(); ++w) {
      count_pairs(w, +1, touched);
    }
    push_candidates(touched);
  }

  // Merges the most frequent pair while the vocabulary is below `target`; returns the
  // number of merges.
  int run(int target, long long min_frequency) {
    int merges = 0;
    while (static_cast<int>(tokens_.size()) < target) {
      const auto best = pop_best();
      if (!best || best->count < min_frequency) {
        break;
      }
      merge(*best);
      ++merges;
    }
    return merges;
  }

  std::vector<std::string> take_tokens() { return std::move(tokens_); }

 private:
  // Heap order: the higher count first, then the pair whose pieces sort first.
  struct Order {
    const std::vector<std::string>* tokens;
    bool operator()(const Candidate& a, const Candidate& b) const {
      if (a.count != b.count) {
        return a.count < b.count;
      }
      const auto& t = *tokens;
      if (t[a.first] != t[b.first]) {
        return t[a.first] > t[b.first];
      }
      return t[a.second] > t[b.second];
    }
  };

  // Adds (sign +1) or removes (-1) word w's adjacent pairs from the counts.
  void count_pairs(std::size_t w, int sign, std::vector<PairKey>& touched) {
    const Word& word = words_[w];
    for (std::size_t i = 0; i + 1 < word.symbols.size(); ++i) {
      const PairKey key = pair_key(word.symbols[i], word.symbols[i + 1]);
      pair_counts_[key] += sign * word.count;
      touched.push_back(key);
      if (sign > 0) {
        pair_words_[key].push_back(static_cast<int>(w));
      }
    }
  }

  void push_candidates(std::vector<PairKey>& touched) {
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (const PairKey key : touched) {
      if (const long long count = pair_counts_[key]; count > 0) {
        heap_.push({count, static_cast<int>(key >> 32), static_cast<int>(key & 0xFFFFFFFFu)});
      }
    }
  }

  std::optional<Candidate> pop_best() {
    while (!heap_.empty()) {
      const Candidate top = heap_.top();
      heap_.pop();
      if (pair_counts_[pair_key(top.first, top.second)] == top.count) {
        return top;
      }
    }
    return std::nullopt;
  }

  // The piece of a merged pair: the second is always a continuation ("##...").
  int merged_id(const Candidate& pair) {
    std::string merged = tokens_[pair.first] + tokens_[pair.second].substr(2);
    const auto [it, inserted] = ids_.emplace(merged, static_cast<int>(tokens_.size()));
    if (inserted) {
      tokens_.push_back(std::move(merged));
    }
    return it->second;
  }

  void merge(const Candidate& pair) {
    const int merged = merged_id(pair);
    std::vector<int> where = std::move(pair_words_[pair_key(pair.first, pair.second)]);
    std::sort(where.begin(), where.end());
    where.erase(std::unique(where.begin(), where.end()), where.end());
    std::vector<PairKey> touched;
    for (const int w : where) {
      std::vector<int>& symbols = words_[static_cast<std::size_t>(w)].symbols;
      std::vector<int> rewritten;
      rewritten.reserve(symbols.size());
      for (std::size_t i = 0; i < symbols.size(); ++i) {
        if (i + 1 < symbols.size() && symbols[i] == pair.first && symbols[i + 1] == pair.second) {
          rewritten.push_back(merged);
          ++i;
        } else {
          rewritten.push_back(symbols[i]);
        }
      }
      if (rewritten.size() == symbols.size()) {
        continue;  // a stale entry: the pair left this word in an earlier merge
      }
      count_pairs(static_cast<std::size_t>(w), -1, touched);
      symbols = std::move(rewritten);
      count_pairs(static_cast<std::size_t>(w), +1, touched);
    }
    push_candidates(touched);
  }

  std::vector<Word> words_;
  std::vector<std::string> tokens_;
  std::unordered_map<std::string, int> ids_;
  std::unordered_map<PairKey, long long> pair_counts_;
  std::unordered_map<PairKey, std::vector<int>> pair_words_;
  std::priority_queue<Candidate, std::vector<Candidate>, Order> heap_;
};

// The distinct words of `texts` (at most kMaxWordChars characters), sorted, with counts.
std::vector<std::pair<std::string, long long>> count_words(const std::vector<std::string>& texts,
                                                           long long& occurrences) {
  std::unordered_map<std::string, long long> counts;
  occurrences = 0;
  for (const std::string& text : texts) {
    for (std::string& word : basic_tokenize(text)) {
      ++counts[std::move(word)];
      ++occurrences;
    }
  }
  std::vector<std::pair<std::string, long long>> sorted;
  for (auto& [word, count] : counts) {
    if (utf8_boundaries(word).size() - 1 <= static_cast<std::size_t>(kMaxWordChars)) {
      sorted.emplace_back(word, count);
    }
  }
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

}  // namespace

WordPieceTraining train_wordpiece(const std::vector<std::string>& texts,
                                  const WordPieceTrainerOptions& options) {
  long long occurrences = 0;
  const auto counted = count_words(texts, occurrences);

  std::set<char32_t> alphabet;
  for (const auto& entry : counted) {
    const std::vector<char32_t> chars = decode_utf8(entry.first);
    alphabet.insert(chars.begin(), chars.end());
  }
  std::vector<std::string> tokens;
  for (const std::string_view special : {kPadToken, kUnkToken, kClsToken, kSepToken, kMaskToken}) {
    tokens.emplace_back(special);
  }
  std::unordered_map<char32_t, int> start_id;
  std::unordered_map<char32_t, int> continuation_id;
  for (const char32_t cp : alphabet) {
    start_id[cp] = static_cast<int>(tokens.size());
    append_utf8(tokens.emplace_back(), cp);
  }
  for (const char32_t cp : alphabet) {
    continuation_id[cp] = static_cast<int>(tokens.size());
    append_utf8(tokens.emplace_back(kContinuationPrefix), cp);
  }

  std::vector<Word> words;
  words.reserve(counted.size());
  for (const auto& [text, count] : counted) {
    Word& word = words.emplace_back();
    word.count = count;
    for (const char32_t cp : decode_utf8(text)) {
      word.symbols.push_back(word.symbols.empty() ? start_id[cp] : continuation_id[cp]);
    }
  }
  Merger merger(std::move(words), std::move(tokens));
  const int merges = merger.run(options.vocab_size, options.min_frequency);
  return {Vocabulary::from_tokens(merger.take_tokens(), "<trained vocabulary>"), occurrences,
          static_cast<int>(counted.size()), static_cast<int>(alphabet.size()), merges};
}

}  // namespace hlsm
