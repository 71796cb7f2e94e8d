#include "lm/activation_quantizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "lm/ggml_type.hpp"
#include "lm/half_float.hpp"

namespace saycan::lm {

namespace {

// Round to nearest, ties to even, for |v| < 2²²: ggml's nearest_int, and what
// _mm256_round_ps(v, _MM_ROUND_NEAREST) gives for the 8-bit range. This file is compiled
// without contracting v·id + 1.5·2²³ into one fused operation, which would round once only.
int nearest_int(float v) {
  const float shifted = v + 12582912.0f;
  std::int32_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  return (bits & 0x007fffff) - 0x00400000;
}

// max |x|, in lanes that the compiler keeps in vector registers (a plain running maximum is
// one long chain, which it may not reorder).
float largest_magnitude(const float* x, std::size_t n) {
  constexpr std::size_t kLanes = 16;
  float lanes[kLanes] = {};
  for (std::size_t j = 0; j < n; j += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      const float ax = std::fabs(x[j + l]);
      lanes[l] = ax > lanes[l] ? ax : lanes[l];
    }
  }
  float amax = 0.0f;
  for (float lane : lanes) amax = lane > amax ? lane : amax;
  return amax;
}

float round_to_half(float v) { return fp16_to_float(float_to_fp16(v)); }

// Rows per item of the pool's work.
constexpr std::size_t kRowsPerItem = 8;
// Below this many elements the calling thread quantises alone: handing the rows out costs a
// wake-up of every thread, which on a busy machine is more than the work.
constexpr std::size_t kParallelElements = std::size_t{1} << 18;

}  // namespace

void QuantizedActivations::quantize(const integer::Format& format, const float* x, std::size_t n, std::size_t cols,
                                    ThreadPool& pool) {
  if (n * cols < kParallelElements) {
    quantize(format, x, n, cols);
    return;
  }
  quantize(format, nullptr, n, cols);
  pool.for_each((n + kRowsPerItem - 1) / kRowsPerItem, [&](std::size_t item, std::size_t) {
    for (std::size_t i = item * kRowsPerItem; i < std::min(n, (item + 1) * kRowsPerItem); ++i) {
      quantize_row(format, x + i * cols, i);
    }
  });
}

void QuantizedActivations::quantize(const integer::Format& format, const float* x, std::size_t n, std::size_t cols) {
  const std::size_t n_sb = cols / format.super_block;
  q_.resize(n * cols);
  d_.resize(n * n_sb);
  s_.resize(format.activations == integer::Activations::Q8_1 ? n * n_sb : 0);
  b_.resize(format.activations == integer::Activations::Q8_K ? 0 : n * n_sb);
  bsums_.resize(format.activations == integer::Activations::Q8_K ? n * n_sb * format.sub_blocks : 0);
  rows_ = {.q = q_.data(),
           .d = d_.data(),
           .s = s_.data(),
           .b = b_.data(),
           .bsums = bsums_.data(),
           .cols = cols,
           .super_blocks = n_sb};
  if (x == nullptr) return;
  for (std::size_t i = 0; i < n; ++i) quantize_row(format, x + i * cols, i);
}

void QuantizedActivations::quantize_row(const integer::Format& format, const float* x, std::size_t i) {
  const std::size_t cols = rows_.cols;
  const std::size_t n_sb = rows_.super_blocks;
  std::int8_t* q = q_.data() + i * cols;
  if (format.activations != integer::Activations::Q8_K) {
    for (std::size_t b = 0; b < n_sb; ++b, x += 32, q += 32) {
      const float amax = largest_magnitude(x, 32);
      const float d = amax / 127.0f;
      const float id = amax != 0.0f ? 127.0f / amax : 0.0f;
      std::int32_t sum = 0;
      for (std::size_t j = 0; j < 32; ++j) {
        q[j] = static_cast<std::int8_t>(nearest_int(x[j] * id));
        sum += q[j];
      }
      d_[i * n_sb + b] = round_to_half(d);
      b_[i * n_sb + b] = sum;
      if (format.activations == integer::Activations::Q8_1)
        s_[i * n_sb + b] = round_to_half(d * static_cast<float>(sum));
    }
    return;
  }
  const std::size_t sub = format.sub_block;
  for (std::size_t b = 0; b < n_sb; ++b, x += kQK_K, q += kQK_K) {
    // ggml keeps the first element of the largest magnitude; its sign sets the scale's.
    const float amax = largest_magnitude(x, kQK_K);
    std::size_t first = 0;
    while (first < kQK_K && std::fabs(x[first]) != amax) ++first;
    std::int16_t* bsums = bsums_.data() + (i * n_sb + b) * format.sub_blocks;
    if (amax == 0.0f || first == kQK_K) {
      d_[i * n_sb + b] = 0.0f;
      std::fill(q, q + kQK_K, std::int8_t{0});
      std::fill(bsums, bsums + format.sub_blocks, std::int16_t{0});
      continue;
    }
    const float iscale = -127.0f / x[first];
    for (std::size_t j = 0; j < kQK_K; ++j) q[j] = static_cast<std::int8_t>(std::min(127, nearest_int(iscale * x[j])));
    for (std::size_t j = 0; j < format.sub_blocks; ++j) {
      int sum = 0;
      for (std::size_t e = j * sub; e < (j + 1) * sub; ++e) sum += q[e];
      bsums[j] = static_cast<std::int16_t>(sum);
    }
    d_[i * n_sb + b] = 1.0f / iscale;
  }
}

}  // namespace saycan::lm
