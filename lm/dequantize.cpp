#include "lm/dequantize.hpp"

#include <array>
#include <cstring>

#include "lm/gguf_error.hpp"
#include "lm/half_float.hpp"

namespace saycan::lm {

namespace {

constexpr std::array kSupported{GgmlType::F32, GgmlType::F16, GgmlType::BF16,
                                GgmlType::Q8_0, GgmlType::Q4_0, GgmlType::Q4_K};

std::uint16_t load_u16(const std::byte* p) {
  std::uint16_t value;
  std::memcpy(&value, p, sizeof value);
  return value;
}

std::uint8_t u8(std::byte b) { return std::to_integer<std::uint8_t>(b); }

void dequantize_f32(const std::byte* src, float* dst, std::size_t n) { std::memcpy(dst, src, n * sizeof(float)); }

void dequantize_f16(const std::byte* src, float* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = fp16_to_float(load_u16(src + 2 * i));
}

void dequantize_bf16(const std::byte* src, float* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) dst[i] = bf16_to_float(load_u16(src + 2 * i));
}

void dequantize_q8_0(const std::byte* src, float* dst, std::size_t n_blocks) {
  for (std::size_t b = 0; b < n_blocks; ++b, src += 34, dst += kQK8_0) {
    const float d = fp16_to_float(load_u16(src));
    for (std::uint32_t j = 0; j < kQK8_0; ++j) dst[j] = static_cast<float>(static_cast<std::int8_t>(u8(src[2 + j]))) * d;
  }
}

void dequantize_q4_0(const std::byte* src, float* dst, std::size_t n_blocks) {
  for (std::size_t b = 0; b < n_blocks; ++b, src += 18, dst += kQK4_0) {
    const float d = fp16_to_float(load_u16(src));
    for (std::uint32_t j = 0; j < kQK4_0 / 2; ++j) {
      const std::uint8_t q = u8(src[2 + j]);
      dst[j] = static_cast<float>((q & 0x0f) - 8) * d;
      dst[j + kQK4_0 / 2] = static_cast<float>((q >> 4) - 8) * d;
    }
  }
}

// The 12 scale bytes pack eight 6-bit (scale, min) pairs: pairs 0..3 in the low 6 bits of
// bytes 0..7; pairs 4..7 split into nibbles of bytes 8..11 and the top 2 bits of bytes 0..7.
void q4_k_scale_min(int j, const std::uint8_t* q, std::uint8_t& scale, std::uint8_t& min) {
  if (j < 4) {
    scale = q[j] & 63;
    min = q[j + 4] & 63;
  } else {
    scale = static_cast<std::uint8_t>((q[j + 4] & 0x0f) | ((q[j - 4] >> 6) << 4));
    min = static_cast<std::uint8_t>((q[j + 4] >> 4) | ((q[j] >> 6) << 4));
  }
}

void dequantize_q4_k(const std::byte* src, float* dst, std::size_t n_blocks) {
  for (std::size_t b = 0; b < n_blocks; ++b, src += 144) {
    const float d = fp16_to_float(load_u16(src));
    const float dmin = fp16_to_float(load_u16(src + 2));
    std::uint8_t scales[12];
    std::memcpy(scales, src + 4, sizeof scales);
    const std::byte* q = src + 16;
    int is = 0;
    for (std::uint32_t j = 0; j < kQK_K; j += 64, q += 32, is += 2) {
      std::uint8_t sc = 0;
      std::uint8_t m = 0;
      q4_k_scale_min(is, scales, sc, m);
      const float d1 = d * sc;
      const float m1 = dmin * m;
      q4_k_scale_min(is + 1, scales, sc, m);
      const float d2 = d * sc;
      const float m2 = dmin * m;
      for (int l = 0; l < 32; ++l) *dst++ = d1 * static_cast<float>(u8(q[l]) & 0x0f) - m1;
      for (int l = 0; l < 32; ++l) *dst++ = d2 * static_cast<float>(u8(q[l]) >> 4) - m2;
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
                    " elements: not a whole number of " + std::to_string(traits.block_size) +
                    "-element blocks");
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
    case GgmlType::Q4_0: dequantize_q4_0(src.data(), dst.data(), n_blocks); break;
    case GgmlType::Q4_K: dequantize_q4_k(src.data(), dst.data(), n_blocks); break;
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
      throw GgufError("row " + std::to_string(row) + " out of range (" + std::to_string(tensor.n_rows()) +
                      " rows)");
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
