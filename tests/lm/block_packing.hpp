#pragma once
// Test-side packing of ggml's quantised blocks from chosen parts (scales, mins, integer
// levels), written from the block layouts in the direction opposite to lm/'s decoding, so
// that the tests can say what each weight must dequantise to. Each packer returns the block's
// bytes; `values` gets the weights they stand for, computed here from the parts.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "gguf_writer.hpp"
#include "lm/ggml_type.hpp"
#include "lm/half_float.hpp"

namespace saycan::lm::test {

// iq4_nl's fixed levels, as ggml defines them.
inline constexpr std::array<int, 16> kIq4nlGrid{-127, -104, -83, -65, -49, -35, -22, -10,
                                                1,    13,   25,  38,  53,  69,  89,  113};

inline void put_fp16(ByteSink& s, float x) { s.put<std::uint16_t>(float_to_fp16(x)); }

// fp16 scales in these blocks are chosen exact in fp16; the expected values use them as stored.
inline float as_fp16(float x) { return fp16_to_float(float_to_fp16(x)); }

// Byte j of a 32-weight block's 16 nibble bytes: weight j low, weight j + 16 high.
inline void put_nibbles_32(ByteSink& s, const std::vector<int>& q) {
  for (int j = 0; j < 16; ++j) s.put<std::uint8_t>(static_cast<std::uint8_t>((q[j] & 15) | ((q[j + 16] & 15) << 4)));
}

// The fifth bits of 32 weights as a little-endian word: bit j for weight j.
inline void put_fifth_bits_32(ByteSink& s, const std::vector<int>& q) {
  std::uint32_t qh = 0;
  for (int j = 0; j < 32; ++j) qh |= static_cast<std::uint32_t>((q[j] >> 4) & 1) << j;
  s.put<std::uint32_t>(qh);
}

// q4_0 (min = false, five = false), q4_1, q5_0, q5_1: q holds 32 levels, 0..15 or 0..31.
inline std::vector<std::uint8_t> pack_q4_q5(bool min, bool five, float d, float m, const std::vector<int>& q,
                                            std::vector<float>& values) {
  ByteSink s;
  put_fp16(s, d);
  if (min) put_fp16(s, m);
  if (five) put_fifth_bits_32(s, q);
  put_nibbles_32(s, q);
  const int offset = min ? 0 : (five ? 16 : 8);
  for (int j = 0; j < 32; ++j) {
    values.push_back(min ? as_fp16(d) * static_cast<float>(q[j]) + as_fp16(m)
                         : as_fp16(d) * static_cast<float>(q[j] - offset));
  }
  return s.bytes;
}

inline std::vector<std::uint8_t> pack_iq4_nl(float d, const std::vector<int>& index, std::vector<float>& values) {
  ByteSink s;
  put_fp16(s, d);
  put_nibbles_32(s, index);
  for (int j = 0; j < 32; ++j) values.push_back(as_fp16(d) * static_cast<float>(kIq4nlGrid[index[j]]));
  return s.bytes;
}

// Where the 2-bit K-quants (q2_K, q3_K) and q6_K keep weight e of 256: in half e / 128, in
// byte l = e % 32 of that half's 32 bytes, at bit pair k = (e % 128) / 32.
struct TwoBitPlace {
  int half, k, l;
};
inline TwoBitPlace two_bit_place(int e) { return {e / 128, (e % 128) / 32, e % 32}; }

// q2_K: 16 sub-blocks of 16 with a 4-bit scale and min each; q in 0..3.
inline std::vector<std::uint8_t> pack_q2_k(float d, float dmin, const std::array<int, 16>& scale,
                                           const std::array<int, 16>& min, const std::vector<int>& q,
                                           std::vector<float>& values) {
  ByteSink s;
  for (int i = 0; i < 16; ++i) s.put<std::uint8_t>(static_cast<std::uint8_t>(scale[i] | (min[i] << 4)));
  std::array<std::uint8_t, 64> qs{};
  for (int e = 0; e < 256; ++e) {
    const TwoBitPlace p = two_bit_place(e);
    qs[32 * p.half + p.l] = static_cast<std::uint8_t>(qs[32 * p.half + p.l] | (q[e] << (2 * p.k)));
    values.push_back(as_fp16(d) * static_cast<float>(scale[e / 16]) * static_cast<float>(q[e]) -
                     as_fp16(dmin) * static_cast<float>(min[e / 16]));
  }
  for (std::uint8_t b : qs) s.put<std::uint8_t>(b);
  put_fp16(s, d);
  put_fp16(s, dmin);
  return s.bytes;
}

// q3_K: 16 sub-blocks of 16 with a signed 6-bit scale (−32..31); q in −4..3.
inline std::vector<std::uint8_t> pack_q3_k(float d, const std::array<int, 16>& scale, const std::vector<int>& q,
                                           std::vector<float>& values) {
  std::array<std::uint8_t, 32> hmask{};
  std::array<std::uint8_t, 64> qs{};
  for (int e = 0; e < 256; ++e) {
    const TwoBitPlace p = two_bit_place(e);
    const int u = q[e] + 4;  // 0..7: low 2 bits in qs, the third in hmask
    qs[32 * p.half + p.l] = static_cast<std::uint8_t>(qs[32 * p.half + p.l] | ((u & 3) << (2 * p.k)));
    hmask[p.l] = static_cast<std::uint8_t>(hmask[p.l] | ((u >> 2) << (4 * p.half + p.k)));
    values.push_back(as_fp16(d) * static_cast<float>(scale[e / 16]) * static_cast<float>(q[e]));
  }
  std::array<std::uint8_t, 12> packed{};
  for (int i = 0; i < 16; ++i) {
    const int u = scale[i] + 32;
    packed[i % 8] = static_cast<std::uint8_t>(packed[i % 8] | ((u & 15) << (i < 8 ? 0 : 4)));
    packed[8 + i % 4] = static_cast<std::uint8_t>(packed[8 + i % 4] | ((u >> 4) << (2 * (i / 4))));
  }
  ByteSink s;
  for (std::uint8_t b : hmask) s.put<std::uint8_t>(b);
  for (std::uint8_t b : qs) s.put<std::uint8_t>(b);
  for (std::uint8_t b : packed) s.put<std::uint8_t>(b);
  put_fp16(s, d);
  return s.bytes;
}

// q4_K and q5_K's 12 bytes of eight 6-bit (scale, min) pairs.
inline std::array<std::uint8_t, 12> pack_k_scales(const std::array<int, 8>& sc, const std::array<int, 8>& mn) {
  std::array<std::uint8_t, 12> packed{};
  for (int j = 0; j < 4; ++j) {
    packed[j] = static_cast<std::uint8_t>(sc[j]);
    packed[j + 4] = static_cast<std::uint8_t>(mn[j]);
  }
  for (int j = 4; j < 8; ++j) {
    packed[j + 4] = static_cast<std::uint8_t>((sc[j] & 0x0f) | ((mn[j] & 0x0f) << 4));
    packed[j - 4] = static_cast<std::uint8_t>(packed[j - 4] | ((sc[j] >> 4) << 6));
    packed[j] = static_cast<std::uint8_t>(packed[j] | ((mn[j] >> 4) << 6));
  }
  return packed;
}

// q4_K (five = false; q in 0..15) and q5_K (q in 0..31): 8 sub-blocks of 32; quarter c of 64
// weights takes the low then the high nibbles of bytes 32c .. 32c + 31; q5_K's fifth bit of
// sub-block i is bit i of qh[e % 32].
inline std::vector<std::uint8_t> pack_q4_q5_k(bool five, float d, float dmin, const std::array<int, 8>& sc,
                                              const std::array<int, 8>& mn, const std::vector<int>& q,
                                              std::vector<float>& values) {
  ByteSink s;
  put_fp16(s, d);
  put_fp16(s, dmin);
  for (std::uint8_t b : pack_k_scales(sc, mn)) s.put<std::uint8_t>(b);
  std::array<std::uint8_t, 32> qh{};
  std::array<std::uint8_t, 128> qs{};
  for (int e = 0; e < 256; ++e) {
    const int sub = e / 32;
    const int byte = 32 * (e / 64) + e % 32;
    qs[byte] = static_cast<std::uint8_t>(qs[byte] | ((q[e] & 15) << (sub % 2 == 0 ? 0 : 4)));
    qh[e % 32] = static_cast<std::uint8_t>(qh[e % 32] | (((q[e] >> 4) & 1) << sub));
    values.push_back(as_fp16(d) * static_cast<float>(sc[sub]) * static_cast<float>(q[e]) -
                     as_fp16(dmin) * static_cast<float>(mn[sub]));
  }
  if (five) {
    for (std::uint8_t b : qh) s.put<std::uint8_t>(b);
  }
  for (std::uint8_t b : qs) s.put<std::uint8_t>(b);
  return s.bytes;
}

// q6_K: 16 sub-blocks of 16 with an int8 scale; q in −32..31. Bit pair k of the half takes
// the low nibble of byte l (k = 0) or l + 32 (k = 1), the high nibble of byte l (k = 2) or
// l + 32 (k = 3) of the half's 64 low-bit bytes, and bits 2k, 2k + 1 of its qh[l].
inline std::vector<std::uint8_t> pack_q6_k(float d, const std::array<int, 16>& scale, const std::vector<int>& q,
                                           std::vector<float>& values) {
  std::array<std::uint8_t, 128> ql{};
  std::array<std::uint8_t, 64> qh{};
  for (int e = 0; e < 256; ++e) {
    const TwoBitPlace p = two_bit_place(e);
    const int u = q[e] + 32;
    const int byte = 64 * p.half + p.l + (p.k % 2 == 1 ? 32 : 0);
    ql[byte] = static_cast<std::uint8_t>(ql[byte] | ((u & 15) << (p.k >= 2 ? 4 : 0)));
    qh[32 * p.half + p.l] = static_cast<std::uint8_t>(qh[32 * p.half + p.l] | ((u >> 4) << (2 * p.k)));
    values.push_back(as_fp16(d) * static_cast<float>(scale[e / 16]) * static_cast<float>(q[e]));
  }
  ByteSink s;
  for (std::uint8_t b : ql) s.put<std::uint8_t>(b);
  for (std::uint8_t b : qh) s.put<std::uint8_t>(b);
  for (int sc : scale) s.put<std::int8_t>(static_cast<std::int8_t>(sc));
  put_fp16(s, d);
  return s.bytes;
}

// --- simple quantisers, for random test models ---
// Not ggml's quantisers (they search for the best scales); any parts do, since the packers
// say what the bytes stand for.

namespace packing_detail {

inline int nearest(float x) { return static_cast<int>(std::lround(x)); }
inline int clamp(int x, int lo, int hi) { return std::min(std::max(x, lo), hi); }
inline int level(float x, float step, int lo, int hi) { return step == 0.0f ? 0 : clamp(nearest(x / step), lo, hi); }

// The largest |x| over n values, and that value with its sign.
inline float signed_max(const float* x, int n) {
  float m = 0.0f;
  for (int i = 0; i < n; ++i) {
    if (std::fabs(x[i]) > std::fabs(m)) m = x[i];
  }
  return m;
}

inline std::vector<std::uint8_t> quantise_block(GgmlType type, const float* x, std::vector<float>& values) {
  std::vector<int> q(256, 0);
  switch (type) {
    case GgmlType::Q4_0:
    case GgmlType::Q5_0: {
      const bool five = type == GgmlType::Q5_0;
      const int half = five ? 16 : 8;
      const float d = as_fp16(signed_max(x, 32) / static_cast<float>(-half));
      for (int j = 0; j < 32; ++j) q[j] = level(x[j], d, -half, half - 1) + half;
      return pack_q4_q5(false, five, d, 0.0f, q, values);
    }
    case GgmlType::Q4_1:
    case GgmlType::Q5_1: {
      const bool five = type == GgmlType::Q5_1;
      const float lo = *std::min_element(x, x + 32);
      const float hi = *std::max_element(x, x + 32);
      const float d = as_fp16((hi - lo) / (five ? 31.0f : 15.0f));
      const float m = as_fp16(lo);
      for (int j = 0; j < 32; ++j) q[j] = level(x[j] - m, d, 0, five ? 31 : 15);
      return pack_q4_q5(true, five, d, m, q, values);
    }
    case GgmlType::IQ4_NL: {
      const float d = as_fp16(signed_max(x, 32) / -127.0f);
      for (int j = 0; j < 32; ++j) {
        int best = 0;
        for (int i = 1; i < 16; ++i) {
          if (std::fabs(d * static_cast<float>(kIq4nlGrid[i]) - x[j]) <
              std::fabs(d * static_cast<float>(kIq4nlGrid[best]) - x[j])) {
            best = i;
          }
        }
        q[j] = best;
      }
      return pack_iq4_nl(d, q, values);
    }
    case GgmlType::Q2_K:
    case GgmlType::Q4_K:
    case GgmlType::Q5_K: {
      // Sub-blocks with a scale and a min: x ≈ scale·q − min, min ≥ 0.
      const int sub = type == GgmlType::Q2_K ? 16 : 32;
      const int n_sub = 256 / sub;
      const int top = type == GgmlType::Q2_K ? 3 : (type == GgmlType::Q4_K ? 15 : 31);
      const float parts = type == GgmlType::Q2_K ? 15.0f : 63.0f;
      std::vector<float> scale(static_cast<std::size_t>(n_sub)), min(static_cast<std::size_t>(n_sub));
      for (int i = 0; i < n_sub; ++i) {
        const float lo = std::min(0.0f, *std::min_element(x + sub * i, x + sub * (i + 1)));
        const float hi = *std::max_element(x + sub * i, x + sub * (i + 1));
        scale[static_cast<std::size_t>(i)] = (hi - lo) / static_cast<float>(top);
        min[static_cast<std::size_t>(i)] = -lo;
      }
      const float d = as_fp16(*std::max_element(scale.begin(), scale.end()) / parts);
      const float dmin = as_fp16(*std::max_element(min.begin(), min.end()) / parts);
      std::array<int, 16> sc{};
      std::array<int, 16> mn{};
      for (int i = 0; i < n_sub; ++i) {
        sc[static_cast<std::size_t>(i)] = level(scale[static_cast<std::size_t>(i)], d, 0, static_cast<int>(parts));
        mn[static_cast<std::size_t>(i)] = level(min[static_cast<std::size_t>(i)], dmin, 0, static_cast<int>(parts));
      }
      for (int e = 0; e < 256; ++e) {
        const std::size_t i = static_cast<std::size_t>(e / sub);
        q[e] = level(x[e] + dmin * static_cast<float>(mn[i]), d * static_cast<float>(sc[i]), 0, top);
      }
      if (type == GgmlType::Q2_K) return pack_q2_k(d, dmin, sc, mn, q, values);
      std::array<int, 8> sc8{};
      std::array<int, 8> mn8{};
      std::copy_n(sc.begin(), 8, sc8.begin());
      std::copy_n(mn.begin(), 8, mn8.begin());
      return pack_q4_q5_k(type == GgmlType::Q5_K, d, dmin, sc8, mn8, q, values);
    }
    case GgmlType::Q3_K:
    case GgmlType::Q6_K: {
      // Sixteen sub-blocks of 16 with a signed scale: x ≈ scale·q.
      const bool six = type == GgmlType::Q6_K;
      const int half = six ? 32 : 4;
      const int parts = six ? 127 : 31;
      std::array<float, 16> scale{};
      for (int i = 0; i < 16; ++i)
        scale[static_cast<std::size_t>(i)] = signed_max(x + 16 * i, 16) / static_cast<float>(-half);
      const float d = as_fp16(signed_max(scale.data(), 16) / static_cast<float>(parts));
      std::array<int, 16> sc{};
      for (int i = 0; i < 16; ++i)
        sc[static_cast<std::size_t>(i)] = level(scale[static_cast<std::size_t>(i)], d, -parts - 1, parts);
      for (int e = 0; e < 256; ++e)
        q[e] = level(x[e], d * static_cast<float>(sc[static_cast<std::size_t>(e / 16)]), -half, half - 1);
      return six ? pack_q6_k(d, sc, q, values) : pack_q3_k(d, sc, q, values);
    }
    default: throw std::invalid_argument("no test quantiser for this type");
  }
}

}  // namespace packing_detail

// Whole blocks of `type` for `x` (a multiple of the block size); x becomes what they stand for.
inline std::vector<std::uint8_t> quantise(GgmlType type, std::vector<float>& x) {
  const std::size_t block = type == GgmlType::Q2_K || type == GgmlType::Q3_K || type == GgmlType::Q4_K ||
                                    type == GgmlType::Q5_K || type == GgmlType::Q6_K
                                ? 256
                                : 32;
  if (x.size() % block != 0) throw std::invalid_argument("quantise: not whole blocks");
  std::vector<std::uint8_t> bytes;
  std::vector<float> values;
  for (std::size_t b = 0; b < x.size(); b += block) {
    const auto packed = packing_detail::quantise_block(type, x.data() + b, values);
    bytes.insert(bytes.end(), packed.begin(), packed.end());
  }
  x = std::move(values);
  return bytes;
}

}  // namespace saycan::lm::test
