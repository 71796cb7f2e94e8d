#pragma once
// Fitting output rows (lm/output_rows.hpp) so that a model says words it was never trained to
// say where they belong: next-token cross-entropy over chosen positions of chosen texts, with
// the network and every other row of the output layer held fixed. A position's logits are then
// fixed values plus features · row for the fitted tokens, so the loss is convex in the rows and
// full-batch Adam reaches its minimum in a few hundred steps of small matrix products. It lives
// in planner/, beside what it is for (planner/phrasing_adaptation.hpp), and steps with the
// value function's optimiser.
//
//   RowFitPositions positions(fitted_tokens, session.feature_width());
//   auto p = session.predict(continuation);        // after session.set_prompt(prompt)
//   for (i ...) positions.add(&p.features[i * width], &p.logits[i * n_vocab], n_vocab, continuation[i]);
//   auto fit = fit_output_rows(positions, initial_rows);
#include <cstddef>
#include <vector>

#include "lm/tokenizer.hpp"

namespace saycan::planner {

using lm::Token;

class RowFitPositions {
 public:
  // The tokens whose rows are fitted, distinct, over features of `width` floats.
  RowFitPositions(std::vector<Token> fitted, std::size_t width);

  // One position: its output features and the model's logits there (n_vocab), and the
  // token that comes next. The logits of the fitted tokens are not read: those come from the
  // rows being fitted.
  void add(const float* features, const float* logits, std::size_t n_vocab, Token next, float weight = 1.0f);

  const std::vector<Token>& fitted() const { return fitted_; }
  std::size_t width() const { return width_; }
  std::size_t size() const { return target_.size(); }
  // How many positions have a fitted token next.
  std::size_t fitted_targets() const;

 private:
  friend struct RowFitter;
  std::vector<Token> fitted_;
  std::size_t width_;
  std::vector<float> features_;         // size() × width
  std::vector<double> other_log_norm_;  // log Σ exp over the logits of the tokens not fitted
  std::vector<int> target_;             // index in fitted_ of the next token, or -1
  std::vector<double> target_logit_;    // the next token's fixed logit, when it is not fitted
  std::vector<float> weight_;
};

struct RowFitOptions {
  int iterations = 500;
  float learning_rate = 0.02f;  // Adam's
  // Weight of Σ‖row − initial‖² beside the mean loss: keeps rows near where they started
  // where the positions say little about them.
  float pull = 1e-3f;
};

struct RowFitResult {
  std::vector<float> rows;  // fitted().size() × width
  double loss_before = 0.0;  // mean cross-entropy per position, nats
  double loss_after = 0.0;
};

// Rows for positions.fitted(), starting from `initial` (fitted().size() × width floats: the
// model's own rows, say, and zeros for the other features). Throws std::invalid_argument without positions or for a wrong initial size.
RowFitResult fit_output_rows(const RowFitPositions& positions, const std::vector<float>& initial, RowFitOptions options = {});

}  // namespace saycan::planner
