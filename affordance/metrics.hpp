// How good a probabilistic classifier is, the three ways the affordance evaluation reports:
// ranking (ROC AUC: does a success score above a failure), calibration (ECE: when the model
// says 0.7, do 70 % succeed) and both at once (Brier). The planner multiplies values by LM
// probabilities, so calibration matters as much as ranking.
//
// Labels are 0 or 1 (anything > 0.5 counts as 1). Sizes must match (std::invalid_argument).
#pragma once

#include <span>

namespace saycan::affordance {

// Probability that a random positive scores above a random negative, ties counting half:
// the Mann-Whitney statistic over average ranks. NaN when either class is absent.
double roc_auc(std::span<const float> scores, std::span<const float> labels);

// Σ_b (n_b / n) · |mean p in b − fraction positive in b| over `bins` equal-width bins of
// [0, 1], bin b = [b/bins, (b+1)/bins) (1 itself in the last). 0 for no samples; throws on NaN.
double expected_calibration_error(std::span<const float> probabilities, std::span<const float> labels, int bins = 10);

// Mean of (p − y)². 0 for no samples.
double brier_score(std::span<const float> probabilities, std::span<const float> labels);

}  // namespace saycan::affordance
