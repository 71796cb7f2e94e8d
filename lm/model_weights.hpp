#pragma once
// A Llama/Qwen2/Qwen3/Phi-3/Gemma 2/Gemma 3 transformer's weights, found by llama.cpp's standard GGUF
// tensor names and checked against the hyperparameters. Matrices view the mapped file; norms
// and biases are small and held as floats. A fused tensor (attn_qkv, phi3's ffn_up) is viewed
// as its parts.
#include <cstddef>
#include <vector>

#include "lm/gguf_file.hpp"
#include "lm/model_config.hpp"
#include "lm/thread_pool.hpp"
#include "lm/weight_matrix.hpp"

namespace saycan::lm {

// y = x·Wᵀ + b, for n row-major rows of x at once.
struct Linear {
  WeightMatrix weight;
  std::vector<float> bias;  // empty when the file has none

  void apply(const float* x, std::size_t n, float* y, ThreadPool& pool) const;
};

struct LayerWeights {
  std::vector<float> attn_norm;  // blk.N.attn_norm     [n_embd]
  Linear q;                      // blk.N.attn_q        n_embd → n_embd_q   (+ .bias, Qwen2)
  Linear k;                      // blk.N.attn_k        n_embd → n_embd_kv  (+ .bias, Qwen2)
  Linear v;                      // blk.N.attn_v        n_embd → n_embd_kv  (+ .bias, Qwen2)
                                 //   or the parts of blk.N.attn_qkv, rows Q then K then V (Phi-3)
  std::vector<float> q_norm;     // blk.N.attn_q_norm   [head_dim] RMSNorm of each query head (Qwen3, Gemma 3), or empty
  std::vector<float> k_norm;     // blk.N.attn_k_norm   [head_dim] and of each key head
  Linear o;                      // blk.N.attn_output   n_embd_q → n_embd
  std::vector<float>
      attn_post_norm;           // blk.N.post_attention_norm [n_embd] of the attention's output (Gemma 2, 3), or empty
  std::vector<float> ffn_norm;  // blk.N.ffn_norm      [n_embd]
  Linear gate;                  // blk.N.ffn_gate      n_embd → n_ff
  Linear up;                    // blk.N.ffn_up        n_embd → n_ff
                                //   Phi-3: ffn_up is n_embd → 2·n_ff, the gate's rows then up's
  Linear down;                  // blk.N.ffn_down      n_ff → n_embd
  std::vector<float> ffn_post_norm;  // blk.N.post_ffw_norm [n_embd] of the feed-forward's output (Gemma 2, 3), or empty
};

struct ModelWeights {
  WeightMatrix token_embd;  // token_embd        n_vocab × n_embd
  std::vector<LayerWeights> layers;
  std::vector<float> output_norm;  // output_norm       [n_embd]
  Linear output;                   // output            n_embd → n_vocab; token_embd when absent (tied)
  bool output_tied = false;
  std::vector<float> rope_freqs;  // rope_freqs        [head_dim/2] frequency divisors (Llama 3), or empty
  // rope_factors_long, rope_factors_short  [head_dim/2] Phi-3's LongRoPE divisors, for a
  // session's context longer than n_ctx_orig and for any other; or both empty.
  std::vector<float> rope_factors_long, rope_factors_short;

  // The frequency divisors of a session of n_ctx positions (as llama.cpp picks them), or empty.
  const std::vector<float>& rope_factors(const ModelConfig& config, std::size_t n_ctx) const {
    if (!rope_freqs.empty() || rope_factors_short.empty()) return rope_freqs;
    return n_ctx > config.n_ctx_orig ? rope_factors_long : rope_factors_short;
  }

  // Throws LmError naming the file and tensor for a missing tensor, a shape that does not
  // match `config`, or a type that cannot be dequantised.
  static ModelWeights from_gguf(const GgufFile& file, const ModelConfig& config);
};

}  // namespace saycan::lm
