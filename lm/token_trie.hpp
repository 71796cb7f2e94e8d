#pragma once
// Token sequences as a prefix trie: one node per distinct non-empty prefix, so that the
// candidates "pick up the apple" and "pick up the coke can" share the nodes of "pick up the".
//
//   TokenTrie trie(candidates);
//   for (const TokenTrie::Node& node : trie.nodes()) ...   // parents come before children
//   std::vector<std::size_t> path = trie.path(2);          // candidate 2's nodes, first to last
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "lm/tokenizer.hpp"

namespace saycan::lm {

class TokenTrie {
 public:
  struct Node {
    Token token = 0;
    std::int32_t parent = -1;  // index of the node before, -1 for a sequence's first token
    std::size_t depth = 0;     // 0 for a first token
    bool has_children = false;
  };

  explicit TokenTrie(std::span<const std::vector<Token>> sequences);

  const std::vector<Node>& nodes() const { return nodes_; }
  std::size_t depth() const;  // the longest sequence's length
  // The nodes of sequence i's tokens, in order; empty for an empty sequence.
  std::vector<std::size_t> path(std::size_t sequence) const;

 private:
  std::vector<Node> nodes_;
  std::vector<std::int32_t> last_;  // each sequence's last node, -1 when it is empty
};

}  // namespace saycan::lm
