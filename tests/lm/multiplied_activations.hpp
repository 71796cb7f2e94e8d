#pragma once
// Activations as an integer product sees them (activation_quantizer.hpp): for the types the
// engine multiplies in integers, each value quantised to 8 bits and scaled back, exactly (in
// double); for the others, the values as they are. The reference the engine's products are
// held to multiplies these.
#include <cstddef>
#include <optional>
#include <vector>

#include "lm/activation_quantizer.hpp"
#include "lm/ggml_type.hpp"
#include "lm/weight_packing.hpp"

namespace saycan::lm::test {

// n rows of cols values.
inline std::vector<double> as_multiplied(GgmlType type, const std::vector<float>& x, std::size_t n, std::size_t cols) {
  const std::optional<integer::Format> format = integer_format(type);
  if (!format) return {x.begin(), x.end()};
  QuantizedActivations quantized;
  quantized.quantize(*format, x.data(), n, cols);
  const integer::QuantizedRows& q = quantized.rows();
  std::vector<double> seen(x.size());
  for (std::size_t i = 0; i < seen.size(); ++i) seen[i] = static_cast<double>(q.d[i / format->super_block]) * q.q[i];
  return seen;
}

}  // namespace saycan::lm::test
