#include "planner/output_row_fit.hpp"

#include "affordance/adam.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace saycan::planner {

namespace {
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstMatrixMap = Eigen::Map<const RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;

ConstMatrixMap view(const std::vector<float>& v, std::size_t rows, std::size_t cols) {
  const auto c = static_cast<Eigen::Index>(cols);
  return {v.data(), static_cast<Eigen::Index>(rows), c, Eigen::OuterStride<>(c)};
}
}  // namespace

RowFitPositions::RowFitPositions(std::vector<Token> fitted, std::size_t width, std::vector<Token> shifted,
                                 std::size_t context_width)
    : fitted_(std::move(fitted)), shifted_(std::move(shifted)), width_(width), context_width_(context_width) {
  if (context_width_ > width_) throw std::invalid_argument("RowFitPositions: a context wider than the features");
  if (context_width_ == 0 && !shifted_.empty())
    throw std::invalid_argument("RowFitPositions: shifted tokens without a context to shift them by");
  for (Token t : shifted_) {
    if (std::find(fitted_.begin(), fitted_.end(), t) != fitted_.end()) {
      throw std::invalid_argument("RowFitPositions: token " + std::to_string(t) + " is both new and shifted");
    }
  }
}

const std::vector<bool>& RowFitPositions::variable(std::size_t n_vocab) {
  if (variable_.size() != n_vocab) {
    variable_.assign(n_vocab, false);
    for (Token t : fitted_) variable_[static_cast<std::size_t>(t)] = true;
    for (Token t : shifted_) variable_[static_cast<std::size_t>(t)] = true;
  }
  return variable_;
}

void RowFitPositions::add_position(const float* features, const float* logits, std::size_t n_vocab, float weight) {
  const std::vector<bool>& variable = this->variable(n_vocab);
  float max = -INFINITY;
  for (std::size_t v = 0; v < n_vocab; ++v) {
    if (!variable[v]) max = std::max(max, logits[v]);
  }
  double sum = 0.0;
  for (std::size_t v = 0; v < n_vocab; ++v) {
    if (!variable[v]) sum += std::exp(static_cast<double>(logits[v] - max));
  }
  features_.insert(features_.end(), features, features + width_);
  other_log_norm_.push_back(static_cast<double>(max) + std::log(sum));
  for (Token t : shifted_) shifted_logits_.push_back(logits[static_cast<std::size_t>(t)]);
  weight_.push_back(weight);
  kept_of_.push_back(-1);
  const float* context = features + (width_ - context_width_);
  const bool same = !context_of_.empty() && std::equal(context, context + context_width_,
                                                       contexts_.end() - static_cast<std::ptrdiff_t>(context_width_));
  if (!same) contexts_.insert(contexts_.end(), context, context + context_width_);
  context_of_.push_back(contexts_.size() / std::max<std::size_t>(1, context_width_) - (context_width_ == 0 ? 0 : 1));
}

void RowFitPositions::add(const float* features, const float* logits, std::size_t n_vocab, Token next, float weight) {
  add_position(features, logits, n_vocab, weight);
  int target = -1;
  if (const auto at = std::find(fitted_.begin(), fitted_.end(), next); at != fitted_.end()) {
    target = static_cast<int>(at - fitted_.begin());
  } else if (const auto s = std::find(shifted_.begin(), shifted_.end(), next); s != shifted_.end()) {
    target = static_cast<int>(fitted_.size()) + static_cast<int>(s - shifted_.begin());
  }
  target_.push_back(target);
  target_logit_.push_back(target < 0 ? static_cast<double>(logits[static_cast<std::size_t>(next)]) : 0.0);
}

void RowFitPositions::add_kept(const float* features, const float* logits, std::size_t n_vocab, float weight) {
  add_position(features, logits, n_vocab, weight);
  const std::vector<bool>& is_variable = variable(n_vocab);
  const double others = other_log_norm_.back();
  std::vector<double> own;  // the fitted and shifted tokens' logits
  for (Token t : fitted_) own.push_back(logits[static_cast<std::size_t>(t)]);
  for (Token t : shifted_) own.push_back(logits[static_cast<std::size_t>(t)]);
  double norm = 1.0;  // Z / exp(others)
  for (double z : own) norm += std::exp(z - others);
  double others_weighed = 0.0;  // Σ over the others of target × logit
  for (std::size_t v = 0; v < n_vocab; ++v) {
    if (!is_variable[v]) others_weighed += std::exp(static_cast<double>(logits[v]) - others) / norm * logits[v];
  }
  kept_of_.back() = static_cast<int>(kept_.size() / std::max<std::size_t>(1, own.size()));
  for (double z : own) kept_.push_back(static_cast<float>(std::exp(z - others) / norm));
  target_.push_back(-1);
  target_logit_.push_back(others_weighed);
}

std::size_t RowFitPositions::fitted_targets() const {
  const int k = static_cast<int>(fitted_.size());
  return static_cast<std::size_t>(
      std::count_if(target_.begin(), target_.end(), [k](int t) { return t >= 0 && t < k; }));
}

// The loss and its gradient over the rows and shifts, for one set of positions.
struct RowFitter {
  const RowFitPositions& p;
  ConstMatrixMap features, shifted_logits, contexts;
  double total_weight;

