#include "lm/model_weights.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "lm/dequantize.hpp"
#include "lm/gguf_error.hpp"
#include "lm/lm_error.hpp"

namespace saycan::lm {

void Linear::apply(const float* x, std::size_t n, float* y, ThreadPool& pool) const {
  weight.multiply(x, n, y, pool);
  if (bias.empty()) return;
  for (std::size_t t = 0; t < n; ++t) {
    float* row = y + t * bias.size();
    for (std::size_t i = 0; i < bias.size(); ++i) row[i] += bias[i];
  }
}

namespace {

std::string shape_text(const std::vector<std::uint64_t>& dims) {
  std::string text = "[";
  for (std::size_t i = 0; i < dims.size(); ++i) text += (i == 0 ? "" : ", ") + std::to_string(dims[i]);
  return text + "]";
}

class TensorReader {
 public:
  explicit TensorReader(const GgufFile& file) : file_(file) {}

  // `dims` in ggml order: a matrix of r rows of c weights is [c, r].
  const GgufTensor* find(const std::string& name, const std::vector<std::uint64_t>& dims) const {
    const GgufTensor* t = file_.find_tensor(name);
    if (t == nullptr) return nullptr;
    const std::vector<std::uint64_t> actual(t->dims.begin(), t->dims.begin() + t->n_dims);
    if (actual != dims) fail(*t, "has shape " + shape_text(actual) + ", expected " + shape_text(dims));
    return t;
  }
  const GgufTensor& get(const std::string& name, const std::vector<std::uint64_t>& dims) const {
    const GgufTensor* t = find(name, dims);
    if (t == nullptr) throw LmError(file_.source() + ": tensor '" + name + "' not found");
    return *t;
  }

  WeightMatrix matrix(const GgufTensor& t) const { return WeightMatrix::view(t, file_.source()); }
  WeightMatrix matrix(const std::string& name, std::size_t rows, std::size_t cols) const {
    return matrix(get(name, {cols, rows}));
  }
  // Norms, biases and frequency factors are float tensors: llama.cpp's converter writes every
  // one-dimensional tensor as f32 and llama-quantize leaves them so.
  std::vector<float> floats(const GgufTensor& t) const {
    if (t.type != GgmlType::F32 && t.type != GgmlType::F16 && t.type != GgmlType::BF16) {
      fail(t, "has type " + std::string(ggml_type_name(t.type)) + ", a vector must be f32, f16 or bf16");
    }
    try {
      return dequantize(t);
    } catch (const GgufError& error) {
      throw LmError(file_.source() + ": " + error.what());
    }
  }
  std::vector<float> vector(const std::string& name, std::size_t n) const { return floats(get(name, {n})); }
  std::vector<float> optional_vector(const std::string& name, std::size_t n) const {
    const GgufTensor* t = find(name, {n});
    return t == nullptr ? std::vector<float>{} : floats(*t);
  }
  // blk.N.attn_q.weight with its optional blk.N.attn_q.bias.
  Linear linear(const std::string& name, std::size_t n_in, std::size_t n_out) const {
    return {matrix(name + ".weight", n_out, n_in), optional_vector(name + ".bias", n_out)};
  }
  // Frequency factors, each of which divides a rotation angle.
  std::vector<float> optional_factors(const std::string& name, std::size_t n) const {
    std::vector<float> factors = optional_vector(name, n);
    for (std::size_t i = 0; i < factors.size(); ++i) {
      if (!(factors[i] > 0.0f) || !std::isfinite(factors[i])) {
        throw LmError(file_.source() + ": tensor '" + name + "' element " + std::to_string(i) + " is " +
                      std::to_string(factors[i]) + ", a frequency factor must be positive and finite");
      }
    }
    return factors;
  }

