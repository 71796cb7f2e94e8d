#pragma once
// A tokenizer's vocabulary as a GGUF file gives it (tokenizer.ggml.tokens, .scores,
// .token_type and the special token ids), with the token attributes llama.cpp derives from
// them: which tokens are special, and which swallow the whitespace beside them.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::lm {

class GgufFile;

using Token = std::int32_t;

// Bit values as llama.cpp's llama_token_attr.
enum TokenAttribute : std::uint32_t {
  kAttrUnknown = 1 << 0,
  kAttrUnused = 1 << 1,
  kAttrNormal = 1 << 2,
  kAttrControl = 1 << 3,
  kAttrUserDefined = 1 << 4,
  kAttrByte = 1 << 5,
  kAttrLeftStrip = 1 << 7,   // swallows the whitespace before it when matched in text
  kAttrRightStrip = 1 << 8,  // ... and after it
};

// The ids of the special tokens the tokenizer uses itself.
struct SpecialTokenIds {
  std::optional<Token> bos;
  std::optional<Token> eos;
  std::optional<Token> unknown;
  std::optional<Token> padding;
};

class Vocabulary {
 public:
  // Reads the token list, scores (float32 or int32) and token types, then the special ids
  // (tokenizer.ggml.bos_token_id, ...), each replacing its entry in `defaults` when it names
  // a token. Throws GgufError naming the file and key.
  static Vocabulary from_gguf(const GgufFile& file, SpecialTokenIds defaults);

  std::size_t size() const { return texts_.size(); }
  bool contains(Token id) const { return id >= 0 && static_cast<std::size_t>(id) < texts_.size(); }
  const std::string& text(Token id) const { return texts_[static_cast<std::size_t>(id)]; }
  float score(Token id) const { return scores_[static_cast<std::size_t>(id)]; }
  std::uint32_t attributes(Token id) const { return attributes_[static_cast<std::size_t>(id)]; }
  std::optional<Token> find(std::string_view text) const;
  const SpecialTokenIds& special_ids() const { return special_ids_; }
  // Control, user-defined and unknown tokens, longest text first (ties by id): the order in
  // which they are cut out of text before the rest is tokenized.
  const std::vector<Token>& special_tokens() const { return special_tokens_; }

 private:
  // Open addressing over token ids, hashed by their texts: a lookup needs no allocation, and
  // the table holds no pointers, so a copy of the vocabulary is a plain copy.
  void index();
  std::size_t first_slot(std::string_view text) const;

  std::vector<std::string> texts_;
  std::vector<float> scores_;
  std::vector<std::uint32_t> attributes_;
  std::vector<Token> slots_;  // a token id, or -1 for an empty slot; a power of two in size
  SpecialTokenIds special_ids_;
  std::vector<Token> special_tokens_;
};

}  // namespace saycan::lm
