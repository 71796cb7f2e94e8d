#pragma once
// Tensor data to float, bit-exact with ggml's reference (scalar) dequantisation.
// Block layouts, as in ggml-common.h:
//   Q8_0: fp16 d, int8 q[32]                      x = d·q
//   Q4_0: fp16 d, 16 bytes, low nibbles = 0..15,  x = d·(q − 8)
//         high nibbles = 16..31
//   Q4_K: 256 weights = 8 sub-blocks of 32; fp16 d, fp16 dmin, 12 bytes of 6-bit
//         (scale, min) pairs, 128 bytes of nibbles; x = d·scale·q − dmin·min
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
// "f32, f16, bf16, q8_0, q4_0, q4_K"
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
