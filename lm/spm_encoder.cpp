#include "lm/spm_encoder.hpp"

#include <algorithm>
#include <optional>
#include <queue>

#include "lm/utf8.hpp"

namespace saycan::lm {

namespace {

// The byte token of `byte`: <0xNN>, else the byte itself as a token, else the unknown token.
std::optional<Token> spm_byte_token(const Vocabulary& vocabulary, unsigned char byte) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const char name[] = {'<', '0', 'x', kHex[byte >> 4], kHex[byte & 15], '>'};
  if (const auto token = vocabulary.find(std::string_view(name, sizeof name))) return token;
  const char raw = static_cast<char>(byte);
  if (const auto token = vocabulary.find(std::string_view(&raw, 1))) return token;
  // llama.cpp throws here; a vocabulary without byte tokens still has its unknown token.
  return vocabulary.special_ids().unknown;
}

// A run of the text, linked to its neighbours; merged-away symbols keep length 0.
struct Symbol {
  int prev;
  int next;
  std::size_t begin;
  std::size_t length;
};

struct Bigram {
  int left;
  int right;
  float score;
  std::size_t length;  // of both symbols when it was found; a later change makes it stale
};

struct LowerPriority {
  bool operator()(const Bigram& a, const Bigram& b) const {
    return a.score < b.score || (a.score == b.score && a.left > b.left);
  }
};

class Merger {
 public:
  Merger(std::string_view text, const Vocabulary& vocabulary) : text_(text), vocabulary_(vocabulary) {}

  void run(std::vector<Token>& out) {
    for (std::size_t at = 0; at < text_.size();) {
      const std::size_t length = std::min(utf8_sequence_length(text_[at]), text_.size() - at);
      const int index = static_cast<int>(symbols_.size());
      symbols_.push_back({index - 1, at + length == text_.size() ? -1 : index + 1, at, length});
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
    for (int i = symbols_.empty() ? -1 : 0; i != -1; i = symbols_[static_cast<std::size_t>(i)].next) {
      const Symbol& s = symbols_[static_cast<std::size_t>(i)];
      const std::string_view piece = text_.substr(s.begin, s.length);
      if (const auto token = vocabulary_.find(piece)) {
        out.push_back(*token);
        continue;
      }
      for (const char c : piece) {
        if (const auto byte = spm_byte_token(vocabulary_, static_cast<unsigned char>(c))) out.push_back(*byte);
      }
    }
  }

 private:
  void try_bigram(int left, int right) {
    if (left < 0 || right < 0) return;
    const Symbol& l = symbols_[static_cast<std::size_t>(left)];
    const std::size_t length = l.length + symbols_[static_cast<std::size_t>(right)].length;
    const auto token = vocabulary_.find(text_.substr(l.begin, length));
    if (!token) return;
    queue_.push({left, right, vocabulary_.score(*token), length});
  }

  std::string_view text_;
  const Vocabulary& vocabulary_;
  std::vector<Symbol> symbols_;
  std::priority_queue<Bigram, std::vector<Bigram>, LowerPriority> queue_;
};

}  // namespace

void spm_encode(std::string_view text, const Vocabulary& vocabulary, std::vector<Token>& out) {
  Merger(text, vocabulary).run(out);
}

}  // namespace saycan::lm
