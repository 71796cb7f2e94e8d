#include "lm/text_scorer.hpp"

#include <algorithm>
#include <string>

#include "lm/lm_error.hpp"

namespace saycan::lm {

TextScorer::TextScorer(const LanguageModel& model, std::span<const std::string> candidates, SessionOptions options)
    : model_(model), session_(model, options) {
  candidates_.reserve(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    candidates_.push_back(model.tokenizer().encode_continuation(candidates[i]));
    if (candidates_.back().empty())
      throw LmError("candidate " + std::to_string(i) + " ('" + candidates[i] + "') encodes to no tokens");
    longest_candidate_ = std::max(longest_candidate_, candidates_.back().size());
  }
}

std::vector<Token> TextScorer::encode(std::string_view prompt, bool control_tokens) const {
  return model_.tokenizer().encode(prompt, /*add_bos=*/true, control_tokens);
}

bool TextScorer::fits(std::span<const Token> prompt) const {
  return prompt.size() + longest_candidate_ <= session_.n_ctx();
}

std::vector<CandidateScore> TextScorer::score(std::span<const Token> prompt) {
  session_.set_prompt(prompt);
  return session_.score(candidates_);
}

std::vector<double> TextScorer::score_among(std::span<const Token> prompt) {
  session_.set_prompt(prompt);
  return session_.score_among(candidates_);
}

}  // namespace saycan::lm
