#include "lm/output_rows.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "lm/eigen.hpp"
#include "lm/lm_error.hpp"

namespace saycan::lm {

OutputRows::OutputRows(std::vector<Token> tokens, std::vector<float> rows, std::size_t n_embd,
                       std::size_t context_width, std::vector<Token> shifted, std::vector<float> shifts)
    : tokens_(std::move(tokens)),
      shifted_(std::move(shifted)),
      rows_(std::move(rows)),
      shifts_(std::move(shifts)),
      n_embd_(n_embd),
      context_width_(context_width) {
  if (rows_.size() != tokens_.size() * width()) {
    throw LmError("output rows: " + std::to_string(rows_.size()) + " floats for " + std::to_string(tokens_.size()) +
                  " tokens of " + std::to_string(width()));
  }
  if (shifts_.size() != shifted_.size() * context_width_) {
    throw LmError("output rows: " + std::to_string(shifts_.size()) + " floats for " + std::to_string(shifted_.size()) +
                  " shifts of " + std::to_string(context_width_));
  }
  std::vector<Token> sorted = tokens_;
  sorted.insert(sorted.end(), shifted_.begin(), shifted_.end());
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty() && sorted.front() < 0)
    throw LmError("output rows: negative token id " + std::to_string(sorted.front()));
  if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end()) {
    throw LmError("output rows: token " + std::to_string(*twice) + " is given twice");
  }
}

void OutputRows::apply(const float* features, std::size_t n, float* logits, std::size_t n_vocab) const {
  if (empty() || n == 0) return;
  const auto k = static_cast<Eigen::Index>(tokens_.size());
  const auto d = static_cast<Eigen::Index>(width());
  const ConstMatrixMap h(features, static_cast<Eigen::Index>(n), d, Eigen::OuterStride<>(d));
  const ConstMatrixMap w(rows_.data(), k, d, Eigen::OuterStride<>(d));
  const RowMatrix z = h * w.transpose();  // n × k
  for (std::size_t r = 0; r < n; ++r) {
    for (Eigen::Index j = 0; j < k; ++j) {
      const auto token = static_cast<std::size_t>(tokens_[static_cast<std::size_t>(j)]);
      logits[r * n_vocab + token] = z(static_cast<Eigen::Index>(r), j);
    }
  }
  if (shifted_.empty()) return;
  const auto ks = static_cast<Eigen::Index>(shifted_.size()), dc = static_cast<Eigen::Index>(context_width_);
  const ConstMatrixMap context(features + n_embd_, static_cast<Eigen::Index>(n), dc, Eigen::OuterStride<>(d));
  const ConstMatrixMap u(shifts_.data(), ks, dc, Eigen::OuterStride<>(dc));
  const RowMatrix shift = context * u.transpose();  // n × ks
  for (std::size_t r = 0; r < n; ++r) {
    for (Eigen::Index j = 0; j < ks; ++j) {
      logits[r * n_vocab + static_cast<std::size_t>(shifted_[static_cast<std::size_t>(j)])] +=
          shift(static_cast<Eigen::Index>(r), j);
    }
  }
}

}  // namespace saycan::lm
