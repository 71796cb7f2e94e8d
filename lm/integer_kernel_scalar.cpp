// The portable kernel: the scheme of integer_kernels.hpp for the 16 rows of a group at once,
// in loops over the rows that a compiler for any x86-64 turns into vector code. The vector
// kernels give the same integers and round the same floats in the same order.
#include <cmath>

#include "lm/integer_kernels.hpp"

namespace saycan::lm::integer {

void multiply_scalar(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t t1,
                     std::size_t rows, float* y, std::size_t ldy) {
  constexpr std::size_t R = kGroupRows;
  const std::size_t n_sub = format.sub_blocks;
  const std::size_t runs = format.sub_block / 4;
  const bool has_mins = format.correction == Correction::Centred || format.correction == Correction::SubBlockMin;
  for (std::size_t t = t0; t < t1; ++t) {
    float acc[R] = {};
    for (std::size_t sb = 0; sb < x.super_blocks; ++sb) {
      const std::uint8_t* u = w.u + sb * format.super_block * R;
      const std::int8_t* a = x.q + t * x.cols + sb * format.super_block;
      const std::size_t block = t * x.super_blocks + sb;
      std::int32_t sum[R] = {};
      for (std::size_t j = 0; j < n_sub; ++j) {
        std::int32_t s[R] = {};
        for (std::size_t k = j * runs; k < (j + 1) * runs; ++k) {
          const std::uint8_t* uk = u + k * 64;
          const std::int8_t* ak = a + 4 * k;
          for (std::size_t r = 0; r < R; ++r) {
            s[r] += uk[4 * r] * ak[0] + uk[4 * r + 1] * ak[1] + uk[4 * r + 2] * ak[2] + uk[4 * r + 3] * ak[3];
          }
        }
        const std::int32_t* sc = n_sub > 1 ? w.sc + (sb * n_sub + j) * R : nullptr;
        for (std::size_t r = 0; r < R; ++r) sum[r] += sc != nullptr ? sc[r] * s[r] : s[r];
      }
      std::int32_t mins[R] = {};
      if (has_mins) {
        const std::int16_t* c = w.c + sb * n_sub * R;
        const std::int16_t* b = x.bsums + block * n_sub;
        for (std::size_t p = 0; p < n_sub / 2; ++p) {
          for (std::size_t r = 0; r < R; ++r) {
            mins[r] += c[p * 2 * R + 2 * r] * b[2 * p] + c[p * 2 * R + 2 * r + 1] * b[2 * p + 1];
          }
        }
      }
      for (std::size_t r = 0; r < R; ++r) {
        if (format.correction == Correction::Offset) sum[r] -= format.offset * x.b[block];
        if (format.correction == Correction::Centred) sum[r] -= mins[r];
      }
      const float da = x.d[block];
      const float* d = w.d + sb * R;
      const float* m = w.m + sb * R;
      for (std::size_t r = 0; r < R; ++r) acc[r] = std::fma(static_cast<float>(sum[r]), d[r] * da, acc[r]);
      if (format.correction == Correction::SubBlockMin) {
        for (std::size_t r = 0; r < R; ++r) acc[r] = std::fma(-static_cast<float>(mins[r]), m[r] * da, acc[r]);
      }
      if (format.correction == Correction::BlockMin) {
        for (std::size_t r = 0; r < R; ++r) acc[r] = std::fma(m[r], x.s[block], acc[r]);
      }
    }
    for (std::size_t r = 0; r < rows; ++r) y[t * ldy + r] = acc[r];
  }
}

}  // namespace saycan::lm::integer
