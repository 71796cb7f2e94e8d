// Adam's defining behaviour: a first step of the learning rate in the gradient's sign,
// convergence on a quadratic, and weight decay only where a block asks for it.
#include "affordance/adam.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace saycan::affordance;

TEST(Adam, FirstStepIsTheLearningRateInTheGradientsSign) {
  std::vector<float> w{1.0f, -2.0f, 3.0f};
  std::vector<float> g{0.5f, -100.0f, 1e-3f};
  Adam adam({{w.data(), w.size(), true}}, {.learning_rate = 0.1f});
  adam.step({{g.data(), g.size(), true}});
  // Bias-corrected m / √v = g / |g| on the first step, whatever the gradient's scale.
  EXPECT_NEAR(w[0], 0.9f, 1e-5f);
  EXPECT_NEAR(w[1], -1.9f, 1e-5f);
  EXPECT_NEAR(w[2], 2.9f, 1e-4f);
  EXPECT_EQ(adam.steps(), 1);
}

TEST(Adam, MinimisesAQuadratic) {
  std::vector<float> w{5.0f, -3.0f};
  std::vector<float> g(2);
  Adam adam({{w.data(), w.size(), true}}, {.learning_rate = 0.05f});
  for (int i = 0; i < 2000; ++i) {
    g[0] = 2 * (w[0] - 1.0f);   // (w0 − 1)²
    g[1] = 20 * (w[1] + 0.5f);  // 10 (w1 + 0.5)²
    adam.step({{g.data(), g.size(), true}});
  }
  EXPECT_NEAR(w[0], 1.0f, 1e-2f);
  EXPECT_NEAR(w[1], -0.5f, 1e-2f);
}

TEST(Adam, WeightDecayOnlyOnBlocksThatDecay) {
  std::vector<float> w{1.0f}, b{1.0f}, zero{0.0f};
  Adam adam({{w.data(), 1, true}, {b.data(), 1, false}}, {.learning_rate = 0.1f, .weight_decay = 0.5f});
  adam.step({{zero.data(), 1, true}, {zero.data(), 1, false}});
  EXPECT_NEAR(w[0], 1.0f - 0.1f * 0.5f, 1e-6f);  // decoupled: w −= lr · decay · w
  EXPECT_EQ(b[0], 1.0f);
}

TEST(Adam, RejectsMismatchedGradients) {
  std::vector<float> w(3), g(2);
  Adam adam({{w.data(), 3, true}});
  EXPECT_THROW(adam.step({{g.data(), 2, true}}), std::invalid_argument);
  EXPECT_THROW(adam.step({}), std::invalid_argument);
}

}  // namespace
