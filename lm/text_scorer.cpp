#include "lm/text_scorer.hpp"

namespace saycan::lm {

TextScorer::TextScorer(const LanguageModel& model, SessionOptions options) : model_(model), session_(model, options) {}

std::vector<CandidateScore> TextScorer::score(std::string_view prompt, std::span<const std::string> candidates) {
  const Tokenizer& tokenizer = model_.tokenizer();
  session_.set_prompt(tokenizer.encode(prompt, /*add_bos=*/true));
  std::vector<std::vector<Token>> tokens;
  tokens.reserve(candidates.size());
  for (const std::string& candidate : candidates) tokens.push_back(tokenizer.encode_continuation(candidate));
  return session_.score(tokens);
}

}  // namespace saycan::lm
