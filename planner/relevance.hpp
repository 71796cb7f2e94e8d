// The LM's relevance of each skill: its log-likelihood as the continuation of the prompt,
// turned into a distribution over the candidate skills by a softmax. By default each token's
// probability is renormalised among the tokens that continue some skill there
// (Session::score_among): the model chooses among the skills' texts, and a text pays
// only where it parts from the others. SayCan's summed log-probs over the whole vocabulary
// make a long text pay for every token, and a skill plugged in after training pay for every
// word after its new verb, which the model never saw followed (planner/phrasing_adaptation.hpp);
// they and their mean per token remain as options.
#pragma once

#include "lm/language_model.hpp"
#include "lm/text_scorer.hpp"
#include "lm/thread_pool.hpp"
#include "planner/prompt.hpp"
#include "planner/prompt_format.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace saycan::planner {

enum class SkillLikelihood {
  among_skills,  // Σ log p renormalised among the skills' tokens (the default)
  text,          // Σ log p over the whole vocabulary: SayCan's
  text_mean,     // its mean per token: the length-normalised variant
};

// exp(x_i - max) / Σ exp(x_j - max): sums to 1; -inf entries get 0. Throws
// std::invalid_argument when a value is NaN or +inf, or when every value is -inf.
std::vector<double> softmax(std::span<const double> log_likelihoods);

// p_LM over the candidate skills, the few-shot header's tokens evaluated once and the prompt
// extended step by step (the scorer's cache keeps the common prefix). Each model reads the
// dialogue in its own format (prompt_format.hpp). A prompt that leaves no room for the longest
// candidate in a model's context goes without the header (a model trained with it was trained
// without it too). Given several models, an ensemble, p_LM is
// the mean of their distributions: each reads the prompt with its own tokenizer, and the
// mean tempers what one training run learnt by chance from what all of them learnt.
class RelevanceScorer {
 public:
  // The models must outlive the scorer; there must be at least one.
  RelevanceScorer(std::span<const lm::LanguageModel> models, std::span<const std::string> skills,
                  SkillLikelihood likelihood, PromptStyle prompt = PromptStyle::automatic,
                  lm::SessionOptions options = {});

  // One probability per skill, in the order given to the constructor, as the next step of
  // the dialogue so far; none when the dialogue does not fit a model's context even without the header.
  std::optional<std::vector<double>> score(const Dialogue& so_far);

  // The smallest context of the models.
  std::size_t context_tokens() const;
  // Each model's format, in the order of the models.
  const std::vector<PromptFormat>& formats() const { return formats_; }
  // Throws InstructionError for a request that a model would read as its chat's control tokens.
  void check_request(std::string_view request) const;

 private:
  // With the format's header; without it when that does not fit the model.
  std::optional<std::vector<double>> score(lm::TextScorer& member, const PromptFormat& format, const Dialogue& so_far);

  std::vector<lm::TextScorer> members_;  // one per model, over the candidates " " + skill
  // Members score side by side, a thread each: a small model's forward pass is a chain of
  // short matrix products whose threads wait for one another at the end of each, and another
  // member's work fills those waits (on two cores the shipped pair scores a step in 25.6 ms
  // against 27.5 one after the other).
  std::unique_ptr<lm::ThreadPool> member_threads_;
  std::vector<PromptFormat> formats_;  // one per model
  SkillLikelihood likelihood_;
};

}  // namespace saycan::planner
