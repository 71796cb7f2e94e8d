// The two-stream model's inference paths agree with each other and with the formula, and
// scoring every skill at one state is fast enough for the planner.
#include "affordance/uvfa_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace saycan::affordance;

UvfaModel small_model() {
  UvfaModel m(UvfaShape{.state_dim = 10, .goal_dim = 6, .state_hidden = {16, 16}, .goal_hidden = {8}, .embedding = 5},
              3);
  m.bias() = -0.3f;
  return m;
}

TEST(UvfaModel, ValueIsTheSigmoidOfTheEmbeddingsDotProductPlusBias) {
  const UvfaModel m = small_model();
  EXPECT_EQ(m.state_dim(), 10);
  EXPECT_EQ(m.goal_dim(), 6);
  EXPECT_EQ(m.embedding_size(), 5);
  const Eigen::VectorXf s = Eigen::VectorXf::Random(10), g = Eigen::VectorXf::Random(6);
  const Eigen::VectorXf phi = m.embed_state(s.data()), psi = m.embed_goal(g.data());
  ASSERT_EQ(phi.size(), 5);
  ASSERT_EQ(psi.size(), 5);
  const float expected = 1.0f / (1.0f + std::exp(-(phi.dot(psi) - 0.3f)));
  EXPECT_NEAR(m.value(phi, psi), expected, 1e-6f);
  // The batch path gives the same.
  const Eigen::VectorXf batch = m.predict(s.transpose(), g.transpose());
  EXPECT_NEAR(batch(0), expected, 1e-5f);
}

TEST(UvfaModel, AllGoalsAtOnceEqualsOneAtATime) {
  const UvfaModel m = small_model();
  const Eigen::MatrixXf goals = Eigen::MatrixXf::Random(7, 6);
  const Eigen::MatrixXf psi = m.embed_goals(goals);  // 7 × 5
  const Eigen::VectorXf s = Eigen::VectorXf::Random(10);
  const Eigen::VectorXf phi = m.embed_state(s.data());
  const Eigen::VectorXf all = m.values(phi, psi);
  ASSERT_EQ(all.size(), 7);
  for (Eigen::Index i = 0; i < 7; ++i) {
    const Eigen::VectorXf g = goals.row(i).transpose();
    EXPECT_NEAR(all(i), m.value(phi, m.embed_goal(g.data())), 1e-5f) << "goal " << i;
  }
}

TEST(UvfaModel, SigmoidIsStableAtExtremes) {
  EXPECT_EQ(sigmoid(1000.0f), 1.0f);
  EXPECT_EQ(sigmoid(-1000.0f), 0.0f);
  EXPECT_FLOAT_EQ(sigmoid(0.0f), 0.5f);
  EXPECT_GT(sigmoid(-80.0f), 0.0f);
}

TEST(UvfaModel, StreamsStartDifferentEvenWithEqualShapes) {
  const UvfaModel m(UvfaShape{.state_dim = 4, .goal_dim = 4, .state_hidden = {8}, .goal_hidden = {8}, .embedding = 3},
                    1);
  EXPECT_NE(m.state_stream().layers()[0].weight, m.goal_stream().layers()[0].weight);
}

// The planner's step: φ once, then all 53 skills' values from cached ψ. The default shapes, and
// a state as wide as the kitchen's features.
TEST(UvfaModel, ScoresFiftyThreeSkillsAtOneStateUnderFiftyMicroseconds) {
  constexpr int kSkills = 53;
  const UvfaModel m(UvfaShape{.state_dim = 256, .goal_dim = 48}, 11);
  const Eigen::MatrixXf psi = m.embed_goals(Eigen::MatrixXf::Random(kSkills, 48));
  const Eigen::MatrixXf states = Eigen::MatrixXf::Random(256, 64);  // a column per state
  Eigen::VectorXf phi, values;
  std::vector<double> us;
  float sink = 0;
  for (int rep = 0; rep < 2000; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    m.embed_state(states.col(rep % 64).data(), phi);
    m.values(phi, psi, values);
    const auto t1 = std::chrono::steady_clock::now();
    sink += values(rep % kSkills);
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  EXPECT_TRUE(std::isfinite(sink));
  std::nth_element(us.begin(), us.begin() + static_cast<std::ptrdiff_t>(us.size() / 2), us.end());
  const double median = us[us.size() / 2];
  RecordProperty("median_us", std::to_string(median));
  std::printf("[ timing   ] %d skills at one state: median %.2f us\n", kSkills, median);
#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG)
  GTEST_SKIP() << "timing not asserted in sanitizer or debug builds (median " << median << " us)";
#else
  EXPECT_LT(median, 50.0);
#endif
}

}  // namespace
