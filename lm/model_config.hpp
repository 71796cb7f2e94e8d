#pragma once
// A transformer's hyperparameters as its GGUF file states them, under the architecture's own
// prefix ("llama.embedding_length", "qwen2.rope.freq_base", ...), with llama.cpp's defaults
// for the optional ones and its consistency rules.
#include <cstddef>
#include <string>
#include <string_view>

#include "lm/gguf_file.hpp"

namespace saycan::lm {

enum class Architecture { llama, qwen2, qwen3, phi3, gemma2, gemma3 };

// Which elements of a head RoPE rotates together: (2i, 2i+1) in the normal layout,
// (i, i + head_dim/2) in the NeoX one. llama.cpp uses the normal layout for llama, whose
// GGUF Q and K weights are stored permuted to suit it, and NeoX for the others.
enum class RopeLayout { normal, neox };

// What gates the feed-forward's up projection: SiLU (SwiGLU: llama, qwen, phi3) or GELU in its
// tanh form (GeGLU: gemma2 and gemma3).
enum class GateActivation { silu, gelu_tanh };

std::string_view architecture_name(Architecture architecture);
std::string supported_architecture_names();  // "llama, qwen2, qwen3, phi3, gemma2, gemma3"

struct ModelConfig {
  Architecture architecture = Architecture::llama;
  std::size_t n_vocab = 0;
  std::size_t n_ctx = 0;  // the context length it was trained for
  std::size_t n_embd = 0;
  std::size_t n_layer = 0;
  std::size_t n_head = 0;
  std::size_t n_head_kv = 0;
  std::size_t head_dim = 0;  // n_embd / n_head unless attention.key_length says otherwise
  std::size_t n_ff = 0;
  float rms_norm_eps = 0.0f;
  RopeLayout rope_layout = RopeLayout::normal;
  float rope_freq_base = 10000.0f;
  float rope_freq_scale = 1.0f;   // 1 / rope.scaling.factor (linear scaling), 1 without scaling
  float rope_attn_factor = 1.0f;  // rope.scaling.attn_factor: scales cos and sin
  // rope.scaling.original_context_length, else n_ctx: a session of a longer context uses
  // phi3's long RoPE factors, any other its short ones (llama.cpp's choice).
  std::size_t n_ctx_orig = 0;
  GateActivation gate_activation = GateActivation::silu;
  float embedding_scale = 1.0f;  // multiplies the token embedding: √n_embd for gemma2 and gemma3
  float attention_scale = 0.0f;  // multiplies q·k: 1/√head_dim unless the architecture says otherwise
  // cap · tanh(x / cap) of the attention scores and of the logits; 0: none (gemma2 has both,
  // gemma3 the second if its file says so).
  float attn_softcap = 0.0f;
  float final_softcap = 0.0f;
  // Layers whose queries see only the keys fewer than sliding_window positions back: those
  // with il % sliding_window_period < period - 1 (gemma2: every other one, from the first;
  // gemma3: five of every six). 0: every layer sees the whole context.
  std::size_t sliding_window = 0;
  std::size_t sliding_window_period = 0;
  float rope_freq_base_sliding = 10000.0f;  // the RoPE base and linear scale of the sliding layers
  float rope_freq_scale_sliding = 1.0f;

  bool is_sliding(std::size_t layer) const {
    return sliding_window != 0 && layer % sliding_window_period < sliding_window_period - 1;
  }

  std::size_t n_embd_q() const { return n_head * head_dim; }
  std::size_t n_embd_kv() const { return n_head_kv * head_dim; }

  // Throws LmError naming the file and the key for an unsupported architecture or an
  // inconsistent value, GgufError for a missing required key or one of the wrong type.
  static ModelConfig from_gguf(const GgufFile& file);
};

}  // namespace saycan::lm
