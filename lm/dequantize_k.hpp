#pragma once
// The K-quants' super-blocks of 256 weights to float (internal to lm/; dequantize.hpp is the
// interface). Layouts, in ggml-common.h's field order:
//   q2_K  scales[16] (low nibble scale, high nibble min, per 16 weights), qs[64] (2 bits),
//         fp16 d, fp16 dmin;                             x = d·scale·q − dmin·min
//   q3_K  hmask[32] (third bits), qs[64] (low 2 bits), scales[12] (sixteen 6-bit, −32),
//         fp16 d;                                         x = d·scale·(q − 4·(1 − high bit))
//   q4_K  fp16 d, fp16 dmin, scales[12] (eight 6-bit scale/min pairs per 32), qs[128];
//                                                         x = d·scale·q − dmin·min
//   q5_K  as q4_K with qh[32] (fifth bits) before qs;    x = d·scale·q − dmin·min
//   q6_K  ql[128] (low 4 bits), qh[64] (high 2 bits), int8 scales[16] (per 16), fp16 d;
//                                                         x = d·scale·(q − 32)
#include <cstddef>

namespace saycan::lm {

void dequantize_q2_k(const std::byte* src, float* dst, std::size_t n_blocks);
void dequantize_q3_k(const std::byte* src, float* dst, std::size_t n_blocks);
void dequantize_q4_k(const std::byte* src, float* dst, std::size_t n_blocks);
void dequantize_q5_k(const std::byte* src, float* dst, std::size_t n_blocks);
void dequantize_q6_k(const std::byte* src, float* dst, std::size_t n_blocks);

}  // namespace saycan::lm
