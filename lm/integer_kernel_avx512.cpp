// The AVX-512 kernel (with VNNI): a group's 16 rows are the 16 lanes, so one vpdpbusd adds
// four weights times four activations for every row, and the scales cost a few instructions
// per sub-block rather than per pair of rows and tokens. Compiled for AVX-512 alone (per-file
// flags); called only where the CPU has it.
#include <immintrin.h>

#include <cstring>

#include "lm/integer_kernels.hpp"

namespace saycan::lm::integer {

namespace {

__m512i broadcast_u32(const void* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return _mm512_set1_epi32(static_cast<int>(v));
}

// Activation rows t0 .. t0 + T together, so that each vector of weights is loaded once for T.
template <int T>
void tile(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t rows,
          float* y, std::size_t ldy) {
  const std::size_t n_sub = format.sub_blocks;
  const std::size_t runs = format.sub_block / 4;
  const bool has_mins = format.correction == Correction::Centred || format.correction == Correction::SubBlockMin;
  __m512 acc[T];
  for (int t = 0; t < T; ++t) acc[t] = _mm512_setzero_ps();
  for (std::size_t sb = 0; sb < x.super_blocks; ++sb) {
    const std::uint8_t* u = w.u + sb * format.super_block * kGroupRows;
    const std::int8_t* a[T];
    std::size_t block[T];
    for (int t = 0; t < T; ++t) {
      block[t] = (t0 + t) * x.super_blocks + sb;
      a[t] = x.q + (t0 + t) * x.cols + sb * format.super_block;
    }
    __m512i sum[T];
    for (int t = 0; t < T; ++t) sum[t] = _mm512_setzero_si512();
    for (std::size_t j = 0; j < n_sub; ++j) {
      __m512i s[T];
      for (int t = 0; t < T; ++t) s[t] = _mm512_setzero_si512();
      for (std::size_t k = j * runs; k < (j + 1) * runs; ++k) {
        const __m512i wk = _mm512_load_si512(u + k * 64);
        for (int t = 0; t < T; ++t) s[t] = _mm512_dpbusd_epi32(s[t], wk, broadcast_u32(a[t] + 4 * k));
      }
      if (n_sub > 1) {
        const __m512i sc = _mm512_loadu_si512(w.sc + (sb * n_sub + j) * kGroupRows);
        for (int t = 0; t < T; ++t) sum[t] = _mm512_add_epi32(sum[t], _mm512_mullo_epi32(s[t], sc));
      } else {
        for (int t = 0; t < T; ++t) sum[t] = s[t];
      }
    }
    __m512i mins[T];
    for (int t = 0; t < T; ++t) mins[t] = _mm512_setzero_si512();
    if (has_mins) {
      const std::int16_t* c = w.c + sb * n_sub * kGroupRows;
      for (std::size_t p = 0; p < n_sub / 2; ++p) {
        const __m512i cp = _mm512_loadu_si512(c + p * 2 * kGroupRows);
        for (int t = 0; t < T; ++t) {
          mins[t] = _mm512_dpwssd_epi32(mins[t], cp, broadcast_u32(x.bsums + block[t] * n_sub + 2 * p));
        }
      }
    }
    if (format.correction == Correction::Offset) {
      for (int t = 0; t < T; ++t) sum[t] = _mm512_sub_epi32(sum[t], _mm512_set1_epi32(format.offset * x.b[block[t]]));
    }
    if (format.correction == Correction::Centred) {
      for (int t = 0; t < T; ++t) sum[t] = _mm512_sub_epi32(sum[t], mins[t]);
    }
    const __m512 d = _mm512_loadu_ps(w.d + sb * kGroupRows);
    for (int t = 0; t < T; ++t) {
      const __m512 scale = _mm512_mul_ps(d, _mm512_set1_ps(x.d[block[t]]));
      acc[t] = _mm512_fmadd_ps(_mm512_cvtepi32_ps(sum[t]), scale, acc[t]);
    }
    if (format.correction == Correction::SubBlockMin) {
      const __m512 m = _mm512_loadu_ps(w.m + sb * kGroupRows);
      for (int t = 0; t < T; ++t) {
        acc[t] = _mm512_fnmadd_ps(_mm512_cvtepi32_ps(mins[t]), _mm512_mul_ps(m, _mm512_set1_ps(x.d[block[t]])), acc[t]);
      }
    }
    if (format.correction == Correction::BlockMin) {
      const __m512 m = _mm512_loadu_ps(w.m + sb * kGroupRows);
      for (int t = 0; t < T; ++t) acc[t] = _mm512_fmadd_ps(m, _mm512_set1_ps(x.s[block[t]]), acc[t]);
    }
  }
  const __mmask16 lanes = static_cast<__mmask16>((1u << rows) - 1);
  for (int t = 0; t < T; ++t) _mm512_mask_storeu_ps(y + (t0 + t) * ldy, lanes, acc[t]);
}

}  // namespace

void multiply_avx512(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t t1,
                     std::size_t rows, float* y, std::size_t ldy) {
  constexpr int kTile = 4;
  std::size_t t = t0;
  for (; t + kTile <= t1; t += kTile) tile<kTile>(format, w, x, t, rows, y, ldy);
  for (; t + 2 <= t1; t += 2) tile<2>(format, w, x, t, rows, y, ldy);
  if (t < t1) tile<1>(format, w, x, t, rows, y, ldy);
}

}  // namespace saycan::lm::integer