 private:
  [[noreturn]] void fail(const GgufTensor& t, const std::string& message) const {
    throw LmError(file_.source() + ": tensor '" + std::string(t.name) + "' " + message);
  }
  const GgufFile& file_;
};

// The part of a fused layer's output rows [first, first + count).
Linear part(const Linear& fused, std::size_t first, std::size_t count) {
  return {fused.weight.row_range(first, count),
          fused.bias.empty() ? std::vector<float>{}
                             : std::vector<float>(fused.bias.begin() + static_cast<std::ptrdiff_t>(first),
                                                  fused.bias.begin() + static_cast<std::ptrdiff_t>(first + count))};
}

}  // namespace

ModelWeights ModelWeights::from_gguf(const GgufFile& file, const ModelConfig& c) {
  const TensorReader r(file);
  ModelWeights w;
  w.token_embd = r.matrix("token_embd.weight", c.n_vocab, c.n_embd);
  for (std::size_t il = 0; il < c.n_layer; ++il) {
    const std::string blk = "blk." + std::to_string(il) + ".";
    LayerWeights& l = w.layers.emplace_back();
    l.attn_norm = r.vector(blk + "attn_norm.weight", c.n_embd);
    // llama.cpp takes a fused attn_qkv where there is one, for every architecture.
    if (const std::size_t n_qkv = c.n_embd_q() + 2 * c.n_embd_kv();
        r.find(blk + "attn_qkv.weight", {c.n_embd, n_qkv})) {
      const Linear qkv = r.linear(blk + "attn_qkv", c.n_embd, n_qkv);
      l.q = part(qkv, 0, c.n_embd_q());
      l.k = part(qkv, c.n_embd_q(), c.n_embd_kv());
      l.v = part(qkv, c.n_embd_q() + c.n_embd_kv(), c.n_embd_kv());
    } else {
      l.q = r.linear(blk + "attn_q", c.n_embd, c.n_embd_q());
      l.k = r.linear(blk + "attn_k", c.n_embd, c.n_embd_kv());
      l.v = r.linear(blk + "attn_v", c.n_embd, c.n_embd_kv());
    }
    // Qwen3 and Gemma 3 normalise each head of Q and K before RoPE; the others have no such
    // weights.
    if (c.architecture == Architecture::qwen3 || c.architecture == Architecture::gemma3) {
      l.q_norm = r.vector(blk + "attn_q_norm.weight", c.head_dim);
      l.k_norm = r.vector(blk + "attn_k_norm.weight", c.head_dim);
    }
    l.o = r.linear(blk + "attn_output", c.n_embd_q(), c.n_embd);
    const bool post_norms = c.architecture == Architecture::gemma2 || c.architecture == Architecture::gemma3;
    if (post_norms) l.attn_post_norm = r.vector(blk + "post_attention_norm.weight", c.n_embd);
    l.ffn_norm = r.vector(blk + "ffn_norm.weight", c.n_embd);
    if (c.architecture == Architecture::phi3) {
      const Linear gate_up = r.linear(blk + "ffn_up", c.n_embd, 2 * c.n_ff);
      l.gate = part(gate_up, 0, c.n_ff);
      l.up = part(gate_up, c.n_ff, c.n_ff);
    } else {
      l.gate = r.linear(blk + "ffn_gate", c.n_embd, c.n_ff);
      l.up = r.linear(blk + "ffn_up", c.n_embd, c.n_ff);
    }
    l.down = r.linear(blk + "ffn_down", c.n_ff, c.n_embd);
    if (post_norms) l.ffn_post_norm = r.vector(blk + "post_ffw_norm.weight", c.n_embd);
  }
  w.output_norm = r.vector("output_norm.weight", c.n_embd);
  // Gemma 2's output is its token embedding, whatever else the file holds.
  const GgufTensor* output =
      c.architecture == Architecture::gemma2 ? nullptr : r.find("output.weight", {c.n_embd, c.n_vocab});
  w.output_tied = output == nullptr;
  w.output = {w.output_tied ? w.token_embd : r.matrix(*output), r.optional_vector("output.bias", c.n_vocab)};
  w.rope_freqs = r.optional_factors("rope_freqs.weight", c.head_dim / 2);
  if (c.architecture == Architecture::phi3) {
    w.rope_factors_long = r.optional_factors("rope_factors_long.weight", c.head_dim / 2);
    w.rope_factors_short = r.optional_factors("rope_factors_short.weight", c.head_dim / 2);
    if (w.rope_factors_long.empty() != w.rope_factors_short.empty()) {
      throw LmError(file.source() + ": tensor '" +
                    (w.rope_factors_long.empty() ? "rope_factors_long.weight" : "rope_factors_short.weight") +
                    "' not found (LongRoPE needs both the long and the short factors)");
    }
  }
  return w;
}

}  // namespace saycan::lm
