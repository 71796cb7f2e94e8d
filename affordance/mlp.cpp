#include "affordance/mlp.hpp"

#include "affordance/seeded_random.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace saycan::affordance {

void MlpGradients::set_zero() {
  for (auto& l : layers) {
    l.weight.setZero();
    l.bias.setZero();
  }
}

std::vector<ParameterBlock> MlpGradients::blocks() {
  std::vector<ParameterBlock> out;
  for (auto& l : layers) {
    out.push_back({l.weight.data(), static_cast<std::size_t>(l.weight.size()), true});
    out.push_back({l.bias.data(), static_cast<std::size_t>(l.bias.size()), false});
  }
  return out;
}

Mlp::Mlp(std::vector<int> sizes, std::uint64_t seed) : sizes_(std::move(sizes)) {
  if (sizes_.size() < 2) throw std::invalid_argument("an MLP needs at least an input and an output size");
  for (int s : sizes_)
    if (s < 1) throw std::invalid_argument("MLP layer size " + std::to_string(s) + " is not positive");
  SeededRandom rng(seed);
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    const int in = sizes_[l], out = sizes_[l + 1];
    DenseLayer layer{Eigen::MatrixXf(out, in), Eigen::VectorXf::Zero(out)};
    const double std_dev = std::sqrt(2.0 / in);
    for (Eigen::Index i = 0; i < layer.weight.size(); ++i)
      layer.weight.data()[i] = static_cast<float>(std_dev * rng.normal());
    layers_.push_back(std::move(layer));
  }
}

Mlp::Mlp(std::vector<DenseLayer> layers) : layers_(std::move(layers)) {
  if (layers_.empty()) throw std::invalid_argument("an MLP needs at least one layer");
  sizes_.push_back(static_cast<int>(layers_.front().weight.cols()));
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const auto& layer = layers_[l];
    if (layer.weight.cols() != sizes_.back() || layer.bias.size() != layer.weight.rows() || layer.weight.rows() < 1)
      throw std::invalid_argument("MLP layer " + std::to_string(l) + " does not chain: weight " +
                                  std::to_string(layer.weight.rows()) + "×" + std::to_string(layer.weight.cols()) +
                                  ", bias " + std::to_string(layer.bias.size()) + ", input " +
                                  std::to_string(sizes_.back()));
    sizes_.push_back(static_cast<int>(layer.weight.rows()));
  }
}

int Mlp::widest_layer() const { return sizes_.empty() ? 0 : *std::max_element(sizes_.begin() + 1, sizes_.end()); }

std::size_t Mlp::parameter_count() const {
  std::size_t n = 0;
  for (const auto& l : layers_) n += static_cast<std::size_t>(l.weight.size() + l.bias.size());
  return n;
}

const Eigen::MatrixXf& Mlp::forward(const Eigen::MatrixXf& x, MlpActivations& acts) const {
  if (x.cols() != input_size())
    throw std::invalid_argument("MLP input has " + std::to_string(x.cols()) + " features, expected " +
                                std::to_string(input_size()));
  acts.values.resize(layers_.size() + 1);
  acts.values[0] = x;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const auto& layer = layers_[l];
    auto& y = acts.values[l + 1];
    // (batch × in) · (in × out) + 1 · biasᵀ  →  batch × out
    y.noalias() = acts.values[l] * layer.weight.transpose();
    y.rowwise() += layer.bias.transpose();
    if (l + 1 < layers_.size()) y = y.cwiseMax(0.0f);
  }
  return acts.values.back();
}

Eigen::MatrixXf Mlp::forward(const Eigen::MatrixXf& x) const {
  MlpActivations acts;
  return forward(x, acts);
}

void Mlp::forward_one(const float* x, float* out, float* scratch) const {
  const int wide = widest_layer();
  const float* in = x;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const auto& layer = layers_[l];
    const bool last = l + 1 == layers_.size();
    float* dst = last ? out : scratch + (l % 2) * wide;  // never the buffer `in` points at
    Eigen::Map<Eigen::VectorXf> y(dst, layer.weight.rows());
    // (out × in) · (in)  →  out
    y.noalias() = layer.weight * Eigen::Map<const Eigen::VectorXf>(in, layer.weight.cols());
    y += layer.bias;
    if (!last) y = y.cwiseMax(0.0f);
    in = dst;
  }
}

void Mlp::backward(const MlpActivations& acts, const Eigen::MatrixXf& d_output, MlpGradients& grads,
                   Eigen::MatrixXf* d_input) const {
  if (acts.values.size() != layers_.size() + 1) throw std::invalid_argument("backward without a matching forward");
  if (d_output.rows() != acts.values.back().rows() || d_output.cols() != output_size())
    throw std::invalid_argument("dL/dOutput is " + std::to_string(d_output.rows()) + "×" +
                                std::to_string(d_output.cols()) + ", the output was " +
                                std::to_string(acts.values.back().rows()) + "×" + std::to_string(output_size()));
  grads.layers.resize(layers_.size());
  Eigen::MatrixXf delta = d_output;  // dL/d(pre-activation of layer l), batch × out_l
  for (std::size_t l = layers_.size(); l-- > 0;) {
    const auto& layer = layers_[l];
    const Eigen::MatrixXf& input = acts.values[l];                 // batch × in_l
    grads.layers[l].weight.noalias() = delta.transpose() * input;  // out × in
    grads.layers[l].bias = delta.colwise().sum().transpose();
    if (l == 0 && d_input == nullptr) break;
    Eigen::MatrixXf d_in = delta * layer.weight;  // batch × in_l
    if (l == 0) {
      *d_input = std::move(d_in);
      break;
    }
    // Through the ReLU of the layer below: zero where it was inactive.
    delta = (input.array() > 0.0f).select(d_in.array(), 0.0f).matrix();
  }
}

MlpGradients Mlp::zero_gradients() const {
  MlpGradients g;
  for (const auto& l : layers_)
    g.layers.push_back({Eigen::MatrixXf::Zero(l.weight.rows(), l.weight.cols()), Eigen::VectorXf::Zero(l.bias.size())});
  return g;
}

std::vector<ParameterBlock> Mlp::parameters() {
  std::vector<ParameterBlock> out;
  for (auto& l : layers_) {
    out.push_back({l.weight.data(), static_cast<std::size_t>(l.weight.size()), true});
    out.push_back({l.bias.data(), static_cast<std::size_t>(l.bias.size()), false});
  }
  return out;
}

}  // namespace saycan::affordance
