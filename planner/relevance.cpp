#include "planner/relevance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace saycan::planner {

std::vector<double> softmax(std::span<const double> log_likelihoods) {
  double max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < log_likelihoods.size(); ++i) {
    const double x = log_likelihoods[i];
    if (std::isnan(x) || x == std::numeric_limits<double>::infinity()) {
      throw std::invalid_argument("log-likelihood of candidate " + std::to_string(i) + " is " + std::to_string(x));
    }
    max = std::max(max, x);
  }
  if (!std::isfinite(max)) throw std::invalid_argument("no candidate has a finite log-likelihood");
  std::vector<double> p(log_likelihoods.size());
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) total += p[i] = std::exp(log_likelihoods[i] - max);
  for (double& x : p) x /= total;
  return p;
}

}  // namespace saycan::planner

namespace saycan::planner {

RelevanceScorer::RelevanceScorer(const lm::LanguageModel& model, std::span<const std::string> skills, bool length_normalised,
                                 std::string header, lm::SessionOptions options)
    : model_(model), scorer_(model, options), length_normalised_(length_normalised), header_(std::move(header)) {
  for (const auto& s : skills) {
    candidates_.push_back(candidate_text(s));
    longest_candidate_ = std::max(longest_candidate_, model.tokenizer().encode_continuation(candidates_.back()).size());
  }
}

bool RelevanceScorer::fits(const std::string& prompt) const {
  return model_.tokenizer().encode(prompt, /*add_bos=*/true).size() + longest_candidate_ <= context_tokens();
}

std::optional<std::vector<double>> RelevanceScorer::score(const Dialogue& so_far) {
  std::string prompt = step_prompt(header_, so_far);
  if (!fits(prompt)) prompt = step_prompt("", so_far);
  if (!fits(prompt)) return std::nullopt;
  const auto scores = scorer_.score(prompt, candidates_);
  std::vector<double> log_likelihoods;
  log_likelihoods.reserve(scores.size());
  for (const auto& s : scores) log_likelihoods.push_back(length_normalised_ ? s.mean_logprob : s.sum_logprob);
  return softmax(log_likelihoods);
}

}  // namespace saycan::planner
