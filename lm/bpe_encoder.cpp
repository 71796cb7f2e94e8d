#include "lm/bpe_encoder.hpp"

#include <algorithm>
#include <optional>

#include "lm/gguf_file.hpp"
#include "lm/pair_merges.hpp"

namespace saycan::lm {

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
  std::string scratch;
  const auto rank = [&](const MergedPiece& left, const MergedPiece& right,
                        std::string_view pair) -> std::optional<double> {
    const int r = merges.rank(left.token.value_or(-1), pair.substr(0, left.length), right.token.value_or(-1),
                              pair.substr(left.length), scratch);
    if (r < 0) return std::nullopt;
    return -static_cast<double>(r);  // the lowest rank merges first
  };
  for (const MergedPiece& piece : merge_pairs(word, vocabulary, rank)) {
    if (piece.token) {
      out.push_back(*piece.token);
      continue;
    }
    for (std::size_t i = 0; i < piece.length; ++i) {
      if (const auto byte = vocabulary.find(word.substr(piece.begin + i, 1))) out.push_back(*byte);
    }
  }
}

}  // namespace saycan::lm
