#pragma once
// The transformer's forward pass over a batch of new tokens that follow what a KV cache
// holds. A batch is a tree rather than a sequence: each token follows either the cached
// tokens directly or an earlier token of the batch, and it attends to the cached tokens, its
// ancestors in the batch and itself. A prompt is the tree that is one chain; candidate
// continuations sharing prefixes are a token trie.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "lm/aligned_buffer.hpp"
#include "lm/kv_cache.hpp"
#include "lm/thread_pool.hpp"
#include "lm/tokenizer.hpp"
#include "lm/transformer.hpp"

namespace saycan::lm {

struct Batch {
  std::vector<Token> tokens;
  std::vector<std::size_t> positions;  // RoPE positions
  // parents[i]: the index in the batch of the token that token i follows, always < i, or -1
  // when it follows the cached tokens directly.
  std::vector<std::int32_t> parents;
  // Batch indices whose logits are wanted, increasing; the result has their rows in this order.
  std::vector<std::size_t> logit_rows;

  // A chain of tokens at positions first_position, first_position + 1, ...; logits for the
  // last token only, or for every token.
  static Batch sequence(std::span<const Token> tokens, std::size_t first_position, bool all_logits);
};

class ForwardPass {
 public:
  // The model and the pool must outlive the pass, which keeps its work buffers between runs.
  // n_ctx: the positions of the session it serves, which choose Phi-3's LongRoPE factors.
  ForwardPass(const Transformer& model, ThreadPool& pool, std::size_t n_ctx);

  // Evaluates the batch in the slots after cache.size(), which grows by the batch's size,
  // and returns the logits of batch.logit_rows (logit_rows.size() × n_vocab, row-major),
  // valid until the next run. Tokens must be < n_vocab and parents well formed (the caller's
  // checks).
  std::span<const float> run(const Batch& batch, KvCache& cache);
  // The context vector that follows the final hidden state in every row of features() from the
  // next run on (lm/output_rows.hpp); none at first.
  void set_context(std::span<const float> context) { context_.assign(context.begin(), context.end()); }
  // The output features of the last run's logit rows (logit_rows.size() × feature_width()):
  // the final hidden state (after output_norm), then the context; valid until the next run.
  std::span<const float> features() const { return context_.empty() ? std::span<const float>(hidden_) : features_; }
  std::size_t feature_width() const { return model_.config().n_embd + context_.size(); }

 private:
  void run_chunk(const Batch& batch, std::size_t begin, std::size_t end, std::size_t prefix, KvCache& cache,
                 float* hidden_out);

  const Transformer& model_;
  ThreadPool& pool_;
  const std::vector<float>& rope_factors_;
  // Work buffers, row-major, one row per token of the chunk (shapes in forward_pass.cpp).
  FloatBuffer x_, xb_, q_, att_, hb_, hb2_, rope_, rope_sliding_, mask_, window_mask_, hidden_, logits_;
  std::vector<float> context_;
  FloatBuffer features_;  // logit rows × feature_width(), when there is a context
};

}  // namespace saycan::lm
