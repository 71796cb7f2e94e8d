#include "lm/vocabulary.hpp"

#include <algorithm>
#include <functional>

#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"
#include "lm/utf8.hpp"

namespace saycan::lm {

namespace {

// tokenizer.ggml.token_type values (llama_token_type) and the attributes they stand for.
std::uint32_t attributes_of_type(std::int32_t type) {
  switch (type) {
    case 1: return kAttrNormal;
    case 2: return kAttrUnknown;
    case 3: return kAttrControl;
    case 4: return kAttrUserDefined;
    case 5: return kAttrUnused;
    case 6: return kAttrByte;
    default: return 0;  // undefined
  }
}

// llama.cpp makes these control tokens whatever the file says (they end a generation or
// mark fill-in-the-middle parts), so that they are not matched in text unless asked to. (It
// skips a fill-in-the-middle kind whose id the file gives; those are control tokens anyway.)
constexpr std::string_view kControlLooking[] = {
    "<|eot_id|>",
    "<|im_end|>",
    "<|end|>",
    "<|return|>",
    "<|call|>",
    "<|flush|>",
    "<|calls|>",
    "<end_of_turn>",
    "<|endoftext|>",
    "</s>",
    "<|eom_id|>",
    "<EOT>",
    "_<EOT>",
    "[EOT]",
    "[EOS]",
    "<|end_of_text|>",
    "<end_of_utterance>",
    "<eos>",
    "<turn|>",
    "<|tool_response>",
    "<｜end▁of▁sentence｜>",
    "[e~[",
    "<|fim_prefix|>",
    "<fim-prefix>",
    "<fim_prefix>",
    "<｜fim▁begin｜>",
    "<PRE>",
    "▁<PRE>",
    "<|code_prefix|>",
    "<|prefix|>",
    "<|fim_suffix|>",
    "<fim-suffix>",
    "<fim_suffix>",
    "<｜fim▁hole｜>",
    "<SUF>",
    "▁<SUF>",
    "<|code_suffix|>",
    "<|suffix|>",
    "<|fim_middle|>",
    "<fim-middle>",
    "<fim_middle>",
    "<｜fim▁end｜>",
    "<MID>",
    "▁<MID>",
    "<|code_middle|>",
    "<|middle|>",
    "<|fim_pad|>",
    "<fim-pad>",
    "<fim_pad>",
    "<PAD>",
    "[PAD]",
    "<|fim_repo|>",
    "<|repo_name|>",
    "<fim-repo>",
    "<REPO>",
    "<reponame>",
    "<|file_sep|>",
};

std::vector<float> read_scores(const GgufFile& file, std::string_view key) {
  const GgufValue* value = file.find(key);
  if (value == nullptr) return {};
  if (value->type() == GgufValueType::Array && value->array().element_type == GgufValueType::Int32) {
    const auto integers = file.get_array<std::int32_t>(key);
    return {integers.begin(), integers.end()};
  }
  return file.get_array<float>(key);
}

template <class T>
void check_covers(const GgufFile& file, std::string_view key, const std::vector<T>& values, std::size_t n_tokens) {
  if (!values.empty() && values.size() < n_tokens) {
    throw GgufError(file.source() + ": " + std::string(key) + ": " + std::to_string(values.size()) + " values for " +
                    std::to_string(n_tokens) + " tokens");
  }
}

// The id under `key` if it names a token; else `fallback` if that does.
std::optional<Token> read_special_id(const GgufFile& file, std::string_view key, std::optional<Token> fallback,
                                     std::size_t n_tokens) {
  const auto in_range = [&](std::int64_t id) { return id >= 0 && static_cast<std::uint64_t>(id) < n_tokens; };
  if (fallback && !in_range(*fallback)) fallback.reset();
  if (!file.has(key)) return fallback;
  const std::int64_t id = file.get_integer(key);
  return in_range(id) ? std::optional<Token>(static_cast<Token>(id)) : fallback;
}

}  // namespace

Vocabulary Vocabulary::from_gguf(const GgufFile& file, SpecialTokenIds defaults) {
  Vocabulary v;
  const auto tokens = file.get_array<std::string_view>("tokenizer.ggml.tokens");
  const std::size_t n = tokens.size();
  if (n == 0 || n > static_cast<std::size_t>(INT32_MAX)) {
    throw GgufError(file.source() + ": tokenizer.ggml.tokens: " + std::to_string(n) + " tokens");
  }
  v.scores_ = read_scores(file, "tokenizer.ggml.scores");
  check_covers(file, "tokenizer.ggml.scores", v.scores_, n);
  v.scores_.resize(n, 0.0f);
  std::vector<std::int32_t> types;
  if (file.has("tokenizer.ggml.token_type")) types = file.get_array<std::int32_t>("tokenizer.ggml.token_type");
  check_covers(file, "tokenizer.ggml.token_type", types, n);

  v.texts_.reserve(n);
  v.attributes_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    // An empty token could never be matched; llama.cpp names it so that it stays unique.
    v.texts_.push_back(tokens[i].empty() ? "[EMPTY_" + std::to_string(i) + "]" : std::string(tokens[i]));
    v.attributes_.push_back(types.empty() ? kAttrNormal : attributes_of_type(types[i]));
  }
  v.index();
  for (std::size_t i = 0; i < n; ++i) {
    if (const Token first = *v.find(v.texts_[i]); first != static_cast<Token>(i)) {
      throw GgufError(file.source() + ": tokenizer.ggml.tokens: token " + std::to_string(i) + " '" + v.texts_[i] +
                      "' repeats token " + std::to_string(first));
    }
  }

