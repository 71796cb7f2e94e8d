#pragma once
// Text to token ids and back, exactly as llama.cpp tokenizes, for the two tokenizers of Llama-
// and Qwen-family GGUF files: SentencePiece-style BPE (tokenizer.ggml.model = "llama":
// LLaMA 1/2, TinyLlama, Phi-3) and byte-level BPE ("gpt2": GPT-2, LLaMA 3, Qwen2, SmolLM),
// everything read from the file's tokenizer.ggml.* metadata.
//
//   auto file = saycan::lm::GgufFile::open("model.gguf");
//   auto tokenizer = saycan::lm::Tokenizer::from_gguf(file);
//   std::vector<Token> prompt = tokenizer.encode("Human: bring me a snack\nRobot:", true);
//   std::vector<Token> skill = tokenizer.encode_continuation(" pick up the apple");
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lm/bpe_encoder.hpp"
#include "lm/pre_tokenizer.hpp"
#include "lm/vocabulary.hpp"

namespace saycan::lm {

class GgufFile;

class Tokenizer {
 public:
  // Throws GgufError naming the file and key for missing or malformed metadata and for a
  // tokenizer model or pre-tokenizer that is not supported (listing those that are).
  static Tokenizer from_gguf(const GgufFile& file);

  // llama.cpp's llama_tokenize(text, add_special = add_bos, parse_special). add_bos adds
  // the BOS token (and EOS) only where the vocabulary asks for it (adds_bos()), as
  // llama.cpp does: yes for LLaMA 1/2/3, no for GPT-2 and Qwen2 unless the file says so.
  // parse_special: control tokens written in the text ("<|im_start|>") are those tokens;
  // user-defined tokens always are. Bytes that are not valid UTF-8 are tokenized as
  // U+FFFD (byte-level BPE) or as byte tokens (SentencePiece).
  std::vector<Token> encode(std::string_view text, bool add_bos = false, bool parse_special = false) const;
  // Tokens of `text` as it tokenizes right after other text: no BOS, and for SentencePiece
  // no added leading space (" pick up the apple" -> ▁pick ▁up ▁the ▁apple).
  std::vector<Token> encode_continuation(std::string_view text) const;
  // llama.cpp's llama_detokenize(remove_special = false, unparse_special = false): control
  // tokens print nothing, and the space SentencePiece adds in front is dropped, so that
  // decode(encode(text)) == text for most text. Throws std::out_of_range for an unknown id.
  std::string decode(std::span<const Token> tokens) const;

  std::optional<Token> bos() const { return vocabulary_.special_ids().bos; }
  std::optional<Token> eos() const { return vocabulary_.special_ids().eos; }
  bool adds_bos() const { return add_bos_ && bos().has_value(); }
  std::size_t size() const { return vocabulary_.size(); }
  const Vocabulary& vocabulary() const { return vocabulary_; }

 private:
  enum class Model { spm, bpe };

  Tokenizer() = default;

  std::vector<Token> encode(std::string_view text, bool add_special, bool parse_special, bool space_prefix) const;
  void encode_fragment(std::string_view text, bool after_special, std::vector<Token>& out) const;

  Model model_ = Model::spm;
  Vocabulary vocabulary_;
  std::optional<BpeMerges> merges_;  // bpe
  PreTokenizer pre_tokenizer_ = PreTokenizer::gpt2;
  bool ignore_merges_ = false;
  bool add_space_prefix_ = false;
  bool add_bos_ = false;
  bool add_eos_ = false;
  bool clean_spaces_ = false;
};

}  // namespace saycan::lm
