#include "planner/relevance.hpp"
#include "planner_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

namespace saycan::planner {
namespace {

TEST(Relevance, SoftmaxIsADistributionOrderedLikeItsInputs) {
  const std::vector<double> logp = {-3.0, -1.0, -2.0, -10.0};
  const auto p = softmax(logp);
  ASSERT_EQ(p.size(), logp.size());
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-12);
  EXPECT_GT(p[1], p[2]);
  EXPECT_GT(p[2], p[0]);
  EXPECT_GT(p[0], p[3]);
  EXPECT_NEAR(p[1] / p[2], std::exp(1.0), 1e-9);
}

TEST(Relevance, SoftmaxDependsOnlyOnDifferences) {
  // Summed log-probs of long texts are far below zero; the shift keeps exp() from underflowing.
  const auto near = softmax(std::vector<double>{-1.0, -2.0, -3.0});
  const auto far = softmax(std::vector<double>{-1001.0, -1002.0, -1003.0});
  for (std::size_t i = 0; i < near.size(); ++i) EXPECT_NEAR(near[i], far[i], 1e-12);
}

TEST(Relevance, ImpossibleCandidatesGetZeroAndBadInputsAreRefused) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto p = softmax(std::vector<double>{-inf, -5.0, -inf});
  EXPECT_EQ(p[0], 0.0);
  EXPECT_DOUBLE_EQ(p[1], 1.0);
  EXPECT_THROW(softmax(std::vector<double>{-1.0, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(softmax(std::vector<double>{-1.0, inf}), std::invalid_argument);
  EXPECT_THROW(softmax(std::vector<double>{-inf, -inf}), std::invalid_argument);
  EXPECT_THROW(softmax(std::vector<double>{}), std::invalid_argument);
}

std::vector<std::string> some_texts() {
  return {"done", "find an apple", "pick up the apple", "go to the user", "put down the apple"};
}

Dialogue two_steps() { return {"", "bring me an apple", {{"find an apple", false}, {"pick up the apple", true}}}; }

TEST(Relevance, AnEnsembleGivesTheMeanOfItsModelsDistributions) {
  std::vector<lm::LanguageModel> models;
  models.push_back(test::make_random_language_model(4096, 7));
  models.push_back(test::make_random_language_model(2048, 8));
  const auto texts = some_texts();
  // By the mean per token: the random models' summed log-probs put all on the shortest text.
  const auto first = RelevanceScorer({&models[0], 1}, texts, SkillLikelihood::text_mean).score(two_steps());
  const auto second = RelevanceScorer({&models[1], 1}, texts, SkillLikelihood::text_mean).score(two_steps());
  RelevanceScorer both(models, texts, SkillLikelihood::text_mean);
  const auto mean = both.score(two_steps());
  ASSERT_TRUE(first && second && mean);
  double largest_gap = 0.0;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    EXPECT_NEAR((*mean)[i], ((*first)[i] + (*second)[i]) / 2.0, 1e-12) << texts[i];
    largest_gap = std::max(largest_gap, std::abs((*first)[i] - (*second)[i]));
  }
  EXPECT_GT(largest_gap, 1e-3) << "two seeds should disagree, or the mean proves nothing";
  EXPECT_NEAR(std::accumulate(mean->begin(), mean->end(), 0.0), 1.0, 1e-12);
  EXPECT_EQ(both.context_tokens(), 2048u);
}

TEST(Relevance, AnEnsembleMemberWithTooSmallAContextEndsTheDialogue) {
  std::vector<lm::LanguageModel> models;
  models.push_back(test::make_random_language_model(4096, 7));
  models.push_back(test::make_random_language_model(40, 8));  // byte tokens: the dialogue alone is longer
  const auto texts = some_texts();
  EXPECT_TRUE(RelevanceScorer({&models[0], 1}, texts, SkillLikelihood::text).score(two_steps()));
  EXPECT_FALSE(RelevanceScorer(models, texts, SkillLikelihood::text).score(two_steps()));
  EXPECT_THROW(RelevanceScorer(std::span<const lm::LanguageModel>{}, texts, SkillLikelihood::text),
               std::invalid_argument);
}

}  // namespace
}  // namespace saycan::planner
