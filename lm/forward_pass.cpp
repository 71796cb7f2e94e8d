#include "lm/forward_pass.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lm/eigen.hpp"
#include "lm/gelu.hpp"

namespace saycan::lm {

namespace {

// Tokens per chunk of a long batch; bounds the work buffers and the attention scores.
constexpr std::size_t kChunkTokens = 512;

Eigen::Index ix(std::size_t n) { return static_cast<Eigen::Index>(n); }

// y = x / rms(x) ⊙ w for n rows of w.size() floats, as ggml computes it: the sum of squares
// in double, then the scale and the weight as two float products.
void rms_norm(const float* x, const std::vector<float>& w, float eps, std::size_t n, float* y) {
  const std::size_t d = w.size();
  for (std::size_t t = 0; t < n; ++t, x += d, y += d) {
    double sum = 0.0;
    for (std::size_t i = 0; i < d; ++i) sum += static_cast<double>(x[i] * x[i]);
    const float mean = static_cast<float>(sum / static_cast<double>(d));
    const float scale = 1.0f / std::sqrt(mean + eps);
    for (std::size_t i = 0; i < d; ++i) y[i] = (x[i] * scale) * w[i];
  }
}

// cos and sin of every rotation pair of a head at position `pos`, interleaved (head_dim
// floats), as ggml's rope cache: the angle of pair i is pos · base^(-2i/head_dim), divided by
// the pair's frequency factor, times the linear scale, with theta stepped by repeated float
// products exactly as ggml steps it.
void rope_angles(const ModelConfig& c, float base, float freq_scale, const std::vector<float>& freq_factors,
                 std::size_t pos, float* cs) {
  const float theta_scale = std::pow(base, -2.0f / static_cast<float>(c.head_dim));
  float theta = static_cast<float>(pos);
  for (std::size_t i0 = 0; i0 < c.head_dim; i0 += 2) {
    const float factor = freq_factors.empty() ? 1.0f : freq_factors[i0 / 2];
    const float angle = freq_scale * (theta / factor);
    cs[i0] = std::cos(angle) * c.rope_attn_factor;
    cs[i0 + 1] = std::sin(angle) * c.rope_attn_factor;
    theta *= theta_scale;
  }
}

// Rotates each of the n_heads heads of one token's row in place. Normal layout: pair i is
// (2i, 2i+1); NeoX: (i, i + head_dim/2).
void rope(float* row, std::size_t n_heads, std::size_t head_dim, RopeLayout layout, const float* cs) {
  const std::size_t stride = layout == RopeLayout::normal ? 1 : head_dim / 2;
  for (std::size_t h = 0; h < n_heads; ++h) {
    float* head = row + h * head_dim;
    for (std::size_t i0 = 0; i0 < head_dim; i0 += 2) {
      float* a = head + (layout == RopeLayout::normal ? i0 : i0 / 2);
      const float x0 = a[0];
      const float x1 = a[stride];
      a[0] = x0 * cs[i0] - x1 * cs[i0 + 1];
      a[stride] = x0 * cs[i0 + 1] + x1 * cs[i0];
    }
  }
}

// Row-wise softmax in place, with Eigen's vectorised exp; every row has at least one finite
// entry (the token itself). Eigen's exp clamps its argument at -88.4, so masked entries come
// out near 1e-38 rather than 0: far below what a float sum of ones can resolve.
void softmax_rows(RowMatrix& s) {
  for (Eigen::Index r = 0; r < s.rows(); ++r) {
    auto row = s.row(r).array();
    row = (row - row.maxCoeff()).exp();
    row /= row.sum();
  }
}

// h = silu(g) ⊙ u, silu(g) = g / (1 + e^-g), with Eigen's vectorised exp.
void swiglu(float* g, const float* u, std::size_t n) {
  Eigen::Map<Eigen::ArrayXf> gate(g, ix(n));
  const Eigen::Map<const Eigen::ArrayXf> up(u, ix(n));
  gate = gate / (1.0f + (-gate).exp()) * up;
}

// x = cap · tanh(x / cap) for n floats, as ggml: a product by 1/cap, tanh, a product by cap.
void soft_cap(float* x, std::size_t n, float cap) {
  Eigen::Map<Eigen::ArrayXf> a(x, ix(n));
  a = cap * (a * (1.0f / cap)).tanh();
}

// Moves rows[r] to row r (rows increasing), for the rows that go on past the last layer's
// keys and values.
void keep_rows(float* m, std::size_t width, const std::vector<std::size_t>& rows) {
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r] != r) std::copy_n(m + rows[r] * width, width, m + r * width);
  }
}

}  // namespace

