#include "lm/bpe_encoder.hpp"

#include <algorithm>
#include <queue>

#include "lm/gguf_file.hpp"
#include "lm/utf8.hpp"

namespace saycan::lm {

namespace {

struct Symbol {
  int prev;
  int next;
  std::size_t begin;
  std::size_t length;  // 0 once merged into its left neighbour
  Token id;            // of its text, or -1
};

struct Bigram {
  int left;
  int right;
  int rank;
  std::size_t length;  // of both symbols when it was found; a later change makes it stale
};

struct LowerPriority {
  bool operator()(const Bigram& a, const Bigram& b) const {
    return a.rank > b.rank || (a.rank == b.rank && a.left > b.left);
  }
};

class Merger {
 public:
  Merger(std::string_view word, const Vocabulary& vocabulary, const BpeMerges& merges)
      : word_(word), vocabulary_(vocabulary), merges_(merges) {}

  // Appends the tokens of the pieces the merges leave, in order; a piece that is no token
  // byte by byte, dropping bytes that are no token either.
  void run(std::vector<Token>& out) {
    for (std::size_t at = 0; at < word_.size();) {
      const std::size_t length = std::min(utf8_sequence_length(word_[at]), word_.size() - at);
      const int index = static_cast<int>(symbols_.size());
      symbols_.push_back({index - 1, at + length == word_.size() ? -1 : index + 1, at, length,
                          id_of(word_.substr(at, length))});
      at += length;
    }
    for (int i = 1; i < static_cast<int>(symbols_.size()); ++i) try_bigram(i - 1, i);
    while (!queue_.empty()) {
      const Bigram b = queue_.top();
      queue_.pop();
      Symbol& left = symbols_[static_cast<std::size_t>(b.left)];
      Symbol& right = symbols_[static_cast<std::size_t>(b.right)];
      if (left.length == 0 || right.length == 0 || left.length + right.length != b.length) continue;
      left.length += right.length;
      left.id = id_of(text(b.left));
      right.length = 0;
      left.next = right.next;
      if (right.next >= 0) symbols_[static_cast<std::size_t>(right.next)].prev = b.left;
      try_bigram(left.prev, b.left);
      try_bigram(b.left, left.next);
    }
    for (const Symbol& s : symbols_) {
      if (s.length == 0) continue;
      if (s.id >= 0) {
        out.push_back(s.id);
        continue;
      }
      for (std::size_t i = 0; i < s.length; ++i) {
        if (const Token byte = id_of(word_.substr(s.begin + i, 1)); byte >= 0) out.push_back(byte);
      }
    }
  }

 private:
  Token id_of(std::string_view text) const { return vocabulary_.find(text).value_or(-1); }

  std::string_view text(int index) const {
    const Symbol& s = symbols_[static_cast<std::size_t>(index)];
    return word_.substr(s.begin, s.length);
  }

  void try_bigram(int left, int right) {
    if (left < 0 || right < 0) return;
    const Symbol& l = symbols_[static_cast<std::size_t>(left)];
    const Symbol& r = symbols_[static_cast<std::size_t>(right)];
    const int rank = merges_.rank(l.id, text(left), r.id, text(right), scratch_);
    if (rank < 0) return;
    queue_.push({left, right, rank, l.length + r.length});
  }

  std::string_view word_;
  const Vocabulary& vocabulary_;
  const BpeMerges& merges_;
  std::string scratch_;
  std::vector<Symbol> symbols_;
  std::priority_queue<Bigram, std::vector<Bigram>, LowerPriority> queue_;
};

}  // namespace

BpeMerges BpeMerges::from_gguf(const GgufFile& file, const Vocabulary& vocabulary) {
  BpeMerges merges;
  const auto lines = file.get_array<std::string_view>("tokenizer.ggml.merges");
  merges.by_ids_.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    // Split at the first space after the first byte, as llama.cpp; a line without one merges
    // nothing that can exist.
    const std::size_t space = lines[i].find(' ', 1);
    if (space == std::string_view::npos) continue;
    const std::string_view left = lines[i].substr(0, space);
    const std::string_view right = lines[i].substr(space + 1);
    const auto left_id = vocabulary.find(left);
    const auto right_id = vocabulary.find(right);
    if (left_id && right_id) {
      merges.by_ids_.emplace_back(key(*left_id, *right_id), static_cast<int>(i));
    } else {
      merges.by_text_.emplace(std::string(lines[i]), static_cast<int>(i));
    }
  }
  std::sort(merges.by_ids_.begin(), merges.by_ids_.end());
  const auto same_key = [](const auto& a, const auto& b) { return a.first == b.first; };
  merges.by_ids_.erase(std::unique(merges.by_ids_.begin(), merges.by_ids_.end(), same_key), merges.by_ids_.end());
  return merges;
}

std::uint64_t BpeMerges::key(Token left, Token right) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(left)) << 32) | static_cast<std::uint32_t>(right);
}

int BpeMerges::rank(Token left_id, std::string_view left, Token right_id, std::string_view right,
                    std::string& scratch) const {
  if (left_id >= 0 && right_id >= 0) {
    const std::uint64_t k = key(left_id, right_id);
    const auto it = std::lower_bound(by_ids_.begin(), by_ids_.end(), k,
                                     [](const auto& entry, std::uint64_t value) { return entry.first < value; });
    return it != by_ids_.end() && it->first == k ? it->second : -1;
  }
  if (by_text_.empty()) return -1;
  scratch.assign(left);
  scratch += ' ';
  scratch += right;
  const auto it = by_text_.find(scratch);
  return it == by_text_.end() ? -1 : it->second;
}

void bpe_encode_word(std::string_view word, const Vocabulary& vocabulary, const BpeMerges& merges, bool ignore_merges,
                     std::vector<Token>& out) {
  if (ignore_merges) {
    if (const auto token = vocabulary.find(word)) {
      out.push_back(*token);
      return;
    }
  }
  Merger(word, vocabulary, merges).run(out);
}

}  // namespace saycan::lm
