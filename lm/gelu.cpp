#include "lm/gelu.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include "lm/half_float.hpp"

namespace saycan::lm {

namespace {

// ggml_gelu_f32, with ggml's constants.
float gelu_f32(float x) {
  constexpr float kCoefA = 0.044715f;
  constexpr float kSqrt2OverPi = 0.79788456080286535587989211986876f;
  return 0.5f * x * (1.0f + std::tanh(kSqrt2OverPi * x * (1.0f + kCoefA * x * x)));
}

// ggml_table_gelu_f16, widened to float once rather than at every lookup.
const std::array<float, 1 << 16>& gelu_table() {
  static const auto table = [] {
    auto t = std::make_unique<std::array<float, 1 << 16>>();
    for (std::size_t i = 0; i < t->size(); ++i) {
      (*t)[i] = fp16_to_float(float_to_fp16(gelu_f32(fp16_to_float(static_cast<std::uint16_t>(i)))));
    }
    return t;
  }();
  return *table;
}

}  // namespace

float gelu_tanh(float x) {
  if (x <= -10.0f) return 0.0f;
  if (x >= 10.0f) return x;
  return gelu_table()[float_to_fp16(x)];
}

void geglu(float* g, const float* u, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) g[i] = gelu_tanh(g[i]) * u[i];
}

}  // namespace saycan::lm