  explicit RowFitter(const RowFitPositions& positions)
      : p(positions),
        features(view(positions.features_, positions.size(), positions.width_)),
        shifted_logits(view(positions.shifted_logits_, positions.size(), positions.shifted_.size())),
        contexts(view(positions.contexts_,
                      positions.contexts_.size() / std::max<std::size_t>(1, positions.context_width_),
                      positions.context_width_)),
        total_weight(std::accumulate(positions.weight_.begin(), positions.weight_.end(), 0.0)) {}

  // Mean weighted cross-entropy of rows `w` (k × width) and shifts `u` (ks × context); their
  // gradients into `grad_w` and `grad_u` when given.
  double loss(const RowMatrix& w, const RowMatrix& u, RowMatrix* grad_w, RowMatrix* grad_u) const {
    const Eigen::Index k = w.rows(), ks = u.rows();
    const Eigen::MatrixXf z = features * w.transpose();      // n × k
    const Eigen::MatrixXf shift = contexts * u.transpose();  // contexts × ks
    Eigen::MatrixXf g(z.rows(), k), gs = Eigen::MatrixXf::Zero(shift.rows(), ks);
    std::vector<double> all(static_cast<std::size_t>(k + ks));
    double loss = 0.0;
    for (Eigen::Index i = 0; i < z.rows(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const auto c = static_cast<Eigen::Index>(p.context_of_[ui]);
      double m = p.other_log_norm_[ui];
      for (Eigen::Index j = 0; j < k + ks; ++j) {
        all[static_cast<std::size_t>(j)] = j < k ? z(i, j) : shifted_logits(i, j - k) + shift(c, j - k);
        m = std::max(m, all[static_cast<std::size_t>(j)]);
      }
      double s = std::exp(p.other_log_norm_[ui] - m);
      for (double a : all) s += std::exp(a - m);
      const double log_norm = m + std::log(s);
      const int t = p.target_[ui];
      const double weight = p.weight_[ui] / total_weight;
      // The target's share of each fitted or shifted token: one token's, or a kept distribution.
      const float* kept =
          p.kept_of_[ui] < 0 ? nullptr : &p.kept_[static_cast<std::size_t>(p.kept_of_[ui]) * all.size()];
      double target = t >= 0 ? all[static_cast<std::size_t>(t)] : p.target_logit_[ui];
      for (std::size_t j = 0; kept && j < all.size(); ++j) target += kept[j] * all[j];
      loss += weight * (log_norm - target);
      for (Eigen::Index j = 0; j < k + ks; ++j) {
        const double wanted = kept ? kept[j] : (j == t ? 1.0 : 0.0);
        const auto d = static_cast<float>(weight * (std::exp(all[static_cast<std::size_t>(j)] - log_norm) - wanted));
        if (j < k) {
          g(i, j) = d;
        } else {
          gs(c, j - k) += d;
        }
      }
    }
    if (grad_w) *grad_w = g.transpose() * features;
    if (grad_u) *grad_u = gs.transpose() * contexts;
    return loss;
  }
};

RowFitResult fit_output_rows(const RowFitPositions& positions, const std::vector<float>& initial,
                             RowFitOptions options) {
  const auto k = static_cast<Eigen::Index>(positions.fitted().size());
  const auto d = static_cast<Eigen::Index>(positions.width());
  const auto ks = static_cast<Eigen::Index>(positions.shifted().size());
  const auto dc = static_cast<Eigen::Index>(positions.context_width());
  if (positions.size() == 0) throw std::invalid_argument("fit_output_rows: no positions to fit on");
  if (initial.size() != positions.fitted().size() * positions.width()) {
    throw std::invalid_argument("fit_output_rows: " + std::to_string(initial.size()) + " initial floats for " +
                                std::to_string(k) + " rows of " + std::to_string(d));
  }
  const RowFitter fitter(positions);
  const RowMatrix w0 = Eigen::Map<const RowMatrix>(initial.data(), k, d);
  RowMatrix w = w0, u = RowMatrix::Zero(ks, dc), grad_w(k, d), grad_u(ks, dc);
  RowFitResult result;
  result.loss_before = fitter.loss(w, u, nullptr, nullptr);
  affordance::AdamOptions adam_options;
  adam_options.learning_rate = options.learning_rate;
  affordance::Adam adam(
      {{w.data(), static_cast<std::size_t>(w.size()), false}, {u.data(), static_cast<std::size_t>(u.size()), false}},
      adam_options);
  for (int step = 1; step <= options.iterations; ++step) {
    fitter.loss(w, u, &grad_w, &grad_u);
    grad_w += 2.0f * options.pull * (w - w0);
    grad_u += 2.0f * options.pull * u;
    adam.step({{grad_w.data(), static_cast<std::size_t>(grad_w.size()), false},
               {grad_u.data(), static_cast<std::size_t>(grad_u.size()), false}});
    if (options.on_iteration) options.on_iteration(step);
  }
  result.loss_after = fitter.loss(w, u, nullptr, nullptr);
  result.rows.assign(w.data(), w.data() + w.size());
  result.shifts.assign(u.data(), u.data() + u.size());
  return result;
}

}  // namespace saycan::planner