Batch Batch::sequence(std::span<const Token> tokens, std::size_t first_position, bool all_logits) {
  Batch b;
  b.tokens.assign(tokens.begin(), tokens.end());
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    b.positions.push_back(first_position + i);
    b.parents.push_back(static_cast<std::int32_t>(i) - 1);
    if (all_logits || i + 1 == tokens.size()) b.logit_rows.push_back(i);
  }
  return b;
}

ForwardPass::ForwardPass(const Transformer& model, ThreadPool& pool, std::size_t n_ctx)
    : model_(model), pool_(pool), rope_factors_(model.weights().rope_factors(model.config(), n_ctx)) {}

std::span<const float> ForwardPass::run(const Batch& batch, KvCache& cache) {
  const ModelConfig& c = model_.config();
  const std::size_t prefix = cache.size();
  const std::size_t n_tokens = batch.tokens.size();
  cache.resize(prefix + n_tokens);

  const std::size_t n_out = batch.logit_rows.size();
  hidden_.resize(n_out * c.n_embd);  // n_out × n_embd
  for (std::size_t begin = 0; begin < n_tokens; begin += kChunkTokens) {
    const std::size_t end = std::min(n_tokens, begin + kChunkTokens);
    const auto out_begin = std::lower_bound(batch.logit_rows.begin(), batch.logit_rows.end(), begin);
    run_chunk(batch, begin, end, prefix, cache,
              hidden_.data() + static_cast<std::size_t>(out_begin - batch.logit_rows.begin()) * c.n_embd);
  }
  // features = [hidden | context], row by row
  const std::size_t width = feature_width();
  features_.resize(context_.empty() ? 0 : n_out * width);
  for (std::size_t r = 0; r < n_out && !context_.empty(); ++r) {
    std::copy_n(&hidden_[r * c.n_embd], c.n_embd, &features_[r * width]);
    std::copy(context_.begin(), context_.end(), &features_[r * width + c.n_embd]);
  }

  // logits = hidden · W_outᵀ (+ b)                 n_out × n_vocab
  logits_.resize(n_out * c.n_vocab);
  model_.weights().output.apply(hidden_.data(), n_out, logits_.data(), pool_);
  // The cap is the file's output layer's; output rows set or shift logits past it.
  if (c.final_softcap != 0.0f) soft_cap(logits_.data(), logits_.size(), c.final_softcap);
  if (model_.output_rows().width() == width)
    model_.output_rows().apply(features().data(), n_out, logits_.data(), c.n_vocab);
  return {logits_.data(), n_out * c.n_vocab};
}

