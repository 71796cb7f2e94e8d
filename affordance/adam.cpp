#include "affordance/adam.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace saycan::affordance {

Adam::Adam(std::vector<ParameterBlock> parameters, AdamOptions options)
    : parameters_(std::move(parameters)), options_(options) {
  for (const auto& p : parameters_) {
    m_.emplace_back(p.size, 0.0f);
    v_.emplace_back(p.size, 0.0f);
  }
}

void Adam::step(const std::vector<ParameterBlock>& gradients) {
  if (gradients.size() != parameters_.size())
    throw std::invalid_argument("Adam: " + std::to_string(gradients.size()) + " gradient blocks for " +
                                std::to_string(parameters_.size()) + " parameter blocks");
  for (std::size_t b = 0; b < parameters_.size(); ++b)
    if (gradients[b].size != parameters_[b].size)
      throw std::invalid_argument("Adam: gradient block " + std::to_string(b) + " has " +
                                  std::to_string(gradients[b].size) + " values, its parameters " +
                                  std::to_string(parameters_[b].size));
  ++t_;
  const auto& o = options_;
  // Bias correction folded into the step size, as in the paper's Algorithm 1 (last lines).
  const double c1 = 1.0 - std::pow(static_cast<double>(o.beta1), static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(static_cast<double>(o.beta2), static_cast<double>(t_));
  const float step = static_cast<float>(o.learning_rate * std::sqrt(c2) / c1);
  const float eps = static_cast<float>(o.epsilon * std::sqrt(c2));
  const float decay = o.learning_rate * o.weight_decay;
  for (std::size_t b = 0; b < parameters_.size(); ++b) {
    float* w = parameters_[b].data;
    const float* g = gradients[b].data;
    float* m = m_[b].data();
    float* v = v_[b].data();
    const bool decays = parameters_[b].decays && decay != 0.0f;
    for (std::size_t i = 0; i < parameters_[b].size; ++i) {
      m[i] = o.beta1 * m[i] + (1.0f - o.beta1) * g[i];
      v[i] = o.beta2 * v[i] + (1.0f - o.beta2) * g[i] * g[i];
      if (decays) w[i] -= decay * w[i];
      w[i] -= step * m[i] / (std::sqrt(v[i]) + eps);
    }
  }
}

}  // namespace saycan::affordance
