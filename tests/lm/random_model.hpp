#pragma once
// Small Llama-, Qwen2-, Qwen3-, Phi-3-, Gemma 2- and Gemma 3-layout GGUF models with random weights,
// written as llama.cpp's convert_hf_to_gguf.py writes a Hugging Face checkpoint of that shape:
// the standard tensor names, llama's Q and K rows permuted for its interleaved RoPE, Phi-3's
// fused attn_qkv and ffn_up (gate rows, then up rows), Gemma's norms as the converter writes
// them (with its +1 already added: around 1 here too), every key llama.cpp needs to load the
// file. With a vocabulary file the model gets its tokenizer (every tokenizer.* key
// copied), so that llama.cpp and our engine can be run on it side by side; without one only
// <arch>.vocab_size says how many tokens there are.
//
// Nothing here uses the inference code: the weights are also returned as floats in the
// Hugging Face layout, for reference implementations to compute with.
//
//   RandomModelSpec spec;
//   spec.architecture = "qwen2";
//   spec.type = GgmlType::Q8_0;
//   RandomModel model = make_random_model(spec);
//   write model.bytes to a file; model.weights.at("blk.0.attn_q.weight") is [n_embd_q][n_embd]
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "block_packing.hpp"
#include "gguf_writer.hpp"
#include "lm/ggml_type.hpp"
#include "lm/gguf_file.hpp"
#include "lm/half_float.hpp"

namespace saycan::lm::test {

struct RandomModelSpec {
  std::string architecture = "llama";  // "llama" (normal RoPE), "qwen2" (NeoX RoPE, QKV biases),
                                       // "qwen3" (NeoX RoPE, Q and K heads normalised), "phi3"
                                       // (NeoX RoPE, fused QKV and gate-up), "gemma2" or "gemma3"
                                       // (see below)
  GgmlType type = GgmlType::F32;       // of the matrices: f32, q8_0 or a type block_packing.hpp
                                       // quantises (rows must be whole blocks); norms and biases are f32
  std::size_t n_vocab = 256;           // unless a vocabulary file gives it
  std::size_t n_ctx = 1024;
  std::size_t n_embd = 64;
  std::size_t n_layer = 2;
  std::size_t n_head = 4;
  std::size_t n_head_kv = 2;
  std::size_t n_ff = 96;
  float rms_norm_eps = 1e-5f;
  float rope_freq_base = 10000.0f;
  float rope_scaling_factor = 0.0f;  // linear RoPE scaling; 0 writes no scaling keys
  bool tied_output = true;           // no output.weight: the output is token_embd
  bool qkv_bias = false;             // attn_q/k/v biases also for llama (qwen2 always has them)
  bool rope_freqs = false;           // a rope_freqs.weight tensor of frequency factors (Llama 3)
  // phi3: rope_factors_long and rope_factors_short (LongRoPE), with this original context
  // length and attention factor; 0 writes neither.
  std::size_t longrope_original_ctx = 0;
  float longrope_attn_factor = 1.0f;
  // gemma2: the soft caps of the attention scores and the logits, and the sliding window of
  // every other layer (from the first); Gemma 2's own values by default. Always tied.
  // gemma3: Q and K heads normalised; the window (0: none) on five layers of every six, whose
  // RoPE base is rope_freq_base_sliding; a final soft cap only if final_softcap is set.
  float attn_softcap = 50.0f;
  std::optional<float> final_softcap = std::nullopt;  // gemma2: 30 unless set
  std::size_t sliding_window = 4096;
  float rope_freq_base_sliding = 10000.0f;
  std::uint64_t seed = 1;
  const GgufFile* vocabulary = nullptr;  // its tokenizer.* metadata is copied
};

struct RandomModel {
  RandomModelSpec spec;             // n_vocab as written
  std::vector<std::uint8_t> bytes;  // the GGUF file
  // Every tensor by its GGUF name, as the floats the file holds (after quantisation), in the
  // Hugging Face layout: row-major [out][in] matrices, Q and K (weights and biases) not
  // permuted.
  std::map<std::string, std::vector<float>> weights;
};

namespace random_model_detail {

// splitmix64: the same weights from the same seed on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  float uniform() {  // in [-1, 1)
    state_ += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<float>(z >> 40) * 0x1p-23f - 1.0f;
  }
  std::vector<float> values(std::size_t n, float offset, float scale) {
    std::vector<float> v(n);
    for (float& x : v) x = offset + scale * uniform();
    return v;
  }

