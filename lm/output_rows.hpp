#pragma once
// Rows of the output layer that replace the model file's own for a few tokens: what a skill
// plugged in after training teaches the model to say (planner/phrasing_adaptation.hpp). A
// token's logit is then features · row, where the features are the final hidden state (after
// output_norm) followed by a context vector the caller sets on the session (the planner's: a
// summary of the request's words, planner/request_context.hpp), since a model trained to say
// only its own words keeps little of a new word of the request in its final state. Shifted
// tokens keep the file's row and add context · shift to their logit. Every other token keeps
// the file's row. The rows stay apart from the mapped file, which is read-only and may be
// shared.
#include <cstddef>
#include <span>
#include <vector>

#include "lm/tokenizer.hpp"

namespace saycan::lm {

class OutputRows {
 public:
  OutputRows() = default;
  // `rows` holds tokens.size() rows of n_embd + context_width floats, in the order of
  // `tokens`; `shifts` shifted.size() rows of context_width. Throws LmError for a token given
  // twice, a negative one, or rows of another size.
  OutputRows(std::vector<Token> tokens, std::vector<float> rows, std::size_t n_embd, std::size_t context_width = 0,
             std::vector<Token> shifted = {}, std::vector<float> shifts = {});

  bool empty() const { return tokens_.empty() && shifted_.empty(); }
  std::span<const Token> tokens() const { return tokens_; }
  std::span<const float> rows() const { return rows_; }
  std::span<const Token> shifted() const { return shifted_; }
  std::span<const float> shifts() const { return shifts_; }
  std::size_t n_embd() const { return n_embd_; }
  std::size_t context_width() const { return context_width_; }
  std::size_t width() const { return n_embd_ + context_width_; }

  // Overwrites the replaced tokens' logits of n rows, logits[r][token] = features[r] · row,
  // and shifts the shifted ones', logits[r][token] += context[r] · shift; features n × width().
  // The tokens must be < n_vocab (Transformer::set_output_rows checks).
  // The forward pass applies the rows only to features of their width: without the context
  // they were fitted with, the file's rows stand.
  void apply(const float* features, std::size_t n, float* logits, std::size_t n_vocab) const;

 private:
  std::vector<Token> tokens_, shifted_;
  std::vector<float> rows_, shifts_;
  std::size_t n_embd_ = 0;
  std::size_t context_width_ = 0;
};

}  // namespace saycan::lm
