#include "planner/relevance.hpp"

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

}  // namespace
}  // namespace saycan::planner