 private:
  std::uint64_t state_;
};

inline std::vector<std::uint8_t> f32_bytes(const std::vector<float>& values) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
  return {p, p + values.size() * sizeof(float)};
}

// ggml's reference Q8_0 quantisation (quantize_row_q8_0_ref); returns the bytes and leaves
// in `values` what they dequantise to.
inline std::vector<std::uint8_t> q8_0_bytes(std::vector<float>& values) {
  std::vector<std::uint8_t> bytes;
  for (std::size_t b = 0; b < values.size(); b += kQK8_0) {
    float amax = 0.0f;
    for (std::size_t j = 0; j < kQK8_0; ++j) amax = std::max(amax, std::fabs(values[b + j]));
    const float d = amax / 127.0f;
    const float id = d != 0.0f ? 1.0f / d : 0.0f;
    const std::uint16_t d16 = float_to_fp16(d);
    bytes.push_back(static_cast<std::uint8_t>(d16 & 0xff));
    bytes.push_back(static_cast<std::uint8_t>(d16 >> 8));
    const float stored_d = fp16_to_float(d16);
    for (std::size_t j = 0; j < kQK8_0; ++j) {
      const auto q = static_cast<std::int8_t>(std::round(values[b + j] * id));
      bytes.push_back(static_cast<std::uint8_t>(q));
      values[b + j] = static_cast<float>(q) * stored_d;
    }
  }
  return bytes;
}

inline std::vector<std::uint8_t> matrix_bytes(GgmlType type, std::vector<float>& values) {
  if (type == GgmlType::F32) return f32_bytes(values);
  if (type == GgmlType::Q8_0) return q8_0_bytes(values);
  return quantise(type, values);
}

// llama_ftype of a file whose matrices are all `type` (the presets' numbers where there is one).
inline std::uint32_t llama_file_type(GgmlType type) {
  switch (type) {
    case GgmlType::F32: return 0;
    case GgmlType::Q4_0: return 2;
    case GgmlType::Q4_1: return 3;
    case GgmlType::Q8_0: return 7;
    case GgmlType::Q5_0: return 8;
    case GgmlType::Q5_1: return 9;
    case GgmlType::Q2_K: return 10;
    case GgmlType::Q3_K: return 12;  // Q3_K_M
    case GgmlType::Q4_K: return 15;  // Q4_K_M
    case GgmlType::Q5_K: return 17;  // Q5_K_M
    case GgmlType::Q6_K: return 18;
    case GgmlType::IQ4_NL: return 25;
    default: throw std::invalid_argument("random model: no file type for " + std::string(ggml_type_name(type)));
  }
}

// convert_hf_to_gguf.py's LlamaModel.permute: within each head, HF's rows (i, i + head_dim/2)
// become the adjacent rows (2i, 2i + 1) that llama.cpp's normal RoPE rotates together.
inline std::vector<float> permute_for_llama_rope(const std::vector<float>& hf, std::size_t n_head, std::size_t row) {
  const std::size_t head_dim = hf.size() / row / n_head;
  std::vector<float> gguf(hf.size());
  for (std::size_t h = 0; h < n_head; ++h) {
    for (std::size_t half = 0; half < 2; ++half) {
      for (std::size_t i = 0; i < head_dim / 2; ++i) {
        const std::size_t from = h * head_dim + half * (head_dim / 2) + i;
        const std::size_t to = h * head_dim + 2 * i + half;
        std::memcpy(&gguf[to * row], &hf[from * row], row * sizeof(float));
      }
    }
  }
  return gguf;
}

}  // namespace random_model_detail

// The architectures make_random_model writes.
inline bool is_random_model_architecture(const std::string& architecture) {
  return architecture == "llama" || architecture == "qwen2" || architecture == "qwen3" || architecture == "phi3" ||
         architecture == "gemma2" || architecture == "gemma3";
}

