#include "planner/output_row_fit.hpp"

#include "affordance/adam.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <stdexcept>

namespace saycan::planner {

namespace {
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstMatrixMap = Eigen::Map<const RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;
}  // namespace

RowFitPositions::RowFitPositions(std::vector<Token> fitted, std::size_t width) : fitted_(std::move(fitted)), width_(width) {}

void RowFitPositions::add(const float* features, const float* logits, std::size_t n_vocab, Token next, float weight) {
  std::vector<bool> is_fitted(n_vocab, false);
  for (Token t : fitted_) {
    if (static_cast<std::size_t>(t) < n_vocab) is_fitted[static_cast<std::size_t>(t)] = true;
  }
  float max = -INFINITY;
  for (std::size_t v = 0; v < n_vocab; ++v) {
    if (!is_fitted[v]) max = std::max(max, logits[v]);
  }
  double sum = 0.0;
  for (std::size_t v = 0; v < n_vocab; ++v) {
    if (!is_fitted[v]) sum += std::exp(static_cast<double>(logits[v] - max));
  }
  features_.insert(features_.end(), features, features + width_);
  other_log_norm_.push_back(static_cast<double>(max) + std::log(sum));
  const auto at = std::find(fitted_.begin(), fitted_.end(), next);
  target_.push_back(at == fitted_.end() ? -1 : static_cast<int>(at - fitted_.begin()));
  target_logit_.push_back(at == fitted_.end() ? static_cast<double>(logits[static_cast<std::size_t>(next)]) : 0.0);
  weight_.push_back(weight);
}

std::size_t RowFitPositions::fitted_targets() const {
  return static_cast<std::size_t>(std::count_if(target_.begin(), target_.end(), [](int t) { return t >= 0; }));
}

// The loss and its gradient over the rows, for one set of positions.
struct RowFitter {
  const RowFitPositions& p;
  ConstMatrixMap features;
  double total_weight;

  explicit RowFitter(const RowFitPositions& positions)
      : p(positions),
        features(positions.features_.data(), static_cast<Eigen::Index>(positions.size()), static_cast<Eigen::Index>(positions.width_),
                 Eigen::OuterStride<>(static_cast<Eigen::Index>(positions.width_))),
        total_weight(std::accumulate(positions.weight_.begin(), positions.weight_.end(), 0.0)) {}

  // Mean weighted cross-entropy of rows `w` (k × width); its gradient into `grad` when given.
  double loss(const RowMatrix& w, RowMatrix* grad) const {
    const Eigen::MatrixXf z = features * w.transpose();  // n × k
    Eigen::MatrixXf g(z.rows(), z.cols());
    double loss = 0.0;
    for (Eigen::Index i = 0; i < z.rows(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const double m = std::max(p.other_log_norm_[ui], static_cast<double>(z.row(i).maxCoeff()));
      double s = std::exp(p.other_log_norm_[ui] - m);
      for (Eigen::Index j = 0; j < z.cols(); ++j) s += std::exp(static_cast<double>(z(i, j)) - m);
      const double log_norm = m + std::log(s);
      const int t = p.target_[ui];
      const double weight = p.weight_[ui] / total_weight;
      loss += weight * (log_norm - (t >= 0 ? static_cast<double>(z(i, t)) : p.target_logit_[ui]));
      for (Eigen::Index j = 0; j < z.cols(); ++j) {
        g(i, j) = static_cast<float>(weight * (std::exp(static_cast<double>(z(i, j)) - log_norm) - (j == t ? 1.0 : 0.0)));
      }
    }
    if (grad) *grad = g.transpose() * features;
    return loss;
  }
};

RowFitResult fit_output_rows(const RowFitPositions& positions, const std::vector<float>& initial, RowFitOptions options) {
  const auto k = static_cast<Eigen::Index>(positions.fitted().size());
  const auto d = static_cast<Eigen::Index>(positions.width());
  if (positions.size() == 0) throw std::invalid_argument("fit_output_rows: no positions to fit on");
  if (initial.size() != positions.fitted().size() * positions.width()) {
    throw std::invalid_argument("fit_output_rows: " + std::to_string(initial.size()) + " initial floats for " + std::to_string(k) + " rows of " +
                  std::to_string(d));
  }
  const RowFitter fitter(positions);
  const RowMatrix w0 = Eigen::Map<const RowMatrix>(initial.data(), k, d);
  RowMatrix w = w0, grad(k, d);
  RowFitResult result;
  result.loss_before = fitter.loss(w0, nullptr);
  affordance::AdamOptions adam_options;
  adam_options.learning_rate = options.learning_rate;
  affordance::Adam adam({{w.data(), static_cast<std::size_t>(w.size()), false}}, adam_options);
  for (int step = 1; step <= options.iterations; ++step) {
    fitter.loss(w, &grad);
    grad += 2.0f * options.pull * (w - w0);
    adam.step({{grad.data(), static_cast<std::size_t>(grad.size()), false}});
  }
  result.loss_after = fitter.loss(w, nullptr);
  result.rows.assign(w.data(), w.data() + w.size());
  return result;
}

}  // namespace saycan::planner
