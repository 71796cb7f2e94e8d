#pragma once
// The text-level scoring call the planner makes: candidate continuations of a prompt, as
// texts. The prompt's tokens stay cached between calls, so a prompt that grows by a line per
// step costs only the new line.
//
//   saycan::lm::TextScorer scorer(model);
//   auto scores = scorer.score("Human: bring me a snack\nRobot: 1.", skill_texts_with_leading_space);
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lm/language_model.hpp"
#include "lm/session.hpp"

namespace saycan::lm {

class TextScorer {
 public:
  // The model must outlive the scorer.
  explicit TextScorer(const LanguageModel& model, SessionOptions options = {});

  // The prompt is encoded with BOS where the vocabulary asks for it, each candidate with
  // encode_continuation (as it tokenizes right after the prompt). Results in the order of
  // `candidates`. Throws LmError as Session::score does (an empty candidate, a prompt that
  // encodes to no tokens, the context exceeded).
  std::vector<CandidateScore> score(std::string_view prompt, std::span<const std::string> candidates);

  const Session& session() const { return session_; }

 private:
  const LanguageModel& model_;
  Session session_;
};

}  // namespace saycan::lm
