#pragma once
// Products of quantised weights and quantised activations in integers, as ggml's
// ggml_vec_dot_* compute them (internal to lm/). Every weight type is read as one scheme:
// super-blocks of `super_block` weights cut into sub-blocks of `sub_block`, each weight an
// unsigned integer u; and the activations as ggml's q8_0, q8_1 or q8_K blocks (int8 a, float
// scale da). For one weight row and one activation row, a super-block contributes
//
//   S_j = Σ u·a over sub-block j                     (exact, int32)
//   I   = Σ_j sc_j·S_j − Σ_j c_j·b_j                  (b_j = Σ a over sub-block j)
//   acc = fma(float(I), dw·da, acc)
//   acc = fma(float(M), −(dmin·da), acc)              mins kept apart (q2_K, q4_K, q5_K): M = Σ_j c_j·b_j
//   acc = fma(m, s, acc)                              q4_1, q5_1: the block's min and q8_1's s
//
// with sc_j = 1 and c_j = offset for the types of 32, c_j = offset·sc_j for the K-quants
// centred on zero (q3_K, q6_K). The super-blocks are summed in order, so every kernel, scalar or
// vector, gives the same bits. This header holds plain data only: it is included by the
// translation units compiled for AVX2 and AVX-512, which must define no function that a
// plain x86-64 unit could share.
#include <cstddef>
#include <cstdint>

namespace saycan::lm::integer {

// Weight rows interleaved per packed group: the lanes of a 512-bit vector.
inline constexpr std::size_t kGroupRows = 16;

enum class Activations : std::uint8_t { Q8_0, Q8_1, Q8_K };

enum class Correction : std::uint8_t {
  Offset,      // types of 32 centred on zero: I −= offset·b
  BlockMin,    // q4_1, q5_1: acc += m·s
  Centred,     // q3_K, q6_K: I −= Σ c_j·b_j
  SubBlockMin  // q2_K, q4_K, q5_K: acc −= dmin·da·Σ c_j·b_j
};

struct Format {
  Activations activations = Activations::Q8_0;
  Correction correction = Correction::Offset;
  std::uint32_t super_block = 32;
  std::uint32_t sub_block = 32;
  std::uint32_t sub_blocks = 1;  // per super-block; more than one: each has its own sc_j
  std::int32_t offset = 0;       // Offset: subtracted from every u
  // The types whose u reach 128 (q8_0, iq4_nl), which AVX2's 16-bit pair products could not
  // hold; its kernel takes them as signed u − 128 instead.
  bool wide = false;
};

// One group of kGroupRows weight rows, packed (weight_packing.hpp). Per super-block:
//   u      super_block / 4 runs of 64 bytes: row r's weights 4k .. 4k + 3 at bytes 4r .. 4r + 3
//   d      kGroupRows floats
//   m      kGroupRows floats: dmin (SubBlockMin) or the block's min (BlockMin)
//   sc     sub_blocks × kGroupRows int32 (scaled formats)
//   c      sub_blocks / 2 × kGroupRows pairs of int16: (c_2p, c_2p+1) for each row (K-quants)
struct PackedGroup {
  const std::uint8_t* u = nullptr;
  const float* d = nullptr;
  const float* m = nullptr;
  const std::int32_t* sc = nullptr;
  const std::int16_t* c = nullptr;
};

// Activation rows quantised for a format (activation_quantizer.hpp), row i at i × the stride.
struct QuantizedRows {
  const std::int8_t* q = nullptr;       // cols per row
  const float* d = nullptr;             // a super-block's da
  const float* s = nullptr;             // q8_1: fp16(da·Σa) per block
  const std::int32_t* b = nullptr;      // Offset: Σa per block
  const std::int16_t* bsums = nullptr;  // K-quants: Σa per sub-block of the weight's format
  std::size_t cols = 0;
  std::size_t super_blocks = 0;  // per row; d, s and b have this stride, bsums sub_blocks × it
};

// y[t · ldy + r] = row r of the group (r < rows) · activation row t, for t in [t0, t1).
using Kernel = void (*)(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0,
                        std::size_t t1, std::size_t rows, float* y, std::size_t ldy);

void multiply_scalar(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t t1,
                     std::size_t rows, float* y, std::size_t ldy);
void multiply_avx2(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t t1,
                   std::size_t rows, float* y, std::size_t ldy);
void multiply_avx512(const Format& format, const PackedGroup& w, const QuantizedRows& x, std::size_t t0, std::size_t t1,
                     std::size_t rows, float* y, std::size_t ldy);

}  // namespace saycan::lm::integer
