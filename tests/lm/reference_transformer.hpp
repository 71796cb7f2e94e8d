#pragma once
// The Llama/Qwen2/Qwen3/Phi-3/Gemma 2/Gemma 3 forward pass written the plain way, as the Hugging Face
// implementation defines it: one token at a time, in double, RoPE by rotate_half on the
// unpermuted weights that make_random_model returns. The engine, which computes from the GGUF's
// permuted (llama) weights with llama.cpp's conventions, must agree with it. Two choices are
// llama.cpp's rather than Hugging Face's: Phi-3's LongRoPE factors are chosen by the context
// length (the long ones for a context past the original), not by the sequence's length; and
// GELU is computed as ggml does, at half precision. And the matrices of the types that llama.cpp
// (and the engine) multiply in integers multiply the activations quantised to 8 bits, as
// llama.cpp quantises them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "lm/half_float.hpp"
#include "multiplied_activations.hpp"
#include "random_model.hpp"

namespace saycan::lm::test {

class ReferenceTransformer {
 public:
  explicit ReferenceTransformer(const RandomModel& model) : m_(model), s_(model.spec) {}

  // Logits (n_vocab each) of every position of `tokens`, from position 0.
  std::vector<std::vector<double>> logits(const std::vector<std::int32_t>& tokens) const {
    const std::size_t hd = s_.n_embd / s_.n_head;
    const std::size_t group = s_.n_head / s_.n_head_kv;
    std::vector<std::vector<std::vector<double>>> keys(s_.n_layer), values(s_.n_layer);
    std::vector<std::vector<double>> out;
    for (std::size_t pos = 0; pos < tokens.size(); ++pos) {
      const std::vector<float>& embd = w("token_embd.weight");
      std::vector<double> x(embd.begin() + tokens[pos] * static_cast<std::ptrdiff_t>(s_.n_embd),
                            embd.begin() + (tokens[pos] + 1) * static_cast<std::ptrdiff_t>(s_.n_embd));
      if (gemma()) {
        for (double& e : x) e *= std::sqrt(static_cast<double>(s_.n_embd));
      }
      for (std::size_t il = 0; il < s_.n_layer; ++il) {
        const std::string blk = "blk." + std::to_string(il) + ".";
        std::vector<double> xn = rms_norm(x, w(blk + "attn_norm.weight"));
        const std::size_t n_embd_kv = hd * s_.n_head_kv;
        std::vector<double> q, k, v;
        if (phi3()) {
          const std::vector<double> qkv = linear(blk + "attn_qkv", xn);
          q = part(qkv, 0, s_.n_embd);
          k = part(qkv, s_.n_embd, n_embd_kv);
          v = part(qkv, s_.n_embd + n_embd_kv, n_embd_kv);
        } else {
          q = linear(blk + "attn_q", xn);
          k = linear(blk + "attn_k", xn);
          v = linear(blk + "attn_v", xn);
        }
        if (s_.architecture == "qwen3" || gemma3()) {
          norm_heads(q, w(blk + "attn_q_norm.weight"));
          norm_heads(k, w(blk + "attn_k_norm.weight"));
        }
        // Gemma 2's even layers, five of every six of Gemma 3's, see only the last sliding_window
        // positions, and Gemma 3's rotate at their own base without scaling.
        const bool sliding = s_.sliding_window != 0 && ((gemma2() && il % 2 == 0) || (gemma3() && il % 6 < 5));
        rotate(q, s_.n_head, pos, sliding && gemma3());
        rotate(k, s_.n_head_kv, pos, sliding && gemma3());
        keys[il].push_back(k);
        values[il].push_back(v);
        const std::size_t first_key = sliding && pos >= s_.sliding_window ? pos - s_.sliding_window + 1 : 0;

        std::vector<double> att(s_.n_embd, 0.0);
        for (std::size_t h = 0; h < s_.n_head; ++h) {
          const std::size_t g = h / group;
          std::vector<double> p(pos + 1, 0.0);
          double max = -INFINITY;
          for (std::size_t j = first_key; j <= pos; ++j) {
            double dot = 0.0;
            for (std::size_t i = 0; i < hd; ++i) dot += q[h * hd + i] * keys[il][j][g * hd + i];
            p[j] = dot / std::sqrt(static_cast<double>(hd));
            if (gemma2()) p[j] = s_.attn_softcap * std::tanh(p[j] / s_.attn_softcap);
            max = std::max(max, p[j]);
          }
          double sum = 0.0;
          for (std::size_t j = first_key; j <= pos; ++j) sum += (p[j] = std::exp(p[j] - max));
          for (std::size_t j = first_key; j <= pos; ++j) {
            for (std::size_t i = 0; i < hd; ++i) att[h * hd + i] += p[j] / sum * values[il][j][g * hd + i];
          }
        }
        std::vector<double> o = linear(blk + "attn_output", att);
        if (gemma()) o = rms_norm(o, w(blk + "post_attention_norm.weight"));
        add(x, o);

        xn = rms_norm(x, w(blk + "ffn_norm.weight"));
        std::vector<double> gate, up;
        if (phi3()) {
          const std::vector<double> gate_up = linear(blk + "ffn_up", xn);
          gate = part(gate_up, 0, s_.n_ff);
          up = part(gate_up, s_.n_ff, s_.n_ff);
        } else {
          gate = linear(blk + "ffn_gate", xn);
          up = linear(blk + "ffn_up", xn);
        }
        for (std::size_t i = 0; i < gate.size(); ++i) {
          gate[i] = (gemma() ? gelu(gate[i]) : gate[i] / (1.0 + std::exp(-gate[i]))) * up[i];
        }
        std::vector<double> down = linear(blk + "ffn_down", gate);
        if (gemma()) down = rms_norm(down, w(blk + "post_ffw_norm.weight"));
        add(x, down);
      }
      std::vector<double> logits =
          linear(s_.tied_output ? "token_embd" : "output", rms_norm(x, w("output_norm.weight")));
      const double cap = gemma2() ? s_.final_softcap.value_or(30.0f) : gemma3() ? s_.final_softcap.value_or(0.0f) : 0.0;
      if (cap != 0.0) {
        for (double& l : logits) l = cap * std::tanh(l / cap);
      }
      out.push_back(std::move(logits));
    }
    return out;
  }

