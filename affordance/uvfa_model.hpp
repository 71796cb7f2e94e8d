// The universal value function approximator of Schaul et al. (2015), two-stream form:
//
//   V(s, g) = σ(φ(s) · ψ(g) + b)
//
// φ: an MLP from state features to a k-vector, ψ: an MLP from goal features to a k-vector,
// b: a learned scalar. Goals enter only through their features, so a goal never seen in
// training still gets a value; and because the streams meet only in a dot product, the
// planner embeds each skill's goal once and, per state, runs φ once and a k-wide dot product
// per skill.
#pragma once

#include "affordance/mlp.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace saycan::affordance {

struct UvfaShape {
  int state_dim = 0;
  int goal_dim = 0;
  std::vector<int> state_hidden{128, 128};
  std::vector<int> goal_hidden{64, 64};
  int embedding = 32;  // k
};

class UvfaModel {
 public:
  UvfaModel() = default;
  UvfaModel(const UvfaShape& shape, std::uint64_t seed);
  // From trained streams (a loaded model); their outputs must have the same size.
  UvfaModel(Mlp state_stream, Mlp goal_stream, float bias);

  int state_dim() const { return phi_.input_size(); }
  int goal_dim() const { return psi_.input_size(); }
  int embedding_size() const { return phi_.output_size(); }

  Mlp& state_stream() { return phi_; }
  const Mlp& state_stream() const { return phi_; }
  Mlp& goal_stream() { return psi_; }
  const Mlp& goal_stream() const { return psi_; }
  float& bias() { return bias_; }
  float bias() const { return bias_; }

  // --- Inference, one sample at a time (the planner's path). Thread-safe: the scratch
  // is per thread, and after the first call per thread nothing is allocated but the result
  // (the overloads that take `out` reuse its storage and allocate nothing).
  Eigen::VectorXf embed_state(const float* s) const;  // s: state_dim() floats → φ(s), k
  Eigen::VectorXf embed_goal(const float* g) const;   // g: goal_dim() floats → ψ(g), k
  void embed_state(const float* s, Eigen::VectorXf& out) const;
  void embed_goal(const float* g, Eigen::VectorXf& out) const;

  float logit(const Eigen::VectorXf& phi, const Eigen::VectorXf& psi) const { return phi.dot(psi) + bias_; }
  float value(const Eigen::VectorXf& phi, const Eigen::VectorXf& psi) const;
  // Every goal at once: psi is n × k (one cached goal embedding per row), one matrix-vector
  // product, then the sigmoid; returns n values.
  Eigen::VectorXf values(const Eigen::VectorXf& phi, const Eigen::MatrixXf& psi) const;
  void values(const Eigen::VectorXf& phi, const Eigen::MatrixXf& psi, Eigen::VectorXf& out) const;

  // --- Batches (training, evaluation, caching every skill's goal at start-up).
  Eigen::MatrixXf embed_states(const Eigen::MatrixXf& states) const { return phi_.forward(states); }  // n × k
  Eigen::MatrixXf embed_goals(const Eigen::MatrixXf& goals) const { return psi_.forward(goals); }     // n × k
  // Row i pairs states.row(i) with goals.row(i).
  Eigen::VectorXf logits(const Eigen::MatrixXf& states, const Eigen::MatrixXf& goals) const;
  Eigen::VectorXf predict(const Eigen::MatrixXf& states, const Eigen::MatrixXf& goals) const;

  // φ's blocks, ψ's blocks, then b: the optimiser's and the model file's order.
  std::vector<ParameterBlock> parameters();
  std::size_t parameter_count() const { return phi_.parameter_count() + psi_.parameter_count() + 1; }

 private:
  Mlp phi_, psi_;
  float bias_ = 0.0f;
};

// σ without overflow for large |z|.
inline float sigmoid(float z) {
  if (z >= 0.0f) return 1.0f / (1.0f + std::exp(-z));
  const float e = std::exp(z);
  return e / (1.0f + e);
}

}  // namespace saycan::affordance
