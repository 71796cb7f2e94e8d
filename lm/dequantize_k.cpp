#include "lm/dequantize_k.hpp"

#include <cstdint>
#include <cstring>

#include "lm/quant_blocks.hpp"

namespace saycan::lm {

using quant::load_fp16;
using quant::u8;

// A super-block's 256 weights run in two halves of 128 (q2_K, q3_K, q6_K) or four quarters of
// 64 (q4_K, q5_K); within a half, the 2-bit types take weights 32·k .. 32·k + 31 from bits
// 2k, 2k+1 of the same 32 bytes.

void dequantize_q2_k(const std::byte* src, float* dst, std::size_t n_blocks) {
  for (std::size_t b = 0; b < n_blocks; ++b, src += 84) {
    const std::byte* scales = src;
    const float d = load_fp16(src + 80);
    const float dmin = load_fp16(src + 82);
    int is = 0;
    for (int half = 0; half < 2; ++half) {
      const std::byte* q = src + 16 + 32 * half;
      for (int shift = 0; shift < 8; shift += 2) {
        for (int part = 0; part < 2; ++part) {
          const std::uint8_t sc = u8(scales[is++]);
          const float dl = d * static_cast<float>(sc & 0x0f);
          const float ml = dmin * static_cast<float>(sc >> 4);
          for (int l = 0; l < 16; ++l) {
            *dst++ = dl * static_cast<float>((u8(q[16 * part + l]) >> shift) & 3) - ml;
          }
        }
      }
    }
  }
}

void dequantize_q3_k(const std::byte* src, float* dst, std::size_t n_blocks) {
  for (std::size_t b = 0; b < n_blocks; ++b, src += 110) {
    const std::byte* hmask = src;
    std::uint8_t scales[12];
    std::memcpy(scales, src + 96, sizeof scales);
    const float d = load_fp16(src + 108);
    int is = 0;
    int bit = 0;  // of hmask: one per (half, shift)
    for (int half = 0; half < 2; ++half) {
      const std::byte* q = src + 32 + 32 * half;
      for (int shift = 0; shift < 8; shift += 2, ++bit) {
        for (int part = 0; part < 2; ++part) {
          const float dl = d * static_cast<float>(quant::q3_k_scale(is++, scales));
          for (int l = 16 * part; l < 16 * part + 16; ++l) {
            const int low = (u8(q[l]) >> shift) & 3;
            const int high = (u8(hmask[l]) >> bit) & 1;
            *dst++ = dl * static_cast<float>(low - (high != 0 ? 0 : 4));
          }
        }
      }
    }
  }
}

namespace {

// q4_K, and q5_K with its fifth bits: sub-block is takes them from bit is of qh[l].
template <bool kFiveBits> void dequantize_q4_q5_k(const std::byte* src, float* dst, std::size_t n_blocks) {
  constexpr std::size_t kBlockBytes = kFiveBits ? 176 : 144;
  for (std::size_t b = 0; b < n_blocks; ++b, src += kBlockBytes) {
    const float d = load_fp16(src);
    const float dmin = load_fp16(src + 2);
    std::uint8_t scales[12];
    std::memcpy(scales, src + 4, sizeof scales);
    const std::byte* qh = src + 16;
    const std::byte* q = src + (kFiveBits ? 48 : 16);
    for (int is = 0; is < 8; is += 2, q += 32) {
      for (int part = 0; part < 2; ++part) {
        std::uint8_t sc = 0;
        std::uint8_t m = 0;
        quant::k_scale_min(is + part, scales, sc, m);
        const float d1 = d * sc;
        const float m1 = dmin * m;
        for (int l = 0; l < 32; ++l) {
          int x = part == 0 ? (u8(q[l]) & 0x0f) : (u8(q[l]) >> 4);
          if constexpr (kFiveBits) x |= ((u8(qh[l]) >> (is + part)) & 1) << 4;
          *dst++ = d1 * static_cast<float>(x) - m1;
        }
      }
    }
  }
}

}  // namespace

void dequantize_q4_k(const std::byte* src, float* dst, std::size_t n_blocks) {
  dequantize_q4_q5_k<false>(src, dst, n_blocks);
}

void dequantize_q5_k(const std::byte* src, float* dst, std::size_t n_blocks) {
  dequantize_q4_q5_k<true>(src, dst, n_blocks);
}

void dequantize_q6_k(const std::byte* src, float* dst, std::size_t n_blocks) {
  for (std::size_t b = 0; b < n_blocks; ++b, src += 210) {
    const float d = load_fp16(src + 208);
    for (int half = 0; half < 2; ++half, dst += 128) {
      const std::byte* ql = src + 64 * half;
      const std::byte* qh = src + 128 + 32 * half;
      const std::byte* sc = src + 192 + 8 * half;
      // Weight 32·k + l of the half: the low nibble of ql[l] (k = 0) or ql[l + 32] (k = 1),
      // the high nibble of ql[l] (k = 2) or ql[l + 32] (k = 3); its top 2 bits are bits 2k
      // and 2k + 1 of qh[l]; its scale is sc[l / 16 + 2k].
      for (int l = 0; l < 32; ++l) {
        const int is = l / 16;
        const std::uint8_t h = u8(qh[l]);
        const int q1 = ((u8(ql[l]) & 0x0f) | ((h & 3) << 4)) - 32;
        const int q2 = ((u8(ql[l + 32]) & 0x0f) | (((h >> 2) & 3) << 4)) - 32;
        const int q3 = ((u8(ql[l]) >> 4) | (((h >> 4) & 3) << 4)) - 32;
        const int q4 = ((u8(ql[l + 32]) >> 4) | (((h >> 6) & 3) << 4)) - 32;
        const auto scale = [&](int k) { return static_cast<float>(static_cast<std::int8_t>(u8(sc[is + 2 * k]))); };
        dst[l] = d * scale(0) * static_cast<float>(q1);
        dst[l + 32] = d * scale(1) * static_cast<float>(q2);
        dst[l + 64] = d * scale(2) * static_cast<float>(q3);
        dst[l + 96] = d * scale(3) * static_cast<float>(q4);
      }
    }
  }
}

}  // namespace saycan::lm
