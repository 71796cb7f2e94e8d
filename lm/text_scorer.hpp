#pragma once
// The text-level scoring call the planner makes: a fixed set of candidate continuations, as
// texts, scored after prompt after prompt. The candidates are encoded once; the prompt's
// tokens stay cached between calls, so a prompt that grows by a line per step costs only the
// new line.
//
//   saycan::lm::TextScorer scorer(model, skill_texts_with_leading_space);
//   auto scores = scorer.score("Human: bring me a snack\nRobot: 1.");
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lm/language_model.hpp"
#include "lm/session.hpp"

namespace saycan::lm {

class TextScorer {
 public:
  // Each candidate is encoded with encode_continuation (as it tokenizes right after the
  // prompt). The model must outlive the scorer. Throws LmError for a candidate that encodes
  // to no tokens.
  TextScorer(const LanguageModel& model, std::span<const std::string> candidates, SessionOptions options = {});

  // The prompt's tokens, with BOS where the vocabulary asks for it; with control_tokens, the
  // texts of control tokens in it (a chat template's markers) are those tokens.
  std::vector<Token> encode(std::string_view prompt, bool control_tokens = false) const;
  // Whether the prompt leaves room in the context for the longest candidate after it.
  bool fits(std::span<const Token> prompt) const;

  // Results in the order of the candidates. Throws LmError as Session::score does (a prompt
  // that encodes to no tokens, the context exceeded).
  std::vector<CandidateScore> score(std::span<const Token> prompt);
  std::vector<CandidateScore> score(std::string_view prompt) { return score(encode(prompt)); }
  // Each candidate's log-likelihood among the candidates (Session::score_among).
  std::vector<double> score_among(std::span<const Token> prompt);

  std::size_t candidates() const { return candidates_.size(); }
  const LanguageModel& model() const { return model_; }
  // See Session::set_context.
  void set_context(std::span<const float> context) { session_.set_context(context); }
  const Session& session() const { return session_; }

 private:
  const LanguageModel& model_;
  Session session_;
  std::vector<std::vector<Token>> candidates_;
  std::size_t longest_candidate_ = 0;  // tokens
};

}  // namespace saycan::lm
