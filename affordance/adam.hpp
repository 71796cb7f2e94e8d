// Adam (Kingma & Ba, 2015) over a flat list of parameter blocks. Weight decay is decoupled
// from the gradient (AdamW, Loshchilov & Hutter): with plain L2 in the gradient, Adam's
// per-parameter scaling would shrink rarely-updated weights least, the opposite of intent.
#pragma once

#include "affordance/parameter_block.hpp"

#include <vector>

namespace saycan::affordance {

struct AdamOptions {
  float learning_rate = 1e-3f;
  float beta1 = 0.9f;
  float beta2 = 0.999f;
  float epsilon = 1e-8f;
  float weight_decay = 0.0f;  // per step, times the learning rate; only blocks with `decays`
};

class Adam {
 public:
  // The blocks must outlive the optimiser and keep their addresses (no reallocation).
  Adam(std::vector<ParameterBlock> parameters, AdamOptions options = {});

  // One update from gradients laid out exactly as the parameters (same count and sizes).
  void step(const std::vector<ParameterBlock>& gradients);

  AdamOptions& options() { return options_; }
  long steps() const { return t_; }

 private:
  std::vector<ParameterBlock> parameters_;
  std::vector<std::vector<float>> m_, v_;  // first and second moment, per block
  AdamOptions options_;
  long t_ = 0;
};

}  // namespace saycan::affordance
