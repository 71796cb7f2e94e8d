// A small multilayer perceptron: ReLU hidden layers, a linear output. Batches are
// batch-major (X is batch × in), as the data files and the trainer hold samples in rows.
//
// Each layer keeps W as out × in (column-major), so one sample's forward pass is the
// column-major matrix-vector product W x that Eigen vectorises best: the single-state path
// of the planner is the one that has to be fast, batches only during training.
#pragma once

#include "affordance/parameter_block.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace saycan::affordance {

struct DenseLayer {
  Eigen::MatrixXf weight;  // out × in
  Eigen::VectorXf bias;    // out
};

// Per-layer gradients, shaped like the layers they belong to.
struct MlpGradients {
  std::vector<DenseLayer> layers;

  void set_zero();
  std::vector<ParameterBlock> blocks();  // same order as Mlp::parameters()
};

// What forward keeps for backward: the input and every layer's output after its
// nonlinearity (the last one is the linear output). ReLU's derivative is read off the
// post-activation (positive exactly where the pre-activation was), so nothing else is needed.
struct MlpActivations {
  std::vector<Eigen::MatrixXf> values;  // values[0] = X (batch × in), values[l + 1] = layer l out
};

class Mlp {
 public:
  Mlp() = default;
  // sizes = {in, hidden..., out}, at least {in, out}. He-normal weights (std √(2 / in)),
  // which keep ReLU activations at a steady scale through depth; zero biases.
  Mlp(std::vector<int> sizes, std::uint64_t seed);
  // From given layers (a loaded model); their shapes must chain.
  explicit Mlp(std::vector<DenseLayer> layers);

  const std::vector<int>& sizes() const { return sizes_; }
  int input_size() const { return sizes_.empty() ? 0 : sizes_.front(); }
  int output_size() const { return sizes_.empty() ? 0 : sizes_.back(); }
  int widest_layer() const;  // the scratch a single-sample pass needs, per buffer
  std::size_t parameter_count() const;

  std::vector<DenseLayer>& layers() { return layers_; }
  const std::vector<DenseLayer>& layers() const { return layers_; }

  // Batch forward, keeping what backward needs. Returns the output (batch × out), which
  // is acts.values.back().
  const Eigen::MatrixXf& forward(const Eigen::MatrixXf& x, MlpActivations& acts) const;
  Eigen::MatrixXf forward(const Eigen::MatrixXf& x) const;

  // One sample, no heap allocation: x has input_size() floats, out output_size(), and
  // scratch 2 × widest_layer() floats (the two buffers the layers ping-pong between).
  void forward_one(const float* x, float* out, float* scratch) const;

  // Given dL/dOutput (batch × out) for the batch of the forward that filled `acts`, sets
  // `grads` to dL/dparameters (overwrites, does not accumulate). With `d_input`, also dL/dX.
  void backward(const MlpActivations& acts, const Eigen::MatrixXf& d_output, MlpGradients& grads,
                Eigen::MatrixXf* d_input = nullptr) const;

  MlpGradients zero_gradients() const;
  // Weight and bias of each layer in turn: what the optimiser updates.
  std::vector<ParameterBlock> parameters();

 private:
  std::vector<int> sizes_;
  std::vector<DenseLayer> layers_;
};

}  // namespace saycan::affordance
