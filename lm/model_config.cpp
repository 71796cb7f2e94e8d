#include "lm/model_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <vector>

#include "lm/lm_error.hpp"

namespace saycan::lm {

namespace {

struct ArchitectureEntry {
  Architecture architecture;
  std::string_view name;
  RopeLayout rope_layout;
};

constexpr ArchitectureEntry kArchitectures[] = {
    {Architecture::llama, "llama", RopeLayout::normal}, {Architecture::qwen2, "qwen2", RopeLayout::neox},
    {Architecture::qwen3, "qwen3", RopeLayout::neox},   {Architecture::phi3, "phi3", RopeLayout::neox},
    {Architecture::gemma2, "gemma2", RopeLayout::neox}, {Architecture::gemma3, "gemma3", RopeLayout::neox},
};

}  // namespace

std::string_view architecture_name(Architecture architecture) {
  for (const ArchitectureEntry& entry : kArchitectures) {
    if (entry.architecture == architecture) return entry.name;
  }
  return "unknown";
}

std::string supported_architecture_names() {
  std::string names;
  for (const ArchitectureEntry& entry : kArchitectures) names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

namespace {

class ConfigReader {
 public:
  ConfigReader(const GgufFile& file, std::string_view architecture)
      : file_(file), prefix_(std::string(architecture) + ".") {}

  [[noreturn]] void fail(std::string_view key, const std::string& message) const {
    throw LmError(file_.source() + ": " + prefix_ + std::string(key) + ": " + message);
  }

  bool has(std::string_view key) const { return file_.has(prefix_ + std::string(key)); }

  // llama.cpp reads every count as 32 bits; so bounded, products of two of them cannot
  // overflow, and the tensors' shapes bound them further.
  std::size_t count(std::string_view key) const {
    const std::int64_t value = file_.get_integer(prefix_ + std::string(key));
    if (value <= 0) fail(key, "must be positive, is " + std::to_string(value));
    if (value > std::numeric_limits<std::int32_t>::max()) {
      fail(key, std::to_string(value) + " is more than a 32-bit count can hold");
    }
    return static_cast<std::size_t>(value);
  }
  std::size_t count_or(std::string_view key, std::size_t fallback) const { return has(key) ? count(key) : fallback; }
  // A count where 0 means none, as a missing key does.
  std::size_t count_or_none(std::string_view key) const {
    return has(key) && file_.get_integer(prefix_ + std::string(key)) == 0 ? 0 : count_or(key, 0);
  }

  float number(std::string_view key) const { return finite(key, file_.get<float>(prefix_ + std::string(key))); }
  float number_or(std::string_view key, float fallback) const { return has(key) ? number(key) : fallback; }

  float finite(std::string_view key, float value) const {
    if (!std::isfinite(value)) fail(key, "must be finite, is " + std::to_string(value));
    return value;
  }

  std::string_view text_or(std::string_view key, std::string_view fallback) const {
    return file_.get_optional<std::string_view>(prefix_ + std::string(key)).value_or(fallback);
  }

 private:
  const GgufFile& file_;
  std::string prefix_;
};

// How many blocks the file holds tensors for: the first N without a "blk.N." tensor. Bounded
// by the tensor count, whatever indices the names claim.
std::size_t blocks_present(const GgufFile& file) {
  const std::size_t n_tensors = file.tensors().size();
  std::vector<bool> present(n_tensors, false);
  for (const GgufTensor& tensor : file.tensors()) {
    std::string_view name = tensor.name;
    if (!name.starts_with("blk.")) continue;
    name.remove_prefix(4);
    std::size_t index = 0;
    std::size_t digits = 0;
    for (; digits < name.size() && name[digits] >= '0' && name[digits] <= '9' && index < n_tensors; ++digits) {
      index = index * 10 + static_cast<std::size_t>(name[digits] - '0');
    }
    if (digits > 0 && digits < name.size() && name[digits] == '.' && index < n_tensors) present[index] = true;
  }
  return static_cast<std::size_t>(std::find(present.begin(), present.end(), false) - present.begin());
}

// What Gemma 2 and 3 share: GeGLU, the embedding scaled by √n_embd, and the 27B models'
// queries scaled by the hidden size per head rather than the head size, recognised, as
// llama.cpp does, by their layer count.
void read_gemma(ModelConfig& c, std::size_t layers_of_27b) {
  c.gate_activation = GateActivation::gelu_tanh;
  c.embedding_scale = std::sqrt(static_cast<float>(c.n_embd));
  if (c.n_layer == layers_of_27b) c.attention_scale = 1.0f / std::sqrt(static_cast<float>(c.n_embd / c.n_head));
}

// Gemma 2's keys, with llama.cpp's defaults: soft caps of 50 and 30, a window of 4096 on every
// other layer.
void read_gemma2(const ConfigReader& r, ModelConfig& c) {
  read_gemma(c, 46);
  c.attn_softcap = r.number_or("attn_logit_softcapping", 50.0f);
  c.final_softcap = r.number_or("final_logit_softcapping", 30.0f);
  if (!(c.attn_softcap > 0.0f)) r.fail("attn_logit_softcapping", "must be positive");
  if (!(c.final_softcap > 0.0f)) r.fail("final_logit_softcapping", "must be positive");
  c.sliding_window = r.count_or("attention.sliding_window", 4096);
  c.sliding_window_period = r.count_or("attention.sliding_window_pattern", 2);
  c.rope_freq_base_sliding = r.number_or("rope.freq_base_swa", c.rope_freq_base);
  if (c.rope_freq_base_sliding <= 0.0f) r.fail("rope.freq_base_swa", "must be positive");
}

// Gemma 3's, with llama.cpp's defaults: a final soft cap only if the file has one, a window
// only if the file has one, on five layers of every six, whose RoPE has base 10000 unless the
// file says otherwise and no linear scaling.
void read_gemma3(const ConfigReader& r, ModelConfig& c) {
  read_gemma(c, 62);
  c.final_softcap = r.number_or("final_logit_softcapping", 0.0f);
  if (c.final_softcap < 0.0f) r.fail("final_logit_softcapping", "is negative");
  c.sliding_window = r.count_or_none("attention.sliding_window");
  if (c.sliding_window == 0) return;
  c.sliding_window_period = r.count_or("attention.sliding_window_pattern", 6);
  c.rope_freq_base_sliding = r.number_or("rope.freq_base_swa", 10000.0f);
  if (c.rope_freq_base_sliding <= 0.0f) r.fail("rope.freq_base_swa", "must be positive");
  c.rope_freq_scale_sliding = 1.0f;
}

}  // namespace

ModelConfig ModelConfig::from_gguf(const GgufFile& file) {
  const std::string_view arch = file.get<std::string_view>("general.architecture");
  ModelConfig c;
  const auto* entry = std::find_if(std::begin(kArchitectures), std::end(kArchitectures),
                                   [&](const ArchitectureEntry& e) { return e.name == arch; });
  if (entry != std::end(kArchitectures)) {
    c.architecture = entry->architecture;
    c.rope_layout = entry->rope_layout;
  } else {
    throw LmError(file.source() + ": general.architecture: '" + std::string(arch) +
                  "' is not supported (supported: " + supported_architecture_names() + ")");
  }
  const ConfigReader r(file, arch);

  c.n_ctx = r.count("context_length");
  c.n_embd = r.count("embedding_length");
  c.n_layer = r.count("block_count");
  // Checked before anything is sized by it: a layer's weights and its cache are per block.
  if (const std::size_t present = blocks_present(file); c.n_layer > present) {
    r.fail("block_count",
           std::to_string(c.n_layer) + " blocks, but the file has tensors for " +
               (present == 0 ? std::string("none")
                             : std::to_string(present) + " (blk.0 to blk." + std::to_string(present - 1) + ")"));
  }
  c.n_ff = r.count("feed_forward_length");
  c.n_head = r.count("attention.head_count");
  c.n_head_kv = r.count_or("attention.head_count_kv", c.n_head);
  if (c.n_head % c.n_head_kv != 0) {
    r.fail("attention.head_count_kv",
           std::to_string(c.n_head_kv) + " does not divide the " + std::to_string(c.n_head) + " query heads");
  }
  if (!r.has("attention.key_length") && c.n_embd % c.n_head != 0) {
    r.fail("attention.head_count",
           std::to_string(c.n_head) + " heads do not divide embedding_length " + std::to_string(c.n_embd));
  }
  c.head_dim = r.count_or("attention.key_length", c.n_embd / c.n_head);
  if (r.count_or("attention.value_length", c.head_dim) != c.head_dim) {
    r.fail("attention.value_length", "differs from the key length " + std::to_string(c.head_dim));
  }
  if (c.head_dim % 2 != 0) r.fail("attention.key_length", "head size " + std::to_string(c.head_dim) + " is odd");
  // llama.cpp rotates whole heads for both architectures.
  if (r.count_or("rope.dimension_count", c.head_dim) != c.head_dim) {
    r.fail("rope.dimension_count", "differs from the head size " + std::to_string(c.head_dim) +
                                       " (partial rotary embeddings are not supported)");
  }

  c.rms_norm_eps = r.number("attention.layer_norm_rms_epsilon");
  if (c.rms_norm_eps < 0.0f) r.fail("attention.layer_norm_rms_epsilon", "is negative");

  c.rope_freq_base = r.number_or("rope.freq_base", 10000.0f);
  if (c.rope_freq_base <= 0.0f) r.fail("rope.freq_base", "must be positive");
  const std::string_view scaling = r.text_or("rope.scaling.type", "linear");
  if (scaling != "none" && scaling != "linear") {
    r.fail("rope.scaling.type", std::string(scaling) + " is not supported (supported: none, linear)");
  }
  const char* factor_key = r.has("rope.scaling.factor") ? "rope.scaling.factor" : "rope.scale_linear";
  const float factor = r.number_or(factor_key, 0.0f);
  if (factor < 0.0f) r.fail(factor_key, "is negative");
  c.rope_freq_scale = scaling == "none" || factor == 0.0f ? 1.0f : 1.0f / factor;
  c.rope_attn_factor = r.number_or("rope.scaling.attn_factor", 1.0f);
  c.n_ctx_orig = r.count_or("rope.scaling.original_context_length", c.n_ctx);
  c.rope_freq_base_sliding = c.rope_freq_base;
  c.rope_freq_scale_sliding = c.rope_freq_scale;
  c.attention_scale = 1.0f / std::sqrt(static_cast<float>(c.head_dim));
  if (c.architecture == Architecture::gemma2) read_gemma2(r, c);
  if (c.architecture == Architecture::gemma3) read_gemma3(r, c);

  if (r.has("vocab_size")) {
    c.n_vocab = r.count("vocab_size");
  } else if (file.has("tokenizer.ggml.tokens")) {
    c.n_vocab = file.get_raw_array("tokenizer.ggml.tokens").size;
  } else {
    r.fail("vocab_size", "missing, and so is tokenizer.ggml.tokens");
  }
  if (c.n_vocab == 0) r.fail("vocab_size", "the vocabulary is empty");
  return c;
}

}  // namespace saycan::lm
