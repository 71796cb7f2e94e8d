#include "lm/weight_packing.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "lm/quant_blocks.hpp"

namespace saycan::lm {

namespace {

using integer::Activations;
using integer::Correction;
using integer::Format;
using integer::kGroupRows;
using quant::load_fp16;
using quant::load_u32;
using quant::u8;

constexpr Format legacy(Activations activations, Correction correction, std::int32_t offset, bool wide = false) {
  Format f;
  f.activations = activations;
  f.correction = correction;
  f.offset = offset;
  f.wide = wide;
  return f;
}

constexpr Format k_quant(Correction correction, std::uint32_t sub_block) {
  Format f;
  f.activations = Activations::Q8_K;
  f.correction = correction;
  f.super_block = kQK_K;
  f.sub_block = sub_block;
  f.sub_blocks = kQK_K / sub_block;
  return f;
}

// One super-block of one row in the scheme's terms: its u in order, d, m, and per sub-block
// sc_j and c_j.
struct Unpacked {
  std::uint8_t u[kQK_K];
  float d = 0.0f;
  float m = 0.0f;
  std::int32_t sc[16];
  std::int16_t c[16];
};

// The 32-weight types: byte j's low nibble is weight j, its high nibble weight j + 16; q5's
// fifth bits are bit j of a 32-bit word.
template <bool kHasMin, bool kFiveBits> void unpack_q4_q5(const std::byte* src, Unpacked& out) {
  out.d = load_fp16(src);
  if constexpr (kHasMin) out.m = load_fp16(src + 2);
  const std::byte* p = src + (kHasMin ? 4 : 2);
  const std::byte* qs = p + (kFiveBits ? 4 : 0);
  // Loops of one kind of step each, which the compiler turns into vector code.
  for (int j = 0; j < 16; ++j) out.u[j] = u8(qs[j]) & 0x0f;
  for (int j = 0; j < 16; ++j) out.u[j + 16] = u8(qs[j]) >> 4;
  if constexpr (kFiveBits) {
    const std::uint32_t qh = load_u32(p);
    for (int j = 0; j < 32; ++j) out.u[j] = static_cast<std::uint8_t>(out.u[j] | (((qh >> j) & 1) << 4));
  }
}

void unpack_q8_0(const std::byte* src, Unpacked& out) {
  out.d = load_fp16(src);
  for (int j = 0; j < 32; ++j) out.u[j] = static_cast<std::uint8_t>(u8(src[2 + j]) ^ 0x80);
}

void unpack_iq4_nl(const std::byte* src, Unpacked& out) {
  out.d = load_fp16(src);
  for (int j = 0; j < 16; ++j) {
    out.u[j] = static_cast<std::uint8_t>(quant::kIq4nlLevels[u8(src[2 + j]) & 0x0f] + 128);
    out.u[j + 16] = static_cast<std::uint8_t>(quant::kIq4nlLevels[u8(src[2 + j]) >> 4] + 128);
  }
}

// The weight orders are dequantize_k.cpp's.
void unpack_q2_k(const std::byte* src, Unpacked& out) {
  out.d = load_fp16(src + 80);
  out.m = load_fp16(src + 82);
  int is = 0;
  std::uint8_t* u = out.u;
  for (int half = 0; half < 2; ++half) {
    const std::byte* q = src + 16 + 32 * half;
    for (int shift = 0; shift < 8; shift += 2) {
      for (int part = 0; part < 2; ++part, ++is) {
        const std::uint8_t sc = u8(src[is]);
        out.sc[is] = sc & 0x0f;
        out.c[is] = static_cast<std::int16_t>(sc >> 4);
        for (int l = 0; l < 16; ++l) *u++ = static_cast<std::uint8_t>((u8(q[16 * part + l]) >> shift) & 3);
      }
    }
  }
}

// u = low + 4·high, the weight u − 4.
void unpack_q3_k(const std::byte* src, Unpacked& out) {
  const std::byte* hmask = src;
  std::uint8_t scales[12];
  std::memcpy(scales, src + 96, sizeof scales);
  out.d = load_fp16(src + 108);
  int is = 0;
  int bit = 0;
  std::uint8_t* u = out.u;
  for (int half = 0; half < 2; ++half) {
    const std::byte* q = src + 32 + 32 * half;
    for (int shift = 0; shift < 8; shift += 2, ++bit) {
      for (int part = 0; part < 2; ++part, ++is) {
        out.sc[is] = quant::q3_k_scale(is, scales);
        out.c[is] = static_cast<std::int16_t>(4 * out.sc[is]);
        for (int l = 16 * part; l < 16 * part + 16; ++l) {
          *u++ = static_cast<std::uint8_t>(((u8(q[l]) >> shift) & 3) | (((u8(hmask[l]) >> bit) & 1) << 2));
        }
      }
    }
  }
}

template <bool kFiveBits> void unpack_q4_q5_k(const std::byte* src, Unpacked& out) {
  out.d = load_fp16(src);
  out.m = load_fp16(src + 2);
  std::uint8_t scales[12];
  std::memcpy(scales, src + 4, sizeof scales);
  for (int j = 0; j < 8; ++j) {
    std::uint8_t sc = 0;
    std::uint8_t m = 0;
    quant::k_scale_min(j, scales, sc, m);
    out.sc[j] = sc;
    out.c[j] = m;
  }
  const std::byte* qh = src + 16;
  const std::byte* q = src + (kFiveBits ? 48 : 16);
  // Sub-blocks 2i and 2i + 1 are the low and the high nibbles of the same 32 bytes; their fifth
  // bits are bits 2i and 2i + 1 of qh.
  for (int i = 0; i < 4; ++i, q += 32) {
    std::uint8_t* u = out.u + 64 * i;
    for (int l = 0; l < 32; ++l) u[l] = u8(q[l]) & 0x0f;
    for (int l = 0; l < 32; ++l) u[l + 32] = u8(q[l]) >> 4;
    if constexpr (kFiveBits) {
      for (int l = 0; l < 32; ++l) u[l] = static_cast<std::uint8_t>(u[l] | (((u8(qh[l]) >> (2 * i)) & 1) << 4));
      for (int l = 0; l < 32; ++l) {
        u[l + 32] = static_cast<std::uint8_t>(u[l + 32] | (((u8(qh[l]) >> (2 * i + 1)) & 1) << 4));
      }
    }
  }
}

// u is the 6-bit value, the weight u − 32; sub-block j of 16 has the signed scale byte j.
void unpack_q6_k(const std::byte* src, Unpacked& out) {
  out.d = load_fp16(src + 208);
  for (int j = 0; j < 16; ++j) {
    out.sc[j] = static_cast<std::int8_t>(u8(src[192 + j]));
    out.c[j] = static_cast<std::int16_t>(32 * out.sc[j]);
  }
  for (int half = 0; half < 2; ++half) {
    const std::byte* ql = src + 64 * half;
    const std::byte* qh = src + 128 + 32 * half;
    std::uint8_t* u = out.u + 128 * half;
    for (int l = 0; l < 32; ++l) {
      const std::uint8_t h = u8(qh[l]);
      u[l] = static_cast<std::uint8_t>((u8(ql[l]) & 0x0f) | ((h & 3) << 4));
      u[l + 32] = static_cast<std::uint8_t>((u8(ql[l + 32]) & 0x0f) | (((h >> 2) & 3) << 4));
      u[l + 64] = static_cast<std::uint8_t>((u8(ql[l]) >> 4) | (((h >> 4) & 3) << 4));
      u[l + 96] = static_cast<std::uint8_t>((u8(ql[l + 32]) >> 4) | (((h >> 6) & 3) << 4));
    }
  }
}

void unpack(GgmlType type, const std::byte* src, Unpacked& out) {
  switch (type) {
    case GgmlType::Q8_0: unpack_q8_0(src, out); break;
    case GgmlType::Q4_0: unpack_q4_q5<false, false>(src, out); break;
    case GgmlType::Q4_1: unpack_q4_q5<true, false>(src, out); break;
    case GgmlType::Q5_0: unpack_q4_q5<false, true>(src, out); break;
    case GgmlType::Q5_1: unpack_q4_q5<true, true>(src, out); break;
    case GgmlType::IQ4_NL: unpack_iq4_nl(src, out); break;
    case GgmlType::Q2_K: unpack_q2_k(src, out); break;
    case GgmlType::Q3_K: unpack_q3_k(src, out); break;
    case GgmlType::Q4_K: unpack_q4_q5_k<false>(src, out); break;
    case GgmlType::Q5_K: unpack_q4_q5_k<true>(src, out); break;
    case GgmlType::Q6_K: unpack_q6_k(src, out); break;
    default: break;  // excluded by integer_format
  }
}

std::size_t round_up_64(std::size_t n) { return (n + 63) / 64 * 64; }

}  // namespace

std::optional<Format> integer_format(GgmlType type) {
  switch (type) {
    case GgmlType::Q8_0: return legacy(Activations::Q8_0, Correction::Offset, 128, true);
    case GgmlType::Q4_0: return legacy(Activations::Q8_0, Correction::Offset, 8);
    case GgmlType::Q5_0: return legacy(Activations::Q8_0, Correction::Offset, 16);
    case GgmlType::IQ4_NL: return legacy(Activations::Q8_0, Correction::Offset, 128, true);
    case GgmlType::Q4_1: return legacy(Activations::Q8_1, Correction::BlockMin, 0);
    case GgmlType::Q5_1: return legacy(Activations::Q8_1, Correction::BlockMin, 0);
    case GgmlType::Q2_K: return k_quant(Correction::SubBlockMin, 16);
    case GgmlType::Q3_K: return k_quant(Correction::Centred, 16);
    case GgmlType::Q4_K: return k_quant(Correction::SubBlockMin, 32);
    case GgmlType::Q5_K: return k_quant(Correction::SubBlockMin, 32);
    case GgmlType::Q6_K: return k_quant(Correction::Centred, 16);
    default: return std::nullopt;
  }
}

integer::PackedGroup pack_group(GgmlType type, const Format& format, const std::byte* data, std::size_t row_bytes,
                                std::size_t rows, std::size_t cols, ByteBuffer& buffer) {
  const std::size_t n_sb = cols / format.super_block;
  const std::size_t n_sub = format.sub_blocks;
  const bool scaled = n_sub > 1;
  const std::size_t u_bytes = round_up_64(n_sb * format.super_block * kGroupRows);
  const std::size_t f_bytes = round_up_64(n_sb * kGroupRows * sizeof(float));
  const std::size_t sc_bytes = scaled ? round_up_64(n_sb * n_sub * kGroupRows * sizeof(std::int32_t)) : 0;
  const std::size_t c_bytes = scaled ? round_up_64(n_sb * n_sub * kGroupRows * sizeof(std::int16_t)) : 0;
  buffer.resize(u_bytes + 2 * f_bytes + sc_bytes + c_bytes);
  std::uint8_t* base = buffer.data();
  std::uint8_t* u = base;
  auto* d = reinterpret_cast<float*>(base + u_bytes);
  auto* m = reinterpret_cast<float*>(base + u_bytes + f_bytes);
  auto* sc = reinterpret_cast<std::int32_t*>(base + u_bytes + 2 * f_bytes);
  auto* c = reinterpret_cast<std::int16_t*>(base + u_bytes + 2 * f_bytes + sc_bytes);
  if (rows < kGroupRows) std::fill(buffer.begin(), buffer.end(), std::uint8_t{0});

  const std::size_t block_bytes = ggml_type_traits(type).bytes_per_block;
  const std::size_t runs = format.super_block / 4;
  Unpacked block;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::byte* row = data + r * row_bytes;
    for (std::size_t sb = 0; sb < n_sb; ++sb) {
      unpack(type, row + sb * block_bytes, block);
      std::uint8_t* ub = u + sb * format.super_block * kGroupRows + 4 * r;
      for (std::size_t k = 0; k < runs; ++k) std::memcpy(ub + 64 * k, block.u + 4 * k, 4);
      d[sb * kGroupRows + r] = block.d;
      m[sb * kGroupRows + r] = block.m;
      if (scaled) {
        for (std::size_t j = 0; j < n_sub; ++j) {
          sc[(sb * n_sub + j) * kGroupRows + r] = block.sc[j];
          c[sb * n_sub * kGroupRows + (j / 2) * 2 * kGroupRows + 2 * r + j % 2] = block.c[j];
        }
      }
    }
  }
  return {.u = u, .d = d, .m = m, .sc = scaled ? sc : nullptr, .c = scaled ? c : nullptr};
}

}  // namespace saycan::lm
