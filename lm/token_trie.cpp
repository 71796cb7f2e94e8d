#include "lm/token_trie.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace saycan::lm {

TokenTrie::TokenTrie(std::span<const std::vector<Token>> sequences) {
  std::map<std::pair<std::int32_t, Token>, std::int32_t> children;  // (parent, token) -> node
  last_.reserve(sequences.size());
  for (const std::vector<Token>& sequence : sequences) {
    std::int32_t node = -1;
    for (Token token : sequence) {
      const auto [it, added] = children.try_emplace({node, token}, static_cast<std::int32_t>(nodes_.size()));
      if (added) {
        const std::size_t depth = node < 0 ? 0 : nodes_[static_cast<std::size_t>(node)].depth + 1;
        if (node >= 0) nodes_[static_cast<std::size_t>(node)].has_children = true;
        nodes_.push_back({token, node, depth, false});
      }
      node = it->second;
    }
    last_.push_back(node);
  }
}

std::size_t TokenTrie::depth() const {
  std::size_t depth = 0;
  for (const Node& node : nodes_) depth = std::max(depth, node.depth + 1);
  return depth;
}

std::vector<std::size_t> TokenTrie::path(std::size_t sequence) const {
  std::vector<std::size_t> nodes;
  for (std::int32_t node = last_.at(sequence); node >= 0; node = nodes_[static_cast<std::size_t>(node)].parent) {
    nodes.push_back(static_cast<std::size_t>(node));
  }
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

}  // namespace saycan::lm
