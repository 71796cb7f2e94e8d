#pragma once
// The loop both BPE tokenizers share: split a text into UTF-8 characters, then keep merging
// the adjacent pair of highest priority, the leftmost of equals first, until no pair may
// merge. They differ only in a pair's priority: for SentencePiece the score of the token the
// pair makes, for byte-level BPE the pair's rank in the merge list (lower first).
#include <cstddef>
#include <optional>
#include <queue>
#include <string_view>
#include <vector>

#include "lm/utf8.hpp"
#include "lm/vocabulary.hpp"

namespace saycan::lm {

// A piece of the text the merges left, [begin, begin + length), and its token if it is one.
struct MergedPiece {
  std::size_t begin;
  std::size_t length;
  std::optional<Token> token;
};

// The pieces of `text`, in order. priority(left, right, pair) gives whether and how urgently
// the adjacent pieces left and right (whose text together is `pair`) merge, as an
// std::optional<double>.
template <class Priority>
std::vector<MergedPiece> merge_pairs(std::string_view text, const Vocabulary& vocabulary, Priority priority) {
  struct Symbol {
    MergedPiece piece;  // length 0 once merged into its left neighbour
    int prev;
    int next;
  };
  struct Pair {
    int left;
    int right;
    double priority;
    std::size_t length;  // of both pieces when it was found; a later change makes it stale
  };
  const auto lower = [](const Pair& a, const Pair& b) {
    return a.priority < b.priority || (a.priority == b.priority && a.left > b.left);
  };
  std::vector<Symbol> symbols;
  std::priority_queue<Pair, std::vector<Pair>, decltype(lower)> queue(lower);
  const auto at = [&](int index) -> Symbol& { return symbols[static_cast<std::size_t>(index)]; };
  const auto consider = [&](int left, int right) {
    if (left < 0 || right < 0) return;
    const MergedPiece& l = at(left).piece;
    const MergedPiece& r = at(right).piece;
    if (const std::optional<double> p = priority(l, r, text.substr(l.begin, l.length + r.length))) {
      queue.push({left, right, *p, l.length + r.length});
    }
  };

  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t length = std::min(utf8_sequence_length(text[begin]), text.size() - begin);
    const int index = static_cast<int>(symbols.size());
    const int next = begin + length == text.size() ? -1 : index + 1;
    symbols.push_back({{begin, length, vocabulary.find(text.substr(begin, length))}, index - 1, next});
    begin += length;
  }
  for (int i = 1; i < static_cast<int>(symbols.size()); ++i) consider(i - 1, i);
  while (!queue.empty()) {
    const Pair p = queue.top();
    queue.pop();
    Symbol& left = at(p.left);
    Symbol& right = at(p.right);
    if (left.piece.length == 0 || right.piece.length == 0 || left.piece.length + right.piece.length != p.length) {
      continue;
    }
    left.piece.length += right.piece.length;
    left.piece.token = vocabulary.find(text.substr(left.piece.begin, left.piece.length));
    right.piece.length = 0;
    left.next = right.next;
    if (right.next >= 0) at(right.next).prev = p.left;
    consider(left.prev, p.left);
    consider(p.left, left.next);
  }

  std::vector<MergedPiece> pieces;
  for (const Symbol& s : symbols) {
    if (s.piece.length > 0) pieces.push_back(s.piece);
  }
  return pieces;
}

}  // namespace saycan::lm
