// The LM's relevance of each skill: its log-likelihood as the continuation of the prompt,
// turned into a distribution over the candidate skills by a softmax. Summed log-probs are
// SayCan's choice (a long text pays for every token); the mean over tokens is the
// length-normalised variant.
#pragma once

#include "lm/language_model.hpp"
#include "lm/text_scorer.hpp"
#include "planner/prompt.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace saycan::planner {

// exp(x_i - max) / Σ exp(x_j - max): sums to 1; -inf entries get 0. Throws
// std::invalid_argument when a value is NaN or +inf, or when every value is -inf.
std::vector<double> softmax(std::span<const double> log_likelihoods);

// p_LM over the candidate skills, the few-shot header's tokens evaluated once and the prompt
// extended step by step (the scorer's cache keeps the common prefix). A prompt that leaves no
// room for the longest candidate in the model's context goes without the header (a model
// trained with it was trained without it too).
class RelevanceScorer {
 public:
  RelevanceScorer(const lm::LanguageModel& model, std::span<const std::string> skills, bool length_normalised,
                  std::string header = few_shot_header(), lm::SessionOptions options = {});

  // One probability per skill, in the order given to the constructor, as the next step of
  // the dialogue so far; none when the dialogue does not fit the context even without the header.
  std::optional<std::vector<double>> score(const Dialogue& so_far);

  std::size_t context_tokens() const { return scorer_.session().n_ctx(); }

 private:
  bool fits(const std::string& prompt) const;

  const lm::LanguageModel& model_;
  lm::TextScorer scorer_;
  std::size_t longest_candidate_ = 0;  // tokens
  std::vector<std::string> candidates_;  // " " + skill
  bool length_normalised_;
  std::string header_;
};

}  // namespace saycan::planner
