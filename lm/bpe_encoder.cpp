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
  Merger(std::string_view word, const BpeMerges& merges) : word_(word), merges_(merges) {}

  // The pieces the merges leave, in order.
  std::vector<std::string_view> run() {
    for (std::size_t at = 0; at < word_.size();) {
      const std::size_t length = std::min(utf8_sequence_length(word_[at]), word_.size() - at);
      const int index = static_cast<int>(symbols_.size());
      symbols_.push_back({index - 1, at + length == word_.size() ? -1 : index + 1, at, length});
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
      right.length = 0;
      left.next = right.next;
      if (right.next >= 0) symbols_[static_cast<std::size_t>(right.next)].prev = b.left;
      try_bigram(left.prev, b.left);
      try_bigram(b.left, left.next);
    }
    std::vector<std::string_view> pieces;
    for (const Symbol& s : symbols_) {
      if (s.length > 0) pieces.push_back(word_.substr(s.begin, s.length));
    }
    return pieces;
  }

 private:
  std::string_view text(int index) const {
    const Symbol& s = symbols_[static_cast<std::size_t>(index)];
    return word_.substr(s.begin, s.length);
  }

  void try_bigram(int left, int right) {
    if (left < 0 || right < 0) return;
    const int rank = merges_.rank(text(left), text(right), scratch_);
    if (rank < 0) return;
    queue_.push({left, right, rank, text(left).size() + text(right).size()});
  }

  std::string_view word_;
  const BpeMerges& merges_;
  std::string scratch_;
  std::vector<Symbol> symbols_;
  std::priority_queue<Bigram, std::vector<Bigram>, LowerPriority> queue_;
};

}  // namespace

BpeMerges BpeMerges::from_gguf(const GgufFile& file) {
  BpeMerges merges;
  const auto lines = file.get_array<std::string_view>("tokenizer.ggml.merges");
  merges.ranks_.reserve(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    // A line without a separating space (after its first byte) merges nothing that exists.
    if (lines[i].find(' ', 1) == std::string_view::npos) continue;
    merges.ranks_.emplace(std::string(lines[i]), static_cast<int>(i));
  }
  return merges;
}

int BpeMerges::rank(std::string_view left, std::string_view right, std::string& scratch) const {
  scratch.assign(left);
  scratch += ' ';
  scratch += right;
  const auto it = ranks_.find(scratch);
  return it == ranks_.end() ? -1 : it->second;
}

void bpe_encode_word(std::string_view word, const Vocabulary& vocabulary, const BpeMerges& merges, bool ignore_merges,
                     std::vector<Token>& out) {
  if (ignore_merges) {
    if (const auto token = vocabulary.find(word)) {
      out.push_back(*token);
      return;
    }
  }
  for (const std::string_view piece : Merger(word, merges).run()) {
    if (const auto token = vocabulary.find(piece)) {
      out.push_back(*token);
      continue;
    }
    for (std::size_t i = 0; i < piece.size(); ++i) {
      if (const auto byte = vocabulary.find(piece.substr(i, 1))) out.push_back(*byte);
    }
  }
}

}  // namespace saycan::lm