inline RandomModel make_random_model(RandomModelSpec spec) {
  using namespace random_model_detail;
  if (!is_random_model_architecture(spec.architecture)) {
    throw std::invalid_argument("random model: architecture '" + spec.architecture +
                                "' (llama, qwen2, qwen3, phi3, gemma2 or gemma3)");
  }
  const bool llama = spec.architecture == "llama";
  const bool phi3 = spec.architecture == "phi3";
  const bool gemma2 = spec.architecture == "gemma2";
  const bool gemma3 = spec.architecture == "gemma3";
  if (gemma2) spec.tied_output = true;
  if (spec.vocabulary != nullptr) spec.n_vocab = spec.vocabulary->get_raw_array("tokenizer.ggml.tokens").size;
  const std::size_t head_dim = spec.n_embd / spec.n_head;
  const std::size_t n_embd_kv = head_dim * spec.n_head_kv;

  RandomModel model;
  GgufWriter w;
  const std::string arch = spec.architecture;
  w.add_string("general.architecture", arch);
  w.add_string("general.name", "random " + arch);
  w.set_alignment(32);
  w.add<std::uint32_t>(arch + ".context_length", static_cast<std::uint32_t>(spec.n_ctx));
  w.add<std::uint32_t>(arch + ".embedding_length", static_cast<std::uint32_t>(spec.n_embd));
  w.add<std::uint32_t>(arch + ".block_count", static_cast<std::uint32_t>(spec.n_layer));
  w.add<std::uint32_t>(arch + ".feed_forward_length", static_cast<std::uint32_t>(spec.n_ff));
  w.add<std::uint32_t>(arch + ".attention.head_count", static_cast<std::uint32_t>(spec.n_head));
  w.add<std::uint32_t>(arch + ".attention.head_count_kv", static_cast<std::uint32_t>(spec.n_head_kv));
  w.add<float>(arch + ".attention.layer_norm_rms_epsilon", spec.rms_norm_eps);
  w.add<float>(arch + ".rope.freq_base", spec.rope_freq_base);
  w.add<std::uint32_t>(arch + ".rope.dimension_count", static_cast<std::uint32_t>(head_dim));
  if (spec.rope_scaling_factor != 0.0f) {
    w.add_string(arch + ".rope.scaling.type", "linear");
    w.add<float>(arch + ".rope.scaling.factor", spec.rope_scaling_factor);
  }
  if (phi3) {
    // What the converter writes: the original context, and a window of 0 (none).
    w.add<std::uint32_t>(
        arch + ".rope.scaling.original_context_length",
        static_cast<std::uint32_t>(spec.longrope_original_ctx != 0 ? spec.longrope_original_ctx : spec.n_ctx));
    w.add<std::uint32_t>(arch + ".attention.sliding_window", 0);
    if (spec.longrope_original_ctx != 0) w.add<float>(arch + ".rope.scaling.attn_factor", spec.longrope_attn_factor);
  }
  if (gemma2 || gemma3) {
    w.add<std::uint32_t>(arch + ".attention.key_length", static_cast<std::uint32_t>(head_dim));
    w.add<std::uint32_t>(arch + ".attention.value_length", static_cast<std::uint32_t>(head_dim));
  }
  if (gemma2) {
    w.add<float>(arch + ".attn_logit_softcapping", spec.attn_softcap);
    w.add<float>(arch + ".final_logit_softcapping", spec.final_softcap.value_or(30.0f));
  }
  if (gemma3 && spec.final_softcap) w.add<float>(arch + ".final_logit_softcapping", *spec.final_softcap);
  if (gemma2 || (gemma3 && spec.sliding_window != 0)) {
    w.add<std::uint32_t>(arch + ".attention.sliding_window", static_cast<std::uint32_t>(spec.sliding_window));
  }
  if (gemma3 && spec.sliding_window != 0) w.add<float>(arch + ".rope.freq_base_swa", spec.rope_freq_base_sliding);
  w.add<std::uint32_t>(arch + ".vocab_size", static_cast<std::uint32_t>(spec.n_vocab));
  w.add<std::uint32_t>("general.file_type", llama_file_type(spec.type));
  if (spec.vocabulary != nullptr) {
    for (const GgufFile::Entry& entry : spec.vocabulary->metadata()) {
      if (entry.key.starts_with("tokenizer.")) w.add_value(entry.key, entry.value);
    }
  }

  Random random(spec.seed);
  // A matrix of `rows` outputs by `cols` inputs, scaled so activations keep their size.
  const auto matrix = [&](const std::string& name, std::size_t rows, std::size_t cols, float scale,
                          std::size_t permute_heads) {
    std::vector<float> hf = random.values(rows * cols, 0.0f, scale);
    std::vector<float> stored = permute_heads != 0 ? permute_for_llama_rope(hf, permute_heads, cols) : hf;
    w.add_tensor(name, {cols, rows}, spec.type, matrix_bytes(spec.type, stored));
    stored = {};
    // Each row quantises alike in either order: hf now holds the file's values.
    if (spec.type != GgmlType::F32) matrix_bytes(spec.type, hf);
    model.weights[name] = std::move(hf);
  };
  const auto vector = [&](const std::string& name, std::size_t n, float offset, float scale,
                          std::size_t permute_heads = 0) {
    std::vector<float> hf = random.values(n, offset, scale);
    w.add_tensor(name, {n}, GgmlType::F32,
                 f32_bytes(permute_heads != 0 ? permute_for_llama_rope(hf, permute_heads, 1) : hf));
    model.weights[name] = std::move(hf);
  };
  const auto fan_in = [](std::size_t n) { return std::sqrt(3.0f / static_cast<float>(n)); };

  // The embedding scaled as the output matrix is, so that a tied model's logits spread as an
  // untied one's do (a unit or so) rather than peak on one token.
  matrix("token_embd.weight", spec.n_vocab, spec.n_embd, fan_in(spec.n_embd), 0);
  for (std::size_t il = 0; il < spec.n_layer; ++il) {
    const std::string blk = "blk." + std::to_string(il) + ".";
    vector(blk + "attn_norm.weight", spec.n_embd, 1.0f, 0.2f);
    if (phi3) {
      // Q's rows, then K's, then V's, as Phi-3's qkv_proj holds them.
      matrix(blk + "attn_qkv.weight", spec.n_embd + 2 * n_embd_kv, spec.n_embd, fan_in(spec.n_embd), 0);
    } else {
      matrix(blk + "attn_q.weight", spec.n_embd, spec.n_embd, fan_in(spec.n_embd), llama ? spec.n_head : 0);
      matrix(blk + "attn_k.weight", n_embd_kv, spec.n_embd, fan_in(spec.n_embd), llama ? spec.n_head_kv : 0);
      matrix(blk + "attn_v.weight", n_embd_kv, spec.n_embd, fan_in(spec.n_embd), 0);
    }
    if (spec.architecture == "qwen2" || spec.qkv_bias) {
      vector(blk + "attn_q.bias", spec.n_embd, 0.0f, 0.2f, llama ? spec.n_head : 0);
      vector(blk + "attn_k.bias", n_embd_kv, 0.0f, 0.2f, llama ? spec.n_head_kv : 0);
      vector(blk + "attn_v.bias", n_embd_kv, 0.0f, 0.2f);
    }
    if (spec.architecture == "qwen3" || gemma3) {
      vector(blk + "attn_q_norm.weight", head_dim, 1.0f, 0.3f);
      vector(blk + "attn_k_norm.weight", head_dim, 1.0f, 0.3f);
    }
    matrix(blk + "attn_output.weight", spec.n_embd, spec.n_embd, fan_in(spec.n_embd), 0);
    if (gemma2 || gemma3) vector(blk + "post_attention_norm.weight", spec.n_embd, 1.0f, 0.2f);
    vector(blk + "ffn_norm.weight", spec.n_embd, 1.0f, 0.2f);
    if (phi3) {
      // The gate's rows, then up's, as Phi-3's gate_up_proj holds them.
      matrix(blk + "ffn_up.weight", 2 * spec.n_ff, spec.n_embd, fan_in(spec.n_embd), 0);
    } else {
      matrix(blk + "ffn_gate.weight", spec.n_ff, spec.n_embd, fan_in(spec.n_embd), 0);
      matrix(blk + "ffn_up.weight", spec.n_ff, spec.n_embd, fan_in(spec.n_embd), 0);
    }
    matrix(blk + "ffn_down.weight", spec.n_embd, spec.n_ff, fan_in(spec.n_ff), 0);
    if (gemma2 || gemma3) vector(blk + "post_ffw_norm.weight", spec.n_embd, 1.0f, 0.2f);
  }
  vector("output_norm.weight", spec.n_embd, 1.0f, 0.2f);
  if (!spec.tied_output) matrix("output.weight", spec.n_vocab, spec.n_embd, fan_in(spec.n_embd), 0);
  if (spec.rope_freqs) vector("rope_freqs.weight", head_dim / 2, 2.5f, 1.5f);
  if (phi3 && spec.longrope_original_ctx != 0) {
    vector("rope_factors_long.weight", head_dim / 2, 4.0f, 3.0f);
    vector("rope_factors_short.weight", head_dim / 2, 1.5f, 0.4f);
  }

  model.spec = spec;
  model.bytes = w.bytes();
  return model;
}

}  // namespace saycan::lm::test
