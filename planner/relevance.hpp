// The LM's relevance of each skill: its log-likelihood as the continuation of the prompt,
// turned into a distribution over the candidate skills by a softmax. Summed log-probs are
// SayCan's choice (a long text pays for every token); the mean over tokens is the
// length-normalised variant.
#pragma once

#include "lm/language_model.hpp"
#include "lm/text_scorer.hpp"
#include "lm/thread_pool.hpp"
#include "planner/prompt.hpp"

#include <cstddef>
#include <memory>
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
// room for the longest candidate in a model's context goes without the header (a model
// trained with it was trained without it too). Given several models, an ensemble, p_LM is
// the mean of their distributions: each reads the prompt with its own tokenizer, and the
// mean tempers what one training run learnt by chance from what all of them learnt.
class RelevanceScorer {
 public:
  // The models must outlive the scorer; there must be at least one.
  RelevanceScorer(std::span<const lm::LanguageModel> models, std::span<const std::string> skills, bool length_normalised,
                  std::string header = few_shot_header(), lm::SessionOptions options = {});

  // One probability per skill, in the order given to the constructor, as the next step of
  // the dialogue so far; none when the dialogue does not fit a model's context even without the header.
  std::optional<std::vector<double>> score(const Dialogue& so_far);

  // The smallest context of the models.
  std::size_t context_tokens() const;

 private:
  // `prompt` is the dialogue with the header; without it when that does not fit the model.
  std::optional<std::vector<double>> score(lm::TextScorer& member, const std::string& prompt, const Dialogue& so_far);

  std::vector<lm::TextScorer> members_;  // one per model, over the candidates " " + skill
  // Members score side by side, a thread each: a small model's forward pass is a chain of
  // short matrix products whose threads wait for one another at the end of each, and another
  // member's work fills those waits (on two cores the shipped pair scores a step in 25.6 ms
  // against 27.5 one after the other).
  std::unique_ptr<lm::ThreadPool> member_threads_;
  bool length_normalised_;
  std::string header_;
};

}  // namespace saycan::planner