 private:
  bool phi3() const { return s_.architecture == "phi3"; }
  bool gemma2() const { return s_.architecture == "gemma2"; }
  bool gemma3() const { return s_.architecture == "gemma3"; }
  bool gemma() const { return gemma2() || gemma3(); }
  const std::vector<float>& w(const std::string& name) const { return m_.weights.at(name); }

  static std::vector<double> part(const std::vector<double>& y, std::size_t first, std::size_t count) {
    return {y.begin() + static_cast<std::ptrdiff_t>(first), y.begin() + static_cast<std::ptrdiff_t>(first + count)};
  }

  // gelu_pytorch_tanh, of x and of the result rounded to half precision as ggml's table has them.
  static double gelu(double x) {
    if (x <= -10.0) return 0.0;
    if (x >= 10.0) return x;
    const double h = fp16_to_float(float_to_fp16(static_cast<float>(x)));
    const double g = 0.5 * h * (1.0 + std::tanh(std::sqrt(2.0 / M_PI) * (h + 0.044715 * h * h * h)));
    return fp16_to_float(float_to_fp16(static_cast<float>(g)));
  }

  // W x + b for the tensors name.weight ([out][in]) and name.bias if there is one.
  std::vector<double> linear(const std::string& name, const std::vector<double>& input) const {
    const std::vector<float>& weight = w(name + ".weight");
    const std::vector<double> x =
        as_multiplied(s_.type, std::vector<float>(input.begin(), input.end()), 1, input.size());
    std::vector<double> y(weight.size() / x.size(), 0.0);
    for (std::size_t r = 0; r < y.size(); ++r) {
      for (std::size_t c = 0; c < x.size(); ++c) y[r] += weight[r * x.size() + c] * x[c];
    }
    if (const auto bias = m_.weights.find(name + ".bias"); bias != m_.weights.end()) {
      for (std::size_t r = 0; r < y.size(); ++r) y[r] += bias->second[r];
    }
    return y;
  }

  std::vector<double> rms_norm(const std::vector<double>& x, const std::vector<float>& weight) const {
    double sum = 0.0;
    for (double v : x) sum += v * v;
    const double scale = 1.0 / std::sqrt(sum / static_cast<double>(x.size()) + s_.rms_norm_eps);
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] * scale * weight[i];
    return y;
  }

  // Qwen3's q_norm and k_norm: RMSNorm over each head.
  void norm_heads(std::vector<double>& x, const std::vector<float>& weight) const {
    for (std::size_t h = 0; h < x.size() / weight.size(); ++h) {
      const auto head = x.begin() + static_cast<std::ptrdiff_t>(h * weight.size());
      const std::vector<double> normed =
          rms_norm(std::vector<double>(head, head + static_cast<std::ptrdiff_t>(weight.size())), weight);
      std::copy(normed.begin(), normed.end(), head);
    }
  }

  // Hugging Face's apply_rotary_pos_emb: x·cos + rotate_half(x)·sin, where rotate_half pairs
  // element i with i + head_dim/2, at frequency base^(-2i/head_dim) (divided by Llama 3's
  // factor) and position pos / scaling factor.
  // local: at rope_freq_base_sliding, without scaling (Gemma 3's sliding layers).
  void rotate(std::vector<double>& x, std::size_t n_heads, std::size_t pos, bool local = false) const {
    const std::size_t hd = s_.n_embd / s_.n_head;
    const double scaling = s_.rope_scaling_factor != 0.0f && !local ? s_.rope_scaling_factor : 1.0;
    const double t = static_cast<double>(pos) / scaling;
    const double base = local ? s_.rope_freq_base_sliding : s_.rope_freq_base;
    for (std::size_t h = 0; h < n_heads; ++h) {
      for (std::size_t i = 0; i < hd / 2; ++i) {
        double inv_freq = std::pow(base, -2.0 * static_cast<double>(i) / static_cast<double>(hd));
        if (s_.rope_freqs) inv_freq /= w("rope_freqs.weight")[i];
        double scale = 1.0;
        if (phi3() && s_.longrope_original_ctx != 0) {
          const bool long_context = s_.n_ctx > s_.longrope_original_ctx;
          inv_freq /= w(long_context ? "rope_factors_long.weight" : "rope_factors_short.weight")[i];
          scale = s_.longrope_attn_factor;
        }
        const double c = scale * std::cos(t * inv_freq), s = scale * std::sin(t * inv_freq);
        double& a = x[h * hd + i];
        double& b = x[h * hd + i + hd / 2];
        const double a0 = a, b0 = b;
        a = a0 * c - b0 * s;
        b = b0 * c + a0 * s;
      }
    }
  }

  static void add(std::vector<double>& x, const std::vector<double>& y) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += y[i];
  }

  const RandomModel& m_;
  const RandomModelSpec& s_;
};

}  // namespace saycan::lm::test