  v.special_ids_.bos = read_special_id(file, "tokenizer.ggml.bos_token_id", defaults.bos, n);
  v.special_ids_.eos = read_special_id(file, "tokenizer.ggml.eos_token_id", defaults.eos, n);
  v.special_ids_.unknown = read_special_id(file, "tokenizer.ggml.unknown_token_id", defaults.unknown, n);
  v.special_ids_.padding = read_special_id(file, "tokenizer.ggml.padding_token_id", defaults.padding, n);

  for (const std::string_view text : kControlLooking) {
    if (const auto id = v.find(text)) v.attributes_[static_cast<std::size_t>(*id)] |= kAttrControl;
  }
  for (Token id = 0; id < static_cast<Token>(n); ++id) {
    if (v.attributes(id) & (kAttrControl | kAttrUserDefined | kAttrUnknown)) v.special_tokens_.push_back(id);
  }
  std::stable_sort(v.special_tokens_.begin(), v.special_tokens_.end(),
                   [&](Token a, Token b) { return v.text(a).size() > v.text(b).size(); });

  // Phi-3's special tokens swallow the whitespace after them, except these three; llama.cpp
  // knows the model by its name.
  const std::string name = ascii_lower_case(file.get_optional<std::string_view>("general.name").value_or(""));
  if (name.find("phi-3") != std::string::npos || name.find("phi3") != std::string::npos) {
    for (const Token id : v.special_tokens_) v.attributes_[static_cast<std::size_t>(id)] |= kAttrRightStrip;
    for (const std::string_view text : {"<unk>", "<s>", "<|endoftext|>"}) {
      if (const auto id = v.find(text)) v.attributes_[static_cast<std::size_t>(*id)] &= ~kAttrRightStrip;
    }
  }
  return v;
}

void Vocabulary::index() {
  std::size_t size = 16;
  while (size < 2 * texts_.size()) size *= 2;
  slots_.assign(size, -1);
  for (std::size_t i = 0; i < texts_.size(); ++i) {
    // The first of equal texts keeps the slot; from_gguf refuses the file then.
    std::size_t slot = first_slot(texts_[i]);
    while (slots_[slot] >= 0 && texts_[static_cast<std::size_t>(slots_[slot])] != texts_[i]) {
      slot = (slot + 1) & (slots_.size() - 1);
    }
    if (slots_[slot] < 0) slots_[slot] = static_cast<Token>(i);
  }
}

std::size_t Vocabulary::first_slot(std::string_view text) const {
  return std::hash<std::string_view>{}(text) & (slots_.size() - 1);
}

std::optional<Token> Vocabulary::find(std::string_view text) const {
  if (slots_.empty()) return std::nullopt;
  for (std::size_t slot = first_slot(text);; slot = (slot + 1) & (slots_.size() - 1)) {
    const Token id = slots_[slot];
    if (id < 0) return std::nullopt;
    if (texts_[static_cast<std::size_t>(id)] == text) return id;
  }
}

}  // namespace saycan::lm
