#pragma once
// The weight matrix of a linear layer as GGUF stores it: rows() rows of cols() weights (ggml
// dims [cols, rows]), each row a whole number of blocks of its type. Quantised weights stay
// quantised in memory. Their products run in integers, as llama.cpp's do: the activations
// quantised to 8 bits once per product, a group of 16 rows repacked at a time into a
// per-thread buffer and used by every token of the batch (integer_kernels.hpp). f16 and bf16
// are dequantised a panel of rows at a time into a per-thread buffer (on the models measured
// that is 12% of a scoring step for f16) and multiplied in f32; f32 weights are used in place.
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "lm/ggml_type.hpp"
#include "lm/gguf_tensor.hpp"
#include "lm/integer_kernels.hpp"
#include "lm/thread_pool.hpp"

namespace saycan::lm {

class WeightMatrix {
 public:
  WeightMatrix() = default;
  // Views the tensor's bytes, which must outlive the matrix (they live in the mapped file).
  // Throws LmError naming `source` and the tensor if its type cannot be dequantised or its
  // rows are not whole blocks.
  static WeightMatrix view(const GgufTensor& tensor, std::string_view source);

  // Rows [first, first + count) of this matrix, viewing the same bytes: the parts of a fused
  // tensor (phi3's attn_qkv and ffn_up), which multiply alike whole or in parts.
  WeightMatrix row_range(std::size_t first, std::size_t count) const;

  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  GgmlType type() const { return type_; }

  // y = x · Wᵀ: x is n × cols(), y is n × rows(), both row-major. Panels of rows run in
  // parallel on the pool.
  void multiply(const float* x, std::size_t n, float* y, ThreadPool& pool) const;
  // Row i as floats (an embedding lookup); dst holds cols() floats.
  void row(std::size_t i, float* dst) const;

 private:
  void multiply_integer(const integer::Format& format, const float* x, std::size_t n, float* y, ThreadPool& pool) const;

  GgmlType type_ = GgmlType::F32;
  std::span<const std::byte> data_;
  std::size_t rows_ = 0;
  std::size_t cols_ = 0;
  std::size_t row_bytes_ = 0;
  const float* f32_ = nullptr;  // the weights in place, when they are f32
};

}  // namespace saycan::lm
