#include "lm/tokenizer.hpp"

#include <stdexcept>

#include "lm/byte_level.hpp"
#include "lm/detokenize.hpp"
#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"
#include "lm/special_tokens.hpp"
#include "lm/spm_encoder.hpp"

namespace saycan::lm {

namespace {

// SentencePiece's view of the text: spaces as U+2581, with one in front if `prefix`.
std::string escape_spaces(std::string_view text, bool prefix) {
  std::string out;
  out.reserve(text.size() + text.size() / 2 + 3);
  if (prefix) out += "\xE2\x96\x81";
  for (const char c : text) {
    if (c == ' ') {
      out += "\xE2\x96\x81";  // U+2581
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

Tokenizer Tokenizer::from_gguf(const GgufFile& file) {
  Tokenizer t;
  const std::string_view model = file.get<std::string_view>("tokenizer.ggml.model");
  if (model == "llama") {
    t.model_ = Model::spm;
    t.vocabulary_ = Vocabulary::from_gguf(file, {.bos = 1, .eos = 2, .unknown = 0, .padding = std::nullopt});
    t.add_space_prefix_ = true;
    t.add_bos_ = true;
  } else if (model == "gpt2") {
    const std::string_view pre = file.get_optional<std::string_view>("tokenizer.ggml.pre").value_or("");
    const auto preset = bpe_preset(pre);
    if (!preset) {
      throw GgufError(file.source() + ": tokenizer.ggml.pre: pre-tokenizer '" + std::string(pre) +
                      "' is not supported (supported: " + bpe_preset_names() + ")");
    }
    t.model_ = Model::bpe;
    t.vocabulary_ = Vocabulary::from_gguf(file, {});
    t.merges_ = BpeMerges::from_gguf(file, t.vocabulary_);
    t.pre_tokenizer_ = preset->pre_tokenizer;
    t.ignore_merges_ = preset->ignore_merges;
    t.add_bos_ = preset->add_bos;
    t.clean_spaces_ = preset->clean_spaces;
  } else {
    throw GgufError(file.source() + ": tokenizer.ggml.model: tokenizer '" + std::string(model) +
                    "' is not supported (supported: llama, gpt2)");
  }
  t.add_space_prefix_ = file.get_optional<bool>("tokenizer.ggml.add_space_prefix").value_or(t.add_space_prefix_);
  t.add_bos_ = file.get_optional<bool>("tokenizer.ggml.add_bos_token").value_or(t.add_bos_);
  t.add_eos_ = file.get_optional<bool>("tokenizer.ggml.add_eos_token").value_or(t.add_eos_);
  return t;
}

std::vector<Token> Tokenizer::encode(std::string_view text, bool add_bos, bool parse_special) const {
  return encode(text, add_bos, parse_special, true);
}

std::vector<Token> Tokenizer::encode_continuation(std::string_view text) const {
  return encode(text, false, false, false);
}

std::vector<Token> Tokenizer::encode(std::string_view text, bool add_special, bool parse_special,
                                     bool space_prefix) const {
  std::vector<Token> out;
  const SpecialTokenIds& ids = vocabulary_.special_ids();
  if (add_special && add_bos_ && ids.bos) out.push_back(*ids.bos);
  // SentencePiece puts a space in front of the text, and again after every special token.
  bool after_special = space_prefix;
  for (const Fragment& f : split_special_tokens(text, vocabulary_, parse_special)) {
    if (f.token) {
      out.push_back(*f.token);
      after_special = true;
    } else {
      encode_fragment(f.text, after_special, out);
      after_special = false;
    }
  }
  if (add_special && add_eos_ && ids.eos) out.push_back(*ids.eos);
  return out;
}

void Tokenizer::encode_fragment(std::string_view text, bool after_special, std::vector<Token>& out) const {
  if (model_ == Model::spm) {
    spm_encode(escape_spaces(text, add_space_prefix_ && after_special), vocabulary_, out);
    return;
  }
  for (const std::string& word : pre_tokenize(text, pre_tokenizer_)) {
    bpe_encode_word(byte_level_encode(word), vocabulary_, *merges_, ignore_merges_, out);
  }
}

std::string Tokenizer::decode(std::span<const Token> tokens) const {
  std::string text;
  // The first token's leading space is the one SentencePiece added.
  bool strip_space = add_space_prefix_;
  for (const Token id : tokens) {
    if (!vocabulary_.contains(id)) {
      throw std::out_of_range("token id " + std::to_string(id) + " is not in the vocabulary of " +
                              std::to_string(vocabulary_.size()) + " tokens");
    }
    const std::string piece = token_piece(vocabulary_, id, model_ == Model::bpe);
    text.append(piece, strip_space && !piece.empty() && piece.front() == ' ' ? 1 : 0);
    strip_space = false;
  }
  if (clean_spaces_) clean_up_tokenization_spaces(text);
  return text;
}

}  // namespace saycan::lm
