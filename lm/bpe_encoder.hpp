#pragma once
// Byte-level BPE (tokenizer.ggml.model = "gpt2"), as llama.cpp runs it on one pre-tokenized
// word: split the word (in GPT-2's byte alphabet) into characters, then keep applying the
// merge of lowest rank (leftmost on ties) among adjacent pairs.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lm/string_map.hpp"
#include "lm/vocabulary.hpp"

namespace saycan::lm {

class GgufFile;

class BpeMerges {
 public:
  // tokenizer.ggml.merges: "left right" per merge, rank = position (the first of repeats).
  static BpeMerges from_gguf(const GgufFile& file, const Vocabulary& vocabulary);

  // The rank of merging `left` with `right`, or -1; each comes with its token id, or -1 if
  // it is no token. `scratch` is reused for the key of such a text.
  int rank(Token left_id, std::string_view left, Token right_id, std::string_view right, std::string& scratch) const;

 private:
  static std::uint64_t key(Token left, Token right);

  // Merges of two tokens, by their ids: sorted by key, each with its lowest rank.
  std::vector<std::pair<std::uint64_t, int>> by_ids_;
  // Merges of texts that are no tokens, by "left right" (none in a consistent vocabulary).
  StringMap<int> by_text_;
};

// Appends the tokens of `word`. With `ignore_merges`, a word that is itself a token is that
// token. A piece the merges leave that is no token is spelled byte by byte, dropping bytes
// that are no token either (as llama.cpp does).
void bpe_encode_word(std::string_view word, const Vocabulary& vocabulary, const BpeMerges& merges, bool ignore_merges,
                     std::vector<Token>& out);

}  // namespace saycan::lm
