#pragma once
// Activation rows quantised to 8 bits once per product, as llama.cpp quantises them before
// its integer dot products (internal to lm/): ggml's x86 quantize_row_q8_0 and q8_1 (scale
// max|x| / 127, rounded to half precision; values x · 127 / max|x| rounded to nearest even)
// and quantize_row_q8_K (scale max / −127 of the element of largest magnitude, in float).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lm/integer_kernels.hpp"
#include "lm/thread_pool.hpp"

namespace saycan::lm {

class QuantizedActivations {
 public:
  // n rows of cols floats (cols a whole number of the format's super-blocks), rows spread
  // over the pool's threads.
  void quantize(const integer::Format& format, const float* x, std::size_t n, std::size_t cols, ThreadPool& pool);
  void quantize(const integer::Format& format, const float* x, std::size_t n, std::size_t cols);

  const integer::QuantizedRows& rows() const { return rows_; }

 private:
  void quantize_row(const integer::Format& format, const float* x, std::size_t i);

  std::vector<std::int8_t> q_;
  std::vector<float> d_;
  std::vector<float> s_;
  std::vector<std::int32_t> b_;
  std::vector<std::int16_t> bsums_;
  integer::QuantizedRows rows_;
};

}  // namespace saycan::lm
