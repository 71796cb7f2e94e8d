#include "lm/spm_encoder.hpp"

#include <optional>

#include "lm/pair_merges.hpp"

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

}  // namespace

void spm_encode(std::string_view text, const Vocabulary& vocabulary, std::vector<Token>& out) {
  const auto score = [&](const MergedPiece&, const MergedPiece&, std::string_view pair) -> std::optional<double> {
    const auto token = vocabulary.find(pair);
    if (!token) return std::nullopt;
    return vocabulary.score(*token);
  };
  for (const MergedPiece& piece : merge_pairs(text, vocabulary, score)) {
    if (piece.token) {
      out.push_back(*piece.token);
      continue;
    }
    for (std::size_t i = 0; i < piece.length; ++i) {
      if (const auto byte = spm_byte_token(vocabulary, static_cast<unsigned char>(text[piece.begin + i]))) {
        out.push_back(*byte);
      }
    }
  }
}

}  // namespace saycan::lm
