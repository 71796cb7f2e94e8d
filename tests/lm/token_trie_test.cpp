// The candidates' prefix trie: one node per distinct prefix, parents first, paths back.
#include "lm/token_trie.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

namespace saycan::lm {
namespace {

using ::testing::ElementsAre;

TEST(TokenTrie, SharesPrefixesAndListsParentsFirst) {
  const std::vector<std::vector<Token>> sequences = {{5, 6, 7}, {5, 6, 8}, {5, 9}, {4}, {5, 6, 7}, {5, 6}, {}};
  const TokenTrie trie(sequences);
  // 5, 6, 7, 8, 9, 4
  ASSERT_EQ(trie.nodes().size(), 6u);
  for (std::size_t i = 0; i < trie.nodes().size(); ++i) {
    const TokenTrie::Node& node = trie.nodes()[i];
    EXPECT_LT(node.parent, static_cast<std::int32_t>(i));
    EXPECT_EQ(node.depth, node.parent < 0 ? 0 : trie.nodes()[static_cast<std::size_t>(node.parent)].depth + 1);
  }
  EXPECT_THAT(trie.path(0), ElementsAre(0, 1, 2));
  EXPECT_THAT(trie.path(1), ElementsAre(0, 1, 3));
  EXPECT_THAT(trie.path(2), ElementsAre(0, 4));
  EXPECT_THAT(trie.path(3), ElementsAre(5));
  EXPECT_THAT(trie.path(4), ElementsAre(0, 1, 2));  // a duplicate ends at the same node
  EXPECT_THAT(trie.path(5), ElementsAre(0, 1));     // a prefix of others ends inside
  EXPECT_TRUE(trie.path(6).empty());
  EXPECT_EQ(trie.nodes()[3].token, 8);
  EXPECT_EQ(trie.nodes()[3].parent, 1);
  EXPECT_TRUE(trie.nodes()[0].has_children);
  EXPECT_TRUE(trie.nodes()[1].has_children);
  EXPECT_FALSE(trie.nodes()[2].has_children);
  EXPECT_FALSE(trie.nodes()[5].has_children);
  EXPECT_EQ(trie.depth(), 3u);
}

TEST(TokenTrie, TheSameTokenUnderDifferentParentsIsDifferentNodes) {
  const std::vector<std::vector<Token>> sequences = {{1, 2}, {2, 2}, {1, 1, 2}};
  const TokenTrie trie(sequences);
  EXPECT_EQ(trie.nodes().size(), 6u);  // 1, 1-2, 2, 2-2, 1-1, 1-1-2
  EXPECT_EQ(TokenTrie(std::vector<std::vector<Token>>{}).nodes().size(), 0u);
  EXPECT_EQ(TokenTrie(std::vector<std::vector<Token>>{}).depth(), 0u);
}

}  // namespace
}  // namespace saycan::lm
