// The metrics on cases small enough to work out by hand (the arithmetic is in the comments).
#include "affordance/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace saycan::affordance;
using V = std::vector<float>;

TEST(RocAuc, HandComputed) {
  // Positives 0.35, 0.8; negatives 0.1, 0.4. Pairs won: 0.35>0.1, 0.8>0.1, 0.8>0.4; lost
  // 0.35<0.4. 3 of 4.
  EXPECT_DOUBLE_EQ(roc_auc(V{0.1f, 0.4f, 0.35f, 0.8f}, V{0, 0, 1, 1}), 0.75);
  EXPECT_DOUBLE_EQ(roc_auc(V{0.1f, 0.2f, 0.7f, 0.9f}, V{0, 0, 1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(roc_auc(V{0.9f, 0.7f, 0.2f, 0.1f}, V{0, 0, 1, 1}), 0.0);
}

TEST(RocAuc, TiesCountHalf) {
  // Positives 0.5, 0.9; negatives 0.2, 0.5. 0.5 beats 0.2 (1), ties 0.5 (½); 0.9 beats both
  // (2). 3.5 of 4. By average ranks: 0.2 → 1, the two 0.5 → 2.5, 0.9 → 4; positives' rank
  // sum 6.5 − 2·3/2 = 3.5.
  EXPECT_DOUBLE_EQ(roc_auc(V{0.2f, 0.5f, 0.5f, 0.9f}, V{0, 0, 1, 1}), 0.875);
  EXPECT_DOUBLE_EQ(roc_auc(V{0.5f, 0.5f, 0.5f, 0.5f}, V{0, 1, 0, 1}), 0.5);
  // Three-way tie across classes: positives {0.3, 0.3}, negatives {0.3, 0.1}:
  // each positive: beats 0.1 (1) + ties 0.3 (½) = 1.5; 3 of 4.
  EXPECT_DOUBLE_EQ(roc_auc(V{0.3f, 0.3f, 0.3f, 0.1f}, V{1, 1, 0, 0}), 0.75);
}

TEST(RocAuc, UndefinedWithOneClassAndRejectsNaN) {
  EXPECT_TRUE(std::isnan(roc_auc(V{0.1f, 0.2f}, V{1, 1})));
  EXPECT_TRUE(std::isnan(roc_auc(V{}, V{})));
  EXPECT_THROW(roc_auc(V{0.1f, NAN}, V{0, 1}), std::invalid_argument);
  EXPECT_THROW(roc_auc(V{0.1f}, V{0, 1}), std::invalid_argument);
}

TEST(ExpectedCalibrationError, HandComputed) {
  // Bins: [0, .1): {0.05 → 0}: |0.05 − 0| · 1; [.1, .2): {0.15 → 0, 0.15 → 1}: |0.15 − 0.5| · 2
  // = 0.7; [.8, .9): {0.85 → 1}: 0.15; [.9, 1]: {0.95 → 1}: 0.05. (0.05 + 0.7 + 0.15 + 0.05) / 5.
  EXPECT_NEAR(expected_calibration_error(V{0.05f, 0.15f, 0.15f, 0.85f, 0.95f}, V{0, 0, 1, 1, 1}), 0.19, 1e-6);
  // Perfectly calibrated within each bin.
  EXPECT_NEAR(expected_calibration_error(V{0.25f, 0.25f, 0.25f, 0.25f}, V{1, 0, 0, 0}), 0.0, 1e-7);
  // 1.0 falls in the last bin with 0.92: mean p 0.96, mean y 0.5.
  EXPECT_NEAR(expected_calibration_error(V{1.0f, 0.92f}, V{0, 1}), 0.46, 1e-6);
  EXPECT_NEAR(expected_calibration_error(V{0.0f, 1.0f}, V{0, 1}), 0.0, 1e-7);
  EXPECT_EQ(expected_calibration_error(V{}, V{}), 0.0);
  // Five bins instead of ten: 0.15 and 0.35 now split as [0, .2) and [.2, .4).
  EXPECT_NEAR(expected_calibration_error(V{0.15f, 0.35f}, V{0, 1}, 5), (0.15 + 0.65) / 2, 1e-6);
  EXPECT_THROW(expected_calibration_error(V{NAN}, V{1}), std::invalid_argument);
}

TEST(BrierScore, HandComputed) {
  // (0.1 − 0)² + (0.9 − 1)² + (0.8 − 0)² = 0.01 + 0.01 + 0.64, over 3.
  EXPECT_NEAR(brier_score(V{0.1f, 0.9f, 0.8f}, V{0, 1, 0}), 0.22, 1e-6);
  EXPECT_EQ(brier_score(V{1.0f, 0.0f}, V{1, 0}), 0.0);
  EXPECT_NEAR(brier_score(V{0.5f}, V{1}), 0.25, 1e-7);
  EXPECT_THROW(brier_score(V{0.5f}, V{}), std::invalid_argument);
}

}  // namespace
