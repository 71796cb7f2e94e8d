// Fitting output rows (planner/output_row_fit.hpp) on positions whose features say when the new
// token comes next: the fit finds it, keeps it away elsewhere, and refuses what it cannot use.
#include "planner/output_row_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace saycan::planner;

namespace {

constexpr std::size_t kVocab = 6, kWidth = 4;
constexpr saycan::lm::Token kNew = 5;

// Positions whose first feature says whether the new token follows (then it does), with the
// model's logits favouring token 0 everywhere, the new token's lowest of all.
RowFitPositions positions(std::size_t n, std::uint64_t seed) {
  RowFitPositions p({kNew}, kWidth);
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const bool wanted = i % 2 == 0;
    const float features[kWidth] = {wanted ? 1.0f : -1.0f, noise(rng), noise(rng), 1.0f};
    const float logits[kVocab] = {3.0f, 1.0f, 0.5f, 0.0f, 0.0f, -20.0f};
    p.add(features, logits, kVocab, wanted ? kNew : 0);
  }
  return p;
}

// The new token's probability at a position of features `f` under rows `w`.
double new_token_p(const std::vector<float>& w, const float* f) {
  double z = 0.0;
  for (std::size_t i = 0; i < kWidth; ++i) z += static_cast<double>(w[i]) * f[i];
  const double others = std::exp(3.0) + std::exp(1.0) + std::exp(0.5) + 2.0;
  return std::exp(z) / (std::exp(z) + others);
}

TEST(OutputRowFit, LearnsWhereTheNewTokenComesAndWhereNot) {
  const auto p = positions(200, 1);
  EXPECT_EQ(p.fitted_targets(), 100u);
  const auto fit = fit_output_rows(p, std::vector<float>(kWidth, 0.0f));
  EXPECT_LT(fit.loss_after, 0.5 * fit.loss_before);
  const float wanted[kWidth] = {1.0f, 0.3f, -0.2f, 1.0f}, unwanted[kWidth] = {-1.0f, 0.3f, -0.2f, 1.0f};
  EXPECT_GT(new_token_p(fit.rows, wanted), 0.9);
  EXPECT_LT(new_token_p(fit.rows, unwanted), 0.1);
}

TEST(OutputRowFit, ShiftsAKnownTokenByTheContextWhereItShouldComeInstead) {
  // Token 1 comes next where the context's first value is 1, token 0 (the model's favourite)
  // where it is -1; the file's logits stay, only the context may move token 1.
  RowFitPositions p({kNew}, kWidth, {1}, 2);
  for (std::size_t i = 0; i < 200; ++i) {
    const float c = i % 2 == 0 ? 1.0f : -1.0f;
    const float features[kWidth] = {0.0f, 0.0f, c, 1.0f};
    const float logits[kVocab] = {3.0f, 1.0f, 0.5f, 0.0f, 0.0f, -20.0f};
    p.add(features, logits, kVocab, c > 0 ? 1 : 0);
  }
  const auto fit = fit_output_rows(p, std::vector<float>(kWidth, 0.0f));
  ASSERT_EQ(fit.shifts.size(), 2u);
  EXPECT_GT(fit.shifts[0], 1.0f);  // up by the first context value: 1 beats 0 there, not elsewhere
  EXPECT_LT(fit.loss_after, 0.5 * fit.loss_before);
  EXPECT_THROW(RowFitPositions({kNew}, kWidth, {kNew}, 2), std::invalid_argument);
  EXPECT_THROW(RowFitPositions({kNew}, kWidth, {1}, 0), std::invalid_argument);
}

TEST(OutputRowFit, KeptPositionsTeachTheModelsOwnDistribution) {
  // The model gives the new token the logit row · features; kept positions ask for that whole
  // distribution back, so rows fitted from zero end where the model's row puts the token.
  const float row[kWidth] = {2.0f, -1.0f, 0.5f, 1.0f};
  RowFitPositions p({kNew}, kWidth);
  std::mt19937_64 rng(3);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  const auto logits_at = [&](const float* f) {
    std::vector<float> logits = {3.0f, 1.0f, 0.5f, 0.0f, 0.0f, 0.0f};
    for (std::size_t i = 0; i < kWidth; ++i) logits[kNew] += row[i] * f[i];
    return logits;
  };
  for (std::size_t i = 0; i < 400; ++i) {
    const float features[kWidth] = {noise(rng), noise(rng), noise(rng), 1.0f};
    p.add_kept(features, logits_at(features).data(), kVocab);
  }
  EXPECT_EQ(p.fitted_targets(), 0u);
  RowFitOptions options;
  options.iterations = 2000;
  options.pull = 0.0f;
  const auto fit = fit_output_rows(p, std::vector<float>(kWidth, 0.0f), options);
  EXPECT_LT(fit.loss_after, fit.loss_before);
  for (const auto& f : {std::vector<float>{1.0f, 0.0f, 0.0f, 1.0f}, std::vector<float>{-1.0f, 1.0f, 0.5f, 1.0f}}) {
    const auto logits = logits_at(f.data());
    double z = 0.0;
    for (float l : logits) z += std::exp(static_cast<double>(l));
    EXPECT_NEAR(new_token_p(fit.rows, f.data()), std::exp(static_cast<double>(logits[kNew])) / z, 0.03);
  }
}

TEST(OutputRowFit, RefusesNoPositionsAndRowsOfAnotherSize) {
  EXPECT_THROW(fit_output_rows(RowFitPositions({kNew}, kWidth), std::vector<float>(kWidth)), std::invalid_argument);
  EXPECT_THROW(fit_output_rows(positions(4, 2), std::vector<float>(kWidth + 1)), std::invalid_argument);
}

}  // namespace
