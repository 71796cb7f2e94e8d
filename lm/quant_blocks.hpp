#pragma once
// Reading ggml's quantised blocks (internal to lm/): the little-endian loads and the packed
// 6-bit scales that dequantisation and the quantised dot products share.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "lm/half_float.hpp"

namespace saycan::lm::quant {

inline std::uint8_t u8(std::byte b) { return std::to_integer<std::uint8_t>(b); }

inline std::uint16_t load_u16(const std::byte* p) {
  std::uint16_t value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

inline std::uint32_t load_u32(const std::byte* p) {
  std::uint32_t value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

inline float load_fp16(const std::byte* p) { return fp16_to_float(load_u16(p)); }

// q4_K and q5_K: 12 bytes pack eight 6-bit (scale, min) pairs, one per sub-block of 32.
// Pairs 0..3 are the low 6 bits of bytes 0..3 (scales) and 4..7 (mins); pairs 4..7 take
// their low 4 bits from the nibbles of bytes 8..11 and their top 2 bits from the top bits
// of bytes 0..7.
inline void k_scale_min(int j, const std::uint8_t* q, std::uint8_t& scale, std::uint8_t& min) {
  if (j < 4) {
    scale = q[j] & 63;
    min = q[j + 4] & 63;
  } else {
    scale = static_cast<std::uint8_t>((q[j + 4] & 0x0f) | ((q[j - 4] >> 6) << 4));
    min = static_cast<std::uint8_t>((q[j + 4] >> 4) | ((q[j] >> 6) << 4));
  }
}

// q3_K: 12 bytes pack sixteen 6-bit scales, stored offset by 32, one per sub-block of 16.
// Scale i takes its low 4 bits from byte i (i < 8, low nibble) or byte i − 8 (high nibble)
// and its top 2 bits from byte 8 + i % 4, bits 2·(i / 4) and up.
inline int q3_k_scale(int i, const std::uint8_t* q) {
  const int low = i < 8 ? (q[i] & 0x0f) : (q[i - 8] >> 4);
  const int high = (q[8 + i % 4] >> (2 * (i / 4))) & 3;
  return (low | (high << 4)) - 32;
}

// iq4_nl's 16 levels, a non-uniform grid denser near zero.
inline constexpr std::int8_t kIq4nlLevels[16] = {-127, -104, -83, -65, -49, -35, -22, -10,
                                                 1,    13,   25,  38,  53,  69,  89,  113};

}  // namespace saycan::lm::quant
