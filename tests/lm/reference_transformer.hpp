#pragma once
// The Llama/Qwen2/Qwen3 forward pass written the plain way, as the Hugging Face implementation
// defines it: one token at a time, in double, RoPE by rotate_half on the unpermuted weights
// that make_random_model returns. The engine, which computes from the GGUF's permuted (llama)
// weights with llama.cpp's conventions, must agree with it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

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
      for (std::size_t il = 0; il < s_.n_layer; ++il) {
        const std::string blk = "blk." + std::to_string(il) + ".";
        std::vector<double> xn = rms_norm(x, w(blk + "attn_norm.weight"));
        std::vector<double> q = linear(blk + "attn_q", xn);
        std::vector<double> k = linear(blk + "attn_k", xn);
        if (s_.architecture == "qwen3") {
          norm_heads(q, w(blk + "attn_q_norm.weight"));
          norm_heads(k, w(blk + "attn_k_norm.weight"));
        }
        rotate(q, s_.n_head, pos);
        rotate(k, s_.n_head_kv, pos);
        keys[il].push_back(k);
        values[il].push_back(linear(blk + "attn_v", xn));

        std::vector<double> att(s_.n_embd, 0.0);
        for (std::size_t h = 0; h < s_.n_head; ++h) {
          const std::size_t g = h / group;
          std::vector<double> p(pos + 1);
          double max = -INFINITY;
          for (std::size_t j = 0; j <= pos; ++j) {
            double dot = 0.0;
            for (std::size_t i = 0; i < hd; ++i) dot += q[h * hd + i] * keys[il][j][g * hd + i];
            p[j] = dot / std::sqrt(static_cast<double>(hd));
            max = std::max(max, p[j]);
          }
          double sum = 0.0;
          for (double& e : p) sum += (e = std::exp(e - max));
          for (std::size_t j = 0; j <= pos; ++j) {
            for (std::size_t i = 0; i < hd; ++i) att[h * hd + i] += p[j] / sum * values[il][j][g * hd + i];
          }
        }
        add(x, linear(blk + "attn_output", att));

        xn = rms_norm(x, w(blk + "ffn_norm.weight"));
        std::vector<double> gate = linear(blk + "ffn_gate", xn);
        const std::vector<double> up = linear(blk + "ffn_up", xn);
        for (std::size_t i = 0; i < gate.size(); ++i) gate[i] = gate[i] / (1.0 + std::exp(-gate[i])) * up[i];
        add(x, linear(blk + "ffn_down", gate));
      }
      out.push_back(linear(s_.tied_output ? "token_embd" : "output", rms_norm(x, w("output_norm.weight"))));
    }
    return out;
  }

 private:
  const std::vector<float>& w(const std::string& name) const { return m_.weights.at(name); }

  // W x + b for the tensors name.weight ([out][in]) and name.bias if there is one.
  std::vector<double> linear(const std::string& name, const std::vector<double>& x) const {
    const std::vector<float>& weight = w(name + ".weight");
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
  void rotate(std::vector<double>& x, std::size_t n_heads, std::size_t pos) const {
    const std::size_t hd = s_.n_embd / s_.n_head;
    const double t = static_cast<double>(pos) / (s_.rope_scaling_factor != 0.0f ? s_.rope_scaling_factor : 1.0);
    for (std::size_t h = 0; h < n_heads; ++h) {
      for (std::size_t i = 0; i < hd / 2; ++i) {
        double inv_freq =
            std::pow(static_cast<double>(s_.rope_freq_base), -2.0 * static_cast<double>(i) / static_cast<double>(hd));
        if (s_.rope_freqs) inv_freq /= w("rope_freqs.weight")[i];
        const double c = std::cos(t * inv_freq), s = std::sin(t * inv_freq);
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
