#pragma once
// Tensor data to float, as ggml's reference (scalar) dequantisation computes it.
// The blocks of 32 weights, as in ggml-common.h:
//   q8_0    fp16 d, int8 q[32]                                   x = d·q
//   q4_0    fp16 d, 16 bytes of nibbles                           x = d·(q − 8)
//   q4_1    fp16 d, fp16 m, 16 bytes of nibbles                   x = d·q + m
//   q5_0    fp16 d, 32 fifth bits, 16 bytes of nibbles            x = d·(q − 16)
//   q5_1    fp16 d, fp16 m, 32 fifth bits, 16 bytes of nibbles    x = d·q + m
//   iq4_nl  fp16 d, 16 bytes of nibbles indexing 16 fixed levels  x = d·level[q]
// byte j's low nibble is weight j, its high nibble weight j + 16. The K-quants' super-blocks
// of 256 (q2_K .. q6_K) are described in dequantize_k.hpp.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lm/ggml_type.hpp"
#include "lm/gguf_tensor.hpp"

namespace saycan::lm {

bool can_dequantize(GgmlType type);
std::span<const GgmlType> dequantizable_types();
// "f32, f16, bf16, q8_0, q4_0, q4_1, q5_0, q5_1, iq4_nl, q2_K, q3_K, q4_K, q5_K, q6_K"
std::string dequantizable_type_names();

// Dequantises dst.size() elements from src, which must hold exactly that many of `type`
// (whole blocks). Throws GgufError for an unsupported type or mismatched sizes.
void dequantize(GgmlType type, std::span<const std::byte> src, std::span<float> dst);

// The whole tensor, rows in order (dims[0] elements each).
std::vector<float> dequantize(const GgufTensor& tensor);
// One row: dims[0] elements starting at element row × dims[0]; dst.size() must be dims[0].
void dequantize_row(const GgufTensor& tensor, std::uint64_t row, std::span<float> dst);
std::vector<float> dequantize_row(const GgufTensor& tensor, std::uint64_t row);

}  // namespace saycan::lm
