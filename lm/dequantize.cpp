#include "lm/dequantize.hpp"

#include <array>
#include <cstring>

#include "lm/dequantize_k.hpp"
#include "lm/gguf_error.hpp"
#include "lm/half_float.hpp"
#include "lm/quant_blocks.hpp"

namespace saycan::lm {

namespace {

using quant::load_fp16;
using quant::load_u16;
using quant::load_u32;
using quant::u8;

constexpr std::array kSupported{GgmlType::F32,  GgmlType::F16,  GgmlType::BF16, GgmlType::Q8_0,   GgmlType::Q4_0,
                                GgmlType::Q4_1, GgmlType::Q5_0, GgmlType::Q5_1, GgmlType::IQ4_NL, GgmlType::Q2_K,
                                GgmlType::Q3_K, GgmlType::Q4_K, GgmlType::Q5_K, GgmlType::Q6_K};

constexpr std::size_t kQK = 32;  // weights in a block of the 32-weight types

void dequantize_f32(const std::byte* src, float* dst, std::size_t n) { std::memcpy(dst, src, n * sizeof(float)); }

void dequantize_f16(const std::byte* src, float* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = fp16_to_float(load_u16(src + 2 * i));
}

void dequantize_bf16(const std::byte* src, float* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = bf16_to_float(load_u16(src + 2 * i));
}

void dequantize_q8_0(const std::byte* src, float* dst, std::size_t n_blocks) {
  for (std::size_t b = 0; b < n_blocks; ++b, src += 34, dst += kQK) {
    const float d = load_fp16(src);
    for (std::size_t j = 0; j < kQK; ++j) dst[j] = static_cast<float>(static_cast<std::int8_t>(u8(src[2 + j]))) * d;
  }
}

// The 4- and 5-bit types of 32: byte j's low nibble is weight j, its high nibble weight
// j + 16; q5's fifth bits are bit j of a 32-bit word. `offset` is 8 (q4_0) or 16 (q5_0) for
// the types centred on zero, 0 for those with a min (q4_1, q5_1).
template <bool kHasMin, bool kFiveBits> void dequantize_q4_q5(const std::byte* src, float* dst, std::size_t n_blocks) {
  constexpr std::size_t kBlockBytes = 2 + (kHasMin ? 2 : 0) + (kFiveBits ? 4 : 0) + kQK / 2;
  constexpr int kOffset = kHasMin ? 0 : (kFiveBits ? 16 : 8);
  for (std::size_t b = 0; b < n_blocks; ++b, src += kBlockBytes, dst += kQK) {
    const float d = load_fp16(src);
    const float m = kHasMin ? load_fp16(src + 2) : 0.0f;
    const std::byte* p = src + 2 + (kHasMin ? 2 : 0);
    const std::uint32_t qh = kFiveBits ? load_u32(p) : 0;
    const std::byte* qs = p + (kFiveBits ? 4 : 0);
    for (std::size_t j = 0; j < kQK / 2; ++j) {
      const int h0 = kFiveBits ? static_cast<int>((qh >> j) & 1) << 4 : 0;
      const int h1 = kFiveBits ? static_cast<int>((qh >> (j + 16)) & 1) << 4 : 0;
      const int x0 = ((u8(qs[j]) & 0x0f) | h0) - kOffset;
      const int x1 = ((u8(qs[j]) >> 4) | h1) - kOffset;
      if constexpr (kHasMin) {
        dst[j] = static_cast<float>(x0) * d + m;
        dst[j + kQK / 2] = static_cast<float>(x1) * d + m;
      } else {
        dst[j] = static_cast<float>(x0) * d;
        dst[j + kQK / 2] = static_cast<float>(x1) * d;
      }
    }
  }
}

void dequantize_iq4_nl(const std::byte* src, float* dst, std::size_t n_blocks) {
  for (std::size_t b = 0; b < n_blocks; ++b, src += 18, dst += kQK) {
    const float d = load_fp16(src);
    for (std::size_t j = 0; j < kQK / 2; ++j) {
      const std::uint8_t q = u8(src[2 + j]);
      dst[j] = d * static_cast<float>(quant::kIq4nlLevels[q & 0x0f]);
      dst[j + kQK / 2] = d * static_cast<float>(quant::kIq4nlLevels[q >> 4]);
    }
  }
}

}  // namespace

bool can_dequantize(GgmlType type) {
  for (GgmlType supported : kSupported) {
    if (supported == type) return true;
  }
  return false;
}

std::span<const GgmlType> dequantizable_types() { return kSupported; }

std::string dequantizable_type_names() {
  std::string names;
  for (GgmlType type : kSupported) {
    if (!names.empty()) names += ", ";
    names += ggml_type_name(type);
  }
  return names;
}

void dequantize(GgmlType type, std::span<const std::byte> src, std::span<float> dst) {
  if (!can_dequantize(type)) {
    throw GgufError("cannot dequantise tensor type " + std::string(ggml_type_name(type)) +
                    " (supported: " + dequantizable_type_names() + ")");
  }
  const GgmlTypeTraits& traits = ggml_type_traits(type);
  if (dst.size() % traits.block_size != 0) {
    throw GgufError("cannot dequantise " + std::to_string(dst.size()) + " " + std::string(traits.name) +
                    " elements: not a whole number of " + std::to_string(traits.block_size) + "-element blocks");
  }
  const std::size_t n_blocks = dst.size() / traits.block_size;
  if (src.size() / traits.bytes_per_block != n_blocks || src.size() % traits.bytes_per_block != 0) {
    throw GgufError("cannot dequantise " + std::to_string(dst.size()) + " " + std::string(traits.name) +
                    " elements from " + std::to_string(src.size()) + " bytes (need " +
                    std::to_string(n_blocks * traits.bytes_per_block) + ")");
  }
  if (dst.empty()) return;  // an empty span's data() may be null, which memcpy must not see
  switch (type) {
    case GgmlType::F32: dequantize_f32(src.data(), dst.data(), dst.size()); break;
    case GgmlType::F16: dequantize_f16(src.data(), dst.data(), dst.size()); break;
    case GgmlType::BF16: dequantize_bf16(src.data(), dst.data(), dst.size()); break;
    case GgmlType::Q8_0: dequantize_q8_0(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q4_0: dequantize_q4_q5<false, false>(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q4_1: dequantize_q4_q5<true, false>(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q5_0: dequantize_q4_q5<false, true>(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q5_1: dequantize_q4_q5<true, true>(src.data(), dst.data(), n_blocks); break;
    case GgmlType::IQ4_NL: dequantize_iq4_nl(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q2_K: dequantize_q2_k(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q3_K: dequantize_q3_k(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q4_K: dequantize_q4_k(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q5_K: dequantize_q5_k(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q6_K: dequantize_q6_k(src.data(), dst.data(), n_blocks); break;
    default: break;  // excluded by can_dequantize
  }
}

namespace {

// Tensor-level errors carry the tensor's name in front of the low-level reason.
template <class F> void with_tensor_name(const GgufTensor& tensor, F&& body) {
  try {
    body();
  } catch (const GgufError& error) {
    throw GgufError("tensor '" + std::string(tensor.name) + "': " + error.what());
  }
}

}  // namespace

std::vector<float> dequantize(const GgufTensor& tensor) {
  std::vector<float> values;
  with_tensor_name(tensor, [&] {
    if (!can_dequantize(tensor.type)) dequantize(tensor.type, {}, {});
    values.resize(tensor.n_elements);
    dequantize(tensor.type, tensor.data, values);
  });
  return values;
}

void dequantize_row(const GgufTensor& tensor, std::uint64_t row, std::span<float> dst) {
  with_tensor_name(tensor, [&] {
    if (row >= tensor.n_rows()) {
      throw GgufError("row " + std::to_string(row) + " out of range (" + std::to_string(tensor.n_rows()) + " rows)");
    }
    if (dst.size() != tensor.row_length()) {
      throw GgufError("row buffer holds " + std::to_string(dst.size()) + " floats, a row has " +
                      std::to_string(tensor.row_length()));
    }
    const std::uint64_t row_bytes = tensor.row_bytes();
    dequantize(tensor.type, tensor.data.subspan(row * row_bytes, row_bytes), dst);
  });
}

std::vector<float> dequantize_row(const GgufTensor& tensor, std::uint64_t row) {
  std::vector<float> values;
  with_tensor_name(tensor, [&] {
    if (!can_dequantize(tensor.type)) dequantize(tensor.type, {}, {});
    if (row < tensor.n_rows()) values.resize(tensor.row_length());
  });
  dequantize_row(tensor, row, values);
  return values;
}

}  // namespace saycan::lm
