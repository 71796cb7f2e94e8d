#pragma once
// One KV cache over a model: a prompt evaluated once and kept, extended rather than
// recomputed when it grows, and any number of candidate continuations scored after it.
//
//   saycan::lm::Session session(model);
//   session.set_prompt(prompt_tokens);                   // evaluates what is not cached yet
//   auto scores = session.score(candidate_tokens);       // log p of each candidate after it
//
// Not thread-safe; one session per thread (sessions over one model may run in parallel).
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "lm/aligned_buffer.hpp"
#include "lm/forward_pass.hpp"
#include "lm/kv_cache.hpp"
#include "lm/thread_pool.hpp"
#include "lm/token_trie.hpp"
#include "lm/tokenizer.hpp"
#include "lm/transformer.hpp"

namespace saycan::lm {

class LanguageModel;

struct SessionOptions {
  std::size_t n_ctx = 0;    // positions the session may use; 0: the model's context length
  std::size_t threads = 0;  // threads of the forward pass, the caller's included; 0: one per core
};

struct CandidateScore {
  double sum_logprob = 0.0;   // Σ log p(token | prompt, earlier tokens)
  double mean_logprob = 0.0;  // sum_logprob / tokens
  std::size_t tokens = 0;
};

class Session {
 public:
  // The model must outlive the session. Cache memory grows with use, not with n_ctx.
  explicit Session(const Transformer& model, SessionOptions options = {});
  explicit Session(const LanguageModel& model, SessionOptions options = {});

  // Makes the cached sequence equal `tokens`: keeps the longest common prefix with what is
  // cached and evaluates only the rest (a growing prompt is extended, not recomputed).
  // Throws LmError for a token outside the vocabulary or a prompt longer than n_ctx.
  void set_prompt(std::span<const Token> tokens);
  std::span<const Token> prompt() const { return tokens_; }
  // Logits after the prompt's last token (n_vocab); empty for an empty prompt.
  std::span<const float> last_logits() const { return last_logits_; }

  // Logits of every position of `tokens` (tokens.size() × n_vocab, row-major), evaluated from
  // an empty cache; the session's prompt is then `tokens`.
  std::vector<float> logits_all(std::span<const Token> tokens);

  // For each candidate: the sum and mean of log p(token) after the prompt, each token
  // conditioned on the prompt and the candidate's tokens before it. The candidates' tokens
  // form a prefix trie evaluated in one batch after the cached prompt, each node once, each
  // seeing only the prompt and its own ancestors. Results in the order of `candidates`.
  // Throws LmError without a prompt, for an empty candidate, a token outside the vocabulary,
  // or a candidate reaching past n_ctx.
  std::vector<CandidateScore> score(std::span<const std::vector<Token>> candidates);
  // For each candidate: Σ log p(token | ...) with p renormalised, at each token, among the
  // tokens that continue some candidate there: the candidate's probability when the model may
  // write nothing but the candidates' texts. Past the token where it parts from every other
  // candidate, a candidate pays nothing more, however unsure the model is of how its text goes
  // on; so only the trie's nodes up to where candidates part are evaluated, and logits only
  // where they do. Throws as score does.
  std::vector<double> score_among(std::span<const std::vector<Token>> candidates);

  // What predicts each token of `continuation` after the prompt: for token i, the output
  // features (ForwardPass::features) and the logits at the token before it, the prompt's last
  // for i = 0. For fitting output rows (planner/output_row_fit.hpp). The prompt stays as it
  // was. Throws LmError as score does.
  struct Predictions {
    std::vector<float> features;  // continuation.size() × feature_width()
    std::vector<float> logits;    // continuation.size() × n_vocab
  };
  std::size_t feature_width() const { return pass_->feature_width(); }
  // The context vector of the output features (ForwardPass::set_context) for what is evaluated
  // from now on; the model's output rows read it when they were fitted with one of its width.
  // Set it before the prompt it belongs to: a prompt already cached keeps what it was run with.
  void set_context(std::span<const float> context) { pass_->set_context(context); }
  Predictions predict(std::span<const Token> continuation);

  std::size_t n_ctx() const { return n_ctx_; }
  // Tokens run through the network so far (prompt tokens and trie nodes), for tests and
  // benchmarks of what the cache saves.
  std::size_t tokens_evaluated() const { return tokens_evaluated_; }

 private:
  void check_tokens(std::span<const Token> tokens, const char* what) const;
  // The candidates' trie after checking them and that they fit after the prompt.
  TokenTrie checked_trie(std::span<const std::vector<Token>> candidates) const;
  // Evaluates a batch after the prompt and drops it from the cache again.
  std::span<const float> run_after_prompt(const Batch& batch);
  void clear();

  const Transformer* model_;
  std::size_t n_ctx_;
  std::unique_ptr<ThreadPool> pool_;
  std::unique_ptr<ForwardPass> pass_;
  KvCache cache_;
  std::vector<Token> tokens_;  // what the cache holds
  FloatBuffer last_logits_;
  FloatBuffer last_features_;  // the prompt's last token's output features
  std::size_t tokens_evaluated_ = 0;
};

}  // namespace saycan::lm
