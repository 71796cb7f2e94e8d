#pragma once
// Fitting output rows (lm/output_rows.hpp) so that a model says words it was never trained to
// say where they belong: cross-entropy over chosen positions of chosen texts, to the next token
// or to the model's own distribution there, with the network and the rest of the output layer
// held fixed. Two kinds of token are fitted: those whose whole row (over the final hidden state
// and the context) is learned, new words and the built-in skills' first words and places ("go"
// must come before "wave" when the robot is elsewhere); and shifted ones, which keep the file's
// row and learn a row over the context only, added to their logit ("done"). A position's
// logits are then fixed values plus linear functions of the rows, so the loss is convex in them
// and full-batch Adam reaches its minimum in a few hundred steps of small matrix products. It
// lives in planner/, beside what it is for (planner/phrasing_adaptation.hpp), and steps with
// the value function's optimiser.
//
//   RowFitPositions positions(new_tokens, session.feature_width(), shifted_tokens, context_width);
//   auto p = session.predict(continuation);        // after session.set_prompt(prompt)
//   for (i ...) positions.add(&p.features[i * width], &p.logits[i * n_vocab], n_vocab, continuation[i]);
//   auto fit = fit_output_rows(positions, initial_rows);
#include <cstddef>
#include <functional>
#include <vector>

#include "lm/tokenizer.hpp"

namespace saycan::planner {

using lm::Token;

class RowFitPositions {
 public:
  // The new tokens' rows are fitted over features of `width` floats, whose last
  // `context_width` are the context; the shifted tokens' over the context alone. All distinct.
  // Throws std::invalid_argument for a context wider than the features or a token of both kinds.
  RowFitPositions(std::vector<Token> fitted, std::size_t width, std::vector<Token> shifted = {},
                  std::size_t context_width = 0);

  // One position: its output features and the model's logits there (n_vocab), and the
  // token that comes next. The logits of the new tokens are not read: those come from the
  // rows being fitted. Positions in a row with the same context share its shift.
  void add(const float* features, const float* logits, std::size_t n_vocab, Token next, float weight = 1.0f);
  // One position whose target is the model's own distribution there (the softmax of `logits`)
  // rather than one next token: its loss is the cross-entropy from what the model said, least
  // where the fitted rows leave that distribution as it was. Dialogues the model already
  // answers keep their whole distribution so, not only the token that came next.
  void add_kept(const float* features, const float* logits, std::size_t n_vocab, float weight = 1.0f);

  const std::vector<Token>& fitted() const { return fitted_; }
  const std::vector<Token>& shifted() const { return shifted_; }
  std::size_t width() const { return width_; }
  std::size_t context_width() const { return context_width_; }
  std::size_t size() const { return target_.size(); }
  // How many positions have a new token next.
  std::size_t fitted_targets() const;

 private:
  friend struct RowFitter;
  // Adds the features, the others' log-normaliser and the fixed logits of a position.
  void add_position(const float* features, const float* logits, std::size_t n_vocab, float weight);
  // Which of n_vocab tokens are fitted or shifted, made once for all positions.
  const std::vector<bool>& variable(std::size_t n_vocab);

  std::vector<Token> fitted_, shifted_;
  std::vector<bool> variable_;
  std::size_t width_, context_width_;
  std::vector<float> features_;         // size() × width
  std::vector<double> other_log_norm_;  // log Σ exp over the logits of the tokens of neither kind
  std::vector<float> shifted_logits_;   // size() × shifted: their fixed logits
  std::vector<int> target_;             // index of the next token in fitted_, then shifted_; or -1
  std::vector<double> target_logit_;    // the next token's fixed logit, when it is of neither kind;
                                        // at a kept position, the others' logits weighed by the target
  std::vector<int> kept_of_;            // per position, its row of kept_, or -1
  std::vector<float> kept_;             // per kept position, the target over fitted_, then shifted_
  std::vector<float> weight_;
  std::vector<float> contexts_;          // one per run of positions with the same context
  std::vector<std::size_t> context_of_;  // per position
};

struct RowFitOptions {
  int iterations = 500;
  float learning_rate = 0.02f;  // Adam's
  // Weight of Σ‖row − initial‖² (and of Σ‖shift‖²) beside the mean loss: keeps rows near
  // where they started where the positions say little about them. Kept positions
  // (add_kept) hold the rows where the model already answers, so the pull can be weak.
  float pull = 3e-4f;
  // Called after each iteration with how many are done: a fit on many positions takes a while.
  std::function<void(int done)> on_iteration;
};

struct RowFitResult {
  std::vector<float> rows;    // fitted().size() × width
  std::vector<float> shifts;  // shifted().size() × context_width
  double loss_before = 0.0;   // mean cross-entropy per position, nats
  double loss_after = 0.0;
};

// Rows for positions.fitted(), starting from `initial` (fitted().size() × width floats: the
// model's own rows, say, and zeros for the context), and shifts from zero. Throws
// std::invalid_argument without positions or for a wrong initial size.
RowFitResult fit_output_rows(const RowFitPositions& positions, const std::vector<float>& initial,
                             RowFitOptions options = {});

}  // namespace saycan::planner
