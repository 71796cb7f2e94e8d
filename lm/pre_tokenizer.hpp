#pragma once
// Byte-level BPE merges only within words; the pre-tokenizer named by tokenizer.ggml.pre
// says where words end. Each kind is a fixed chain of regexes in the model's tokenizer.json,
// implemented here as hand-written scanners that give exactly llama.cpp's splits.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::lm {

enum class PreTokenizer {
  bpe_default,  // "default": punctuation runs, GPT-2, digit runs, then groups of 3 digits
  gpt2,         // 's|'t|'re|'ve|'m|'ll|'d| ?\p{L}+| ?\p{N}+| ?[^\s\p{L}\p{N}]+|\s+(?!\S)|\s+
  llama3,       // (?i:'s|...)|[^\r\n\p{L}\p{N}]?\p{L}+|\p{N}{1,3}| ?[^\s\p{L}\p{N}]+[\r\n]*|\s*[\r\n]+|\s+(?!\S)|\s+
  qwen2,        // as llama3, with \p{N} (single digits) for \p{N}{1,3}
  starcoder,    // every \p{N} on its own, then GPT-2 (SmolLM, StarCoder, Refact)
};

// What else llama.cpp ties to a pre-tokenizer's name.
struct BpePreset {
  PreTokenizer pre_tokenizer;
  bool ignore_merges = false;  // a word that is a token is that token, merges or not
  bool add_bos = false;        // unless tokenizer.ggml.add_bos_token says otherwise
  bool clean_spaces = true;    // decode drops the space before . , ! ? and some contractions
};

// For a tokenizer.ggml.pre value; nullopt if it is not one of ours.
std::optional<BpePreset> bpe_preset(std::string_view name);
// "default, gpt-2, llama-bpe, ..." for error messages.
std::string bpe_preset_names();

// The words of `text`, in order, as UTF-8; together they are `text` with every invalid
// UTF-8 byte replaced by U+FFFD.
std::vector<std::string> pre_tokenize(std::string_view text, PreTokenizer kind);

}  // namespace saycan::lm
