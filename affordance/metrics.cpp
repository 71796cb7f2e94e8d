#include "affordance/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace saycan::affordance {

namespace {

void check_sizes(const char* metric, std::size_t a, std::size_t b) {
  if (a != b)
    throw std::invalid_argument(std::string(metric) + ": " + std::to_string(a) + " predictions for " +
                                std::to_string(b) + " labels");
}

bool positive(float label) { return label > 0.5f; }

// A NaN would break the sort's ordering or the binning, and mean the model is broken anyway.
void check_finite(const char* metric, std::span<const float> values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw std::invalid_argument(std::string(metric) + ": prediction " + std::to_string(i) + " is not finite");
}

}  // namespace

double roc_auc(std::span<const float> scores, std::span<const float> labels) {
  check_sizes("roc_auc", scores.size(), labels.size());
  check_finite("roc_auc", scores);
  const std::size_t n = scores.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
  double positive_rank_sum = 0.0;
  std::size_t positives = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && scores[order[j]] == scores[order[i]]) ++j;
    const double average_rank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
    for (std::size_t t = i; t < j; ++t)
      if (positive(labels[order[t]])) {
        positive_rank_sum += average_rank;
        ++positives;
      }
    i = j;
  }
  const std::size_t negatives = n - positives;
  if (positives == 0 || negatives == 0) return std::numeric_limits<double>::quiet_NaN();
  const double p = static_cast<double>(positives);
  return (positive_rank_sum - p * (p + 1.0) / 2.0) / (p * static_cast<double>(negatives));
}

double expected_calibration_error(std::span<const float> probabilities, std::span<const float> labels, int bins) {
  check_sizes("expected_calibration_error", probabilities.size(), labels.size());
  check_finite("expected_calibration_error", probabilities);
  if (bins < 1) throw std::invalid_argument("expected_calibration_error: " + std::to_string(bins) + " bins");
  if (probabilities.empty()) return 0.0;
  std::vector<double> sum_p(static_cast<std::size_t>(bins), 0.0), sum_y(static_cast<std::size_t>(bins), 0.0);
  std::vector<std::size_t> count(static_cast<std::size_t>(bins), 0);
  for (std::size_t i = 0; i < probabilities.size(); ++i) {
    const double p = std::clamp(static_cast<double>(probabilities[i]), 0.0, 1.0);
    const auto b = static_cast<std::size_t>(std::min(static_cast<int>(p * bins), bins - 1));
    sum_p[b] += p;
    sum_y[b] += positive(labels[i]) ? 1.0 : 0.0;
    ++count[b];
  }
  double ece = 0.0;
  for (std::size_t b = 0; b < count.size(); ++b)
    if (count[b] > 0) ece += std::abs(sum_p[b] - sum_y[b]);  // = n_b · |mean p − mean y|
  return ece / static_cast<double>(probabilities.size());
}

double brier_score(std::span<const float> probabilities, std::span<const float> labels) {
  check_sizes("brier_score", probabilities.size(), labels.size());
  if (probabilities.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < probabilities.size(); ++i) {
    const double d = static_cast<double>(probabilities[i]) - (positive(labels[i]) ? 1.0 : 0.0);
    sum += d * d;
  }
  return sum / static_cast<double>(probabilities.size());
}

}  // namespace saycan::affordance
