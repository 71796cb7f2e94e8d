// The portable kernel: the scheme of integer_kernels.hpp one row and one activation row at a
// time. The vector kernels give the same integers and round the same floats in the same order.
#include <cmath>

#include "lm/integer_kernels.hpp"

namespace saycan::lm::integer {

void multiply_scalar(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t t1,
                     std::size_t rows, float* y, std::size_t ldy) {
  const std::size_t n_sub = format.sub_blocks;
  const std::size_t sub = format.sub_block;
  for (std::size_t t = t0; t < t1; ++t) {
    for (std::size_t r = 0; r < rows; ++r) {
      float acc = 0.0f;
      for (std::size_t sb = 0; sb < x.super_blocks; ++sb) {
        const std::uint8_t* u = w.u + sb * format.super_block * kGroupRows;
        const std::int8_t* a = x.q + t * x.cols + sb * format.super_block;
        const std::size_t block = t * x.super_blocks + sb;
        std::int32_t sum = 0;
        for (std::size_t j = 0; j < n_sub; ++j) {
          std::int32_t s = 0;
          for (std::size_t e = j * sub; e < (j + 1) * sub; ++e) {
            s += static_cast<std::int32_t>(u[(e / 4) * 64 + r * 4 + e % 4]) * a[e];
          }
          sum += n_sub > 1 ? w.sc[(sb * n_sub + j) * kGroupRows + r] * s : s;
        }
        std::int32_t mins = 0;
        if (format.correction == Correction::Centred || format.correction == Correction::SubBlockMin) {
          const std::int16_t* c = w.c + sb * n_sub * kGroupRows;
          const std::int16_t* b = x.bsums + block * n_sub;
          for (std::size_t j = 0; j < n_sub; ++j) mins += c[(j / 2) * 2 * kGroupRows + r * 2 + j % 2] * b[j];
        }
        if (format.correction == Correction::Offset) sum -= format.offset * x.b[block];
        if (format.correction == Correction::Centred) sum -= mins;
        const float da = x.d[block];
        acc = std::fma(static_cast<float>(sum), w.d[sb * kGroupRows + r] * da, acc);
        if (format.correction == Correction::SubBlockMin) {
          acc = std::fma(-static_cast<float>(mins), w.m[sb * kGroupRows + r] * da, acc);
        }
        if (format.correction == Correction::BlockMin) acc = std::fma(w.m[sb * kGroupRows + r], x.s[block], acc);
      }
      y[t * ldy + r] = acc;
    }
  }
}

}  // namespace saycan::lm::integer
