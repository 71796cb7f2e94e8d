// The AVX2 kernel: as the AVX-512 one, on each half of a group (8 rows a vector), with
// vpmaddubsw and vpmaddwd for vpdpbusd. Their 16-bit pair sums hold u·a for u < 128 only, so
// the wide types are taken as signed u − 128 with ggml's sign trick. Compiled for AVX2 and FMA
// alone (per-file flags); called only where the CPU has them.
#include <immintrin.h>

#include <cstring>

#include "lm/integer_kernels.hpp"

namespace saycan::lm::integer {

namespace {

__m256i broadcast_u32(const void* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return _mm256_set1_epi32(static_cast<int>(v));
}

// Four weights times four activations summed per lane, exactly.
template <bool kWide> __m256i dot4(__m256i w, __m256i a) {
  const __m256i ones = _mm256_set1_epi16(1);
  if constexpr (kWide) {
    const __m256i signed_w = _mm256_xor_si256(w, _mm256_set1_epi8(static_cast<char>(0x80)));
    const __m256i pairs = _mm256_maddubs_epi16(_mm256_sign_epi8(signed_w, signed_w), _mm256_sign_epi8(a, signed_w));
    return _mm256_madd_epi16(pairs, ones);
  } else {
    return _mm256_madd_epi16(_mm256_maddubs_epi16(w, a), ones);
  }
}

template <int T, bool kWide>
void tile(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t half,
          std::size_t rows, float* y, std::size_t ldy) {
  const std::size_t n_sub = format.sub_blocks;
  const std::size_t runs = format.sub_block / 4;
  const bool has_mins = format.correction == Correction::Centred || format.correction == Correction::SubBlockMin;
  // The wide types' sums already carry the −128 of every u.
  const std::int32_t offset = kWide ? format.offset - 128 : format.offset;
  const std::size_t lane0 = half * 8;
  __m256 acc[T];
  for (int t = 0; t < T; ++t) acc[t] = _mm256_setzero_ps();
  for (std::size_t sb = 0; sb < x.super_blocks; ++sb) {
    const std::uint8_t* u = w.u + sb * format.super_block * kGroupRows + lane0 * 4;
    const std::int8_t* a[T];
    std::size_t block[T];
    for (int t = 0; t < T; ++t) {
      block[t] = (t0 + t) * x.super_blocks + sb;
      a[t] = x.q + (t0 + t) * x.cols + sb * format.super_block;
    }
    __m256i sum[T];
    for (int t = 0; t < T; ++t) sum[t] = _mm256_setzero_si256();
    for (std::size_t j = 0; j < n_sub; ++j) {
      __m256i s[T];
      for (int t = 0; t < T; ++t) s[t] = _mm256_setzero_si256();
      for (std::size_t k = j * runs; k < (j + 1) * runs; ++k) {
        const __m256i wk = _mm256_load_si256(reinterpret_cast<const __m256i*>(u + k * 64));
        for (int t = 0; t < T; ++t) s[t] = _mm256_add_epi32(s[t], dot4<kWide>(wk, broadcast_u32(a[t] + 4 * k)));
      }
      if (n_sub > 1) {
        const __m256i sc =
            _mm256_loadu_si256(reinterpret_cast<const __m256i*>(w.sc + (sb * n_sub + j) * kGroupRows + lane0));
        for (int t = 0; t < T; ++t) sum[t] = _mm256_add_epi32(sum[t], _mm256_mullo_epi32(s[t], sc));
      } else {
        for (int t = 0; t < T; ++t) sum[t] = s[t];
      }
    }
    __m256i mins[T];
    for (int t = 0; t < T; ++t) mins[t] = _mm256_setzero_si256();
    if (has_mins) {
      const std::int16_t* c = w.c + sb * n_sub * kGroupRows + lane0 * 2;
      for (std::size_t p = 0; p < n_sub / 2; ++p) {
        const __m256i cp = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(c + p * 2 * kGroupRows));
        for (int t = 0; t < T; ++t) {
          mins[t] = _mm256_add_epi32(mins[t], _mm256_madd_epi16(cp, broadcast_u32(x.bsums + block[t] * n_sub + 2 * p)));
        }
      }
    }
    if (format.correction == Correction::Offset && offset != 0) {
      for (int t = 0; t < T; ++t) sum[t] = _mm256_sub_epi32(sum[t], _mm256_set1_epi32(offset * x.b[block[t]]));
    }
    if (format.correction == Correction::Centred) {
      for (int t = 0; t < T; ++t) sum[t] = _mm256_sub_epi32(sum[t], mins[t]);
    }
    const __m256 d = _mm256_loadu_ps(w.d + sb * kGroupRows + lane0);
    for (int t = 0; t < T; ++t) {
      const __m256 scale = _mm256_mul_ps(d, _mm256_set1_ps(x.d[block[t]]));
      acc[t] = _mm256_fmadd_ps(_mm256_cvtepi32_ps(sum[t]), scale, acc[t]);
    }
    if (format.correction == Correction::SubBlockMin) {
      const __m256 m = _mm256_loadu_ps(w.m + sb * kGroupRows + lane0);
      for (int t = 0; t < T; ++t) {
        acc[t] = _mm256_fnmadd_ps(_mm256_cvtepi32_ps(mins[t]), _mm256_mul_ps(m, _mm256_set1_ps(x.d[block[t]])), acc[t]);
      }
    }
    if (format.correction == Correction::BlockMin) {
      const __m256 m = _mm256_loadu_ps(w.m + sb * kGroupRows + lane0);
      for (int t = 0; t < T; ++t) acc[t] = _mm256_fmadd_ps(m, _mm256_set1_ps(x.s[block[t]]), acc[t]);
    }
  }
  for (int t = 0; t < T; ++t) {
    alignas(32) float out[8];
    _mm256_store_ps(out, acc[t]);
    std::memcpy(y + (t0 + t) * ldy + lane0, out, rows * sizeof(float));
  }
}

template <bool kWide>
void multiply_half(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t t1,
                   std::size_t half, std::size_t rows, float* y, std::size_t ldy) {
  constexpr int kTile = 4;
  std::size_t t = t0;
  for (; t + kTile <= t1; t += kTile) tile<kTile, kWide>(format, w, x, t, half, rows, y, ldy);
  for (; t < t1; ++t) tile<1, kWide>(format, w, x, t, half, rows, y, ldy);
}

}  // namespace

void multiply_avx2(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t t1,
                   std::size_t rows, float* y, std::size_t ldy) {
  for (std::size_t half = 0; half * 8 < rows; ++half) {
    const std::size_t half_rows = rows - half * 8 < 8 ? rows - half * 8 : 8;
    if (format.wide) {
      multiply_half<true>(format, w, x, t0, t1, half, half_rows, y, ldy);
    } else {
      multiply_half<false>(format, w, x, t0, t1, half, half_rows, y, ldy);
    }
  }
}

}  // namespace saycan::lm::integer
