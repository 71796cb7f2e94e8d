#include "affordance/uvfa_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace saycan::affordance {

namespace {

std::vector<int> stream_sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> sizes{in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  return sizes;
}

// Per-thread scratch for the single-sample passes, grown once to the widest layer seen.
float* scratch(std::size_t floats) {
  thread_local std::vector<float> buffer;
  if (buffer.size() < floats) buffer.resize(floats);
  return buffer.data();
}

void embed_one(const Mlp& mlp, const float* x, Eigen::VectorXf& out) {
  out.resize(mlp.output_size());  // no allocation when already k long
  mlp.forward_one(x, out.data(), scratch(2 * static_cast<std::size_t>(mlp.widest_layer())));
}

}  // namespace

UvfaModel::UvfaModel(const UvfaShape& shape, std::uint64_t seed)
    // Distinct seeds per stream: with one seed, equal-shaped streams would start identical.
    : phi_(stream_sizes(shape.state_dim, shape.state_hidden, shape.embedding), seed),
      psi_(stream_sizes(shape.goal_dim, shape.goal_hidden, shape.embedding), seed ^ 0x5851F42D4C957F2Dull) {}

UvfaModel::UvfaModel(Mlp state_stream, Mlp goal_stream, float bias)
    : phi_(std::move(state_stream)), psi_(std::move(goal_stream)), bias_(bias) {
  if (phi_.output_size() != psi_.output_size())
    throw std::invalid_argument("UVFA streams disagree on the embedding size: state " +
                                std::to_string(phi_.output_size()) + ", goal " + std::to_string(psi_.output_size()));
}

Eigen::VectorXf UvfaModel::embed_state(const float* s) const {
  Eigen::VectorXf out;
  embed_one(phi_, s, out);
  return out;
}

Eigen::VectorXf UvfaModel::embed_goal(const float* g) const {
  Eigen::VectorXf out;
  embed_one(psi_, g, out);
  return out;
}

void UvfaModel::embed_state(const float* s, Eigen::VectorXf& out) const { embed_one(phi_, s, out); }
void UvfaModel::embed_goal(const float* g, Eigen::VectorXf& out) const { embed_one(psi_, g, out); }

float UvfaModel::value(const Eigen::VectorXf& phi, const Eigen::VectorXf& psi) const {
  return sigmoid(logit(phi, psi));
}

Eigen::VectorXf UvfaModel::values(const Eigen::VectorXf& phi, const Eigen::MatrixXf& psi) const {
  Eigen::VectorXf out;
  values(phi, psi, out);
  return out;
}

void UvfaModel::values(const Eigen::VectorXf& phi, const Eigen::MatrixXf& psi, Eigen::VectorXf& out) const {
  if (psi.cols() != phi.size())
    throw std::invalid_argument("goal embeddings have " + std::to_string(psi.cols()) + " columns, φ(s) has " +
                                std::to_string(phi.size()));
  out.resize(psi.rows());
  out.noalias() = psi * phi;  // (n × k) · (k) → n
  for (Eigen::Index i = 0; i < out.size(); ++i) out(i) = sigmoid(out(i) + bias_);
}

Eigen::VectorXf UvfaModel::logits(const Eigen::MatrixXf& states, const Eigen::MatrixXf& goals) const {
  if (states.rows() != goals.rows())
    throw std::invalid_argument("UVFA batch: " + std::to_string(states.rows()) + " states, " +
                                std::to_string(goals.rows()) + " goals");
  const Eigen::MatrixXf phi = phi_.forward(states);  // n × k
  const Eigen::MatrixXf psi = psi_.forward(goals);   // n × k
  Eigen::VectorXf z = (phi.array() * psi.array()).rowwise().sum().matrix();
  z.array() += bias_;
  return z;
}

Eigen::VectorXf UvfaModel::predict(const Eigen::MatrixXf& states, const Eigen::MatrixXf& goals) const {
  Eigen::VectorXf z = logits(states, goals);
  for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = sigmoid(z(i));
  return z;
}

std::vector<ParameterBlock> UvfaModel::parameters() {
  auto out = phi_.parameters();
  const auto g = psi_.parameters();
  out.insert(out.end(), g.begin(), g.end());
  out.push_back({&bias_, 1, false});
  return out;
}

}  // namespace saycan::affordance
