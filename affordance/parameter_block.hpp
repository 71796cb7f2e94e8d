// A view of one contiguous array of trainable floats. The optimiser and the model file walk
// parameters as a flat list of these, so neither needs to know how a model is built.
#pragma once

#include <cstddef>

namespace saycan::affordance {

struct ParameterBlock {
  float* data = nullptr;
  std::size_t size = 0;
  bool decays = true;  // weight decay applies to weights, not to biases or offsets
};

}  // namespace saycan::affordance
