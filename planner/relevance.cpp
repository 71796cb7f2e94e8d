#include "planner/relevance.hpp"

#include "planner/request_context.hpp"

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

RelevanceScorer::RelevanceScorer(std::span<const lm::LanguageModel> models, std::span<const std::string> skills,
                                 SkillLikelihood likelihood, PromptStyle prompt, lm::SessionOptions options)
    : likelihood_(likelihood) {
  if (models.empty()) throw std::invalid_argument("the relevance of skills needs at least one language model");
  std::vector<std::string> candidates;
  for (const auto& s : skills) candidates.push_back(candidate_text(s));
  members_.reserve(models.size());
  for (const auto& model : models) {
    members_.emplace_back(model, candidates, options);
    formats_.push_back(PromptFormat::for_model(model, prompt));
  }
  if (members_.size() > 1) member_threads_ = std::make_unique<lm::ThreadPool>(members_.size());
}

std::size_t RelevanceScorer::context_tokens() const {
  std::size_t out = members_.front().session().n_ctx();
  for (const auto& m : members_) out = std::min(out, m.session().n_ctx());
  return out;
}

void RelevanceScorer::check_request(std::string_view request) const {
  for (std::size_t m = 0; m < members_.size(); ++m) {
    if (formats_[m].control_tokens()) check_no_control_tokens(request, members_[m].model());
  }
}

std::optional<std::vector<double>> RelevanceScorer::score(lm::TextScorer& member, const PromptFormat& format,
                                                          const Dialogue& so_far) {
  // Words learned for plugged-in skills read the request (planner/phrasing_adaptation.hpp).
  if (member.model().transformer().output_rows().context_width() > 0)
    member.set_context(request_context(member.model(), so_far.instruction));
  const std::string request = format.request(so_far);
  std::vector<lm::Token> tokens = member.encode(format.header() + request, format.control_tokens());
  if (!member.fits(tokens)) {
    tokens = member.encode(request, format.control_tokens());
    if (!member.fits(tokens)) return std::nullopt;
  }
  if (likelihood_ == SkillLikelihood::among_skills) return softmax(member.score_among(tokens));
  const auto scores = member.score(tokens);
  std::vector<double> log_likelihoods;
  log_likelihoods.reserve(scores.size());
  for (const auto& s : scores)
    log_likelihoods.push_back(likelihood_ == SkillLikelihood::text ? s.sum_logprob : s.mean_logprob);
  return softmax(log_likelihoods);
}

std::optional<std::vector<double>> RelevanceScorer::score(const Dialogue& so_far) {
  if (members_.size() == 1) return score(members_.front(), formats_.front(), so_far);
  std::vector<std::optional<std::vector<double>>> p(members_.size());
  member_threads_->for_each(members_.size(),
                            [&](std::size_t m, std::size_t) { p[m] = score(members_[m], formats_[m], so_far); });
  std::vector<double> mean(members_.front().candidates(), 0.0);
  for (const auto& member : p) {
    if (!member) return std::nullopt;
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += (*member)[i] / static_cast<double>(members_.size());
  }
  return mean;
}

}  // namespace saycan::planner