// Tokens [begin, end) of the batch, in cache slots prefix + begin ..; the final hidden states
// (after output_norm) of its logit rows go to hidden_out.
void ForwardPass::run_chunk(const Batch& batch, std::size_t begin, std::size_t end, std::size_t prefix, KvCache& cache,
                            float* hidden_out) {
  const ModelConfig& c = model_.config();
  const ModelWeights& w = model_.weights();
  const std::size_t n = end - begin;  // tokens in this chunk
  const std::size_t d = c.n_embd, hd = c.head_dim, dq = c.n_embd_q(), dkv = c.n_embd_kv(), ff = c.n_ff;
  const std::size_t first_slot = prefix + begin;
  const std::size_t n_keys = prefix + end;           // cache slots a query of this chunk may see
  const std::size_t group = c.n_head / c.n_head_kv;  // query heads per key/value head
  const float kq_scale = c.attention_scale;

  // Rows of the chunk whose logits are wanted.
  std::vector<std::size_t> out_rows;
  for (std::size_t i : batch.logit_rows) {
    if (i >= begin && i < end) out_rows.push_back(i - begin);
  }

  x_.resize(n * d);
  xb_.resize(n * d);
  q_.resize(n * dq);
  att_.resize(n * dq);
  hb_.resize(n * ff);
  hb2_.resize(n * ff);
  rope_.resize(n * hd);
  mask_.resize(n * end);

  // x = token_embd[tokens] · embedding_scale                    n × d
  for (std::size_t i = 0; i < n; ++i) w.token_embd.row(static_cast<std::size_t>(batch.tokens[begin + i]), &x_[i * d]);
  if (c.embedding_scale != 1.0f) {
    for (std::size_t i = 0; i < n * d; ++i) x_[i] *= c.embedding_scale;
  }
  // cos, sin of each token's position                           n × hd
  for (std::size_t i = 0; i < n; ++i) {
    rope_angles(c, c.rope_freq_base, c.rope_freq_scale, rope_factors_, batch.positions[begin + i], &rope_[i * hd]);
  }
  // and at the sliding layers' base and scale, where they differ (gemma3)
  const bool sliding_base = c.sliding_window != 0 && (c.rope_freq_base_sliding != c.rope_freq_base ||
                                                      c.rope_freq_scale_sliding != c.rope_freq_scale);
  rope_sliding_.resize(sliding_base ? n * hd : 0);
  for (std::size_t i = 0; i < n && sliding_base; ++i) {
    rope_angles(c, c.rope_freq_base_sliding, c.rope_freq_scale_sliding, rope_factors_, batch.positions[begin + i],
                &rope_sliding_[i * hd]);
  }
  for (std::size_t i = 0; i < n; ++i) cache.positions()[first_slot + i] = batch.positions[begin + i];
  // mask over the batch's slots: 0 for the token's ancestors and itself, -inf otherwise;
  // the cached slots before the batch are visible to all       n × end
  std::fill(mask_.begin(), mask_.end(), -std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::int32_t a = static_cast<std::int32_t>(begin + i); a >= 0;
         a = batch.parents[static_cast<std::size_t>(a)]) {
      mask_[i * end + static_cast<std::size_t>(a)] = 0.0f;
    }
  }
  // the mask of the sliding layers over every slot: also -inf for the keys that are
  // sliding_window or more positions before the query; built only where it cuts   n × n_keys
  bool window_cuts = false;
  if (c.sliding_window != 0) {
    const std::size_t* key_positions = cache.positions();
    const std::size_t last_query = *std::max_element(&batch.positions[begin], &batch.positions[begin] + n);
    window_cuts = last_query >= *std::min_element(key_positions, key_positions + n_keys) + c.sliding_window;
  }
  window_mask_.resize(window_cuts ? n * n_keys : 0);
  for (std::size_t i = 0; i < n && window_cuts; ++i) {
    float* row = &window_mask_[i * n_keys];
    std::fill_n(row, prefix, 0.0f);
    std::copy_n(&mask_[i * end], end, row + prefix);
    for (std::size_t j = 0; j < n_keys; ++j) {
      if (batch.positions[begin + i] >= cache.positions()[j] + c.sliding_window)
        row[j] = -std::numeric_limits<float>::infinity();
    }
  }

  std::size_t rows = n;  // rows still being computed: all of them, up to the last layer's attention
  for (std::size_t il = 0; il < c.n_layer; ++il) {
    const LayerWeights& l = w.layers[il];
    float* k = cache.keys(il) + first_slot * dkv;    // this chunk's keys in the cache, n × dkv
    float* v = cache.values(il) + first_slot * dkv;  // and values, n × dkv

    // ---- attention ----
    // xb = rms_norm(x) ⊙ attn_norm                              n × d
    rms_norm(x_.data(), l.attn_norm, c.rms_norm_eps, n, xb_.data());
    // q = xb · Wqᵀ + bq                                         n × (n_head · hd)
    // k = xb · Wkᵀ + bk,  v = xb · Wvᵀ + bv, into the cache     n × (n_head_kv · hd)
    l.q.apply(xb_.data(), n, q_.data(), pool_);
    l.k.apply(xb_.data(), n, k, pool_);
    l.v.apply(xb_.data(), n, v, pool_);
    // Qwen3, Gemma 3: q_h = rms_norm(q_h) ⊙ q_norm, k_g = rms_norm(k_g) ⊙ k_norm, head by head
    if (!l.q_norm.empty()) {
      rms_norm(q_.data(), l.q_norm, c.rms_norm_eps, n * c.n_head, q_.data());
      rms_norm(k, l.k_norm, c.rms_norm_eps, n * c.n_head_kv, k);
    }
    // RoPE on q and k, each token at its own position
    const bool sliding = c.is_sliding(il);
    const float* angles = sliding && !rope_sliding_.empty() ? rope_sliding_.data() : rope_.data();
    for (std::size_t i = 0; i < n; ++i) {
      rope(&q_[i * dq], c.n_head, hd, c.rope_layout, angles + i * hd);
      rope(k + i * dkv, c.n_head_kv, hd, c.rope_layout, angles + i * hd);
    }
    // Past the last layer's keys and values only the rows whose logits are wanted matter.
    if (il + 1 == c.n_layer) {
      rows = out_rows.size();
      if (rows == 0) return;
      keep_rows(q_.data(), dq, out_rows);
      keep_rows(x_.data(), d, out_rows);
      keep_rows(mask_.data(), end, out_rows);
      if (!window_mask_.empty()) keep_rows(window_mask_.data(), n_keys, out_rows);
    }
    // per head h (key/value head g = h / group):
    //   s   = q_h · k_gᵀ · attention_scale                       rows × n_keys
    //   s   = cap · tanh(s / cap), with a soft cap (gemma2)
    //   s  += mask, the window's on a sliding layer
    //   att_h = softmax(s) · v_g                                 rows × hd
    const bool windowed = sliding && !window_mask_.empty();
    const float* keys = cache.keys(il);
    const float* values = cache.values(il);
    pool_.for_each(c.n_head, [&](std::size_t h, std::size_t) {
      const std::size_t g = h / group;
      const ConstMatrixMap Q(&q_[h * hd], ix(rows), ix(hd), Eigen::OuterStride<>(ix(dq)));
      const ConstMatrixMap K(keys + g * hd, ix(n_keys), ix(hd), Eigen::OuterStride<>(ix(dkv)));
      const ConstMatrixMap V(values + g * hd, ix(n_keys), ix(hd), Eigen::OuterStride<>(ix(dkv)));
      thread_local RowMatrix s;
      s.noalias() = kq_scale * (Q * K.transpose());
      if (c.attn_softcap != 0.0f) soft_cap(s.data(), static_cast<std::size_t>(s.size()), c.attn_softcap);
      if (windowed) {
        s += ConstMatrixMap(window_mask_.data(), ix(rows), ix(n_keys), Eigen::OuterStride<>(ix(n_keys)));
      } else {
        s.rightCols(ix(end)) += ConstMatrixMap(mask_.data(), ix(rows), ix(end), Eigen::OuterStride<>(ix(end)));
      }
      softmax_rows(s);
      MatrixMap att(&att_[h * hd], ix(rows), ix(hd), Eigen::OuterStride<>(ix(dq)));
      att.noalias() = s * V;
    });
    // x = x + att · Woᵀ, rms_norm'd ⊙ attn_post_norm first if there is one (gemma)   rows × d
    l.o.apply(att_.data(), rows, xb_.data(), pool_);
    if (!l.attn_post_norm.empty()) rms_norm(xb_.data(), l.attn_post_norm, c.rms_norm_eps, rows, xb_.data());
    for (std::size_t i = 0; i < rows * d; ++i) x_[i] += xb_[i];

    // ---- feed-forward (SwiGLU, or GeGLU for gemma) ----
    // xb = rms_norm(x) ⊙ ffn_norm                               rows × d
    rms_norm(x_.data(), l.ffn_norm, c.rms_norm_eps, rows, xb_.data());
    // hb = silu(xb · Wgateᵀ) ⊙ (xb · Wupᵀ), or gelu(...) ⊙ ...    rows × ff
    l.gate.apply(xb_.data(), rows, hb_.data(), pool_);
    l.up.apply(xb_.data(), rows, hb2_.data(), pool_);
    if (c.gate_activation == GateActivation::gelu_tanh) {
      geglu(hb_.data(), hb2_.data(), rows * ff);
    } else {
      swiglu(hb_.data(), hb2_.data(), rows * ff);
    }
    // x = x + hb · Wdownᵀ, rms_norm'd ⊙ ffn_post_norm first if there is one (gemma)   rows × d
    l.down.apply(hb_.data(), rows, xb_.data(), pool_);
    if (!l.ffn_post_norm.empty()) rms_norm(xb_.data(), l.ffn_post_norm, c.rms_norm_eps, rows, xb_.data());
    for (std::size_t i = 0; i < rows * d; ++i) x_[i] += xb_[i];
  }
  // hidden = rms_norm(x) ⊙ output_norm                          rows × d
  rms_norm(x_.data(), w.output_norm, c.rms_norm_eps, rows, hidden_out);
}

}  // namespace saycan::lm
