#include "lm/weight_matrix.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "lm/activation_quantizer.hpp"
#include "lm/dequantize.hpp"
#include "lm/eigen.hpp"
#include "lm/kernel_choice.hpp"
#include "lm/lm_error.hpp"
#include "lm/weight_packing.hpp"

namespace saycan::lm {

namespace {

// A dequantised panel stays within a core's L2 cache next to the activations it multiplies.
constexpr std::size_t kPanelFloats = 32 * 1024;
// Panels per thread, so that a thread slowed by other work hands the rest over.
constexpr std::size_t kPanelsPerThread = 2;
constexpr std::size_t kPanelRowMultiple = 16;

std::size_t round_up(std::size_t n, std::size_t multiple) { return (n + multiple - 1) / multiple * multiple; }

// Rows per panel: kPanelsPerThread panels for each of the pool's threads, in whole multiples.
std::size_t panel_rows_for(std::size_t rows, const ThreadPool& pool, std::size_t multiple) {
  const std::size_t panels = kPanelsPerThread * pool.size();
  return round_up((rows + panels - 1) / panels, multiple);
}

}  // namespace

WeightMatrix WeightMatrix::view(const GgufTensor& tensor, std::string_view source) {
  const auto fail = [&](const std::string& message) {
    throw LmError(std::string(source) + ": tensor '" + std::string(tensor.name) + "': " + message);
  };
  if (!can_dequantize(tensor.type)) {
    fail("type " + std::string(ggml_type_name(tensor.type)) +
         " is not supported (supported: " + dequantizable_type_names() + ")");
  }
  const GgmlTypeTraits& traits = ggml_type_traits(tensor.type);
  if (tensor.row_length() % traits.block_size != 0) {
    fail("rows of " + std::to_string(tensor.row_length()) + " weights are not whole " + std::string(traits.name) +
         " blocks of " + std::to_string(traits.block_size));
  }
  WeightMatrix m;
  m.type_ = tensor.type;
  m.data_ = tensor.data;
  m.rows_ = tensor.n_rows();
  m.cols_ = tensor.row_length();
  m.row_bytes_ = tensor.row_bytes();
  const bool float_aligned = reinterpret_cast<std::uintptr_t>(tensor.data.data()) % alignof(float) == 0;
  if (tensor.type == GgmlType::F32 && float_aligned) m.f32_ = reinterpret_cast<const float*>(tensor.data.data());
  return m;
}

WeightMatrix WeightMatrix::row_range(std::size_t first, std::size_t count) const {
  WeightMatrix m = *this;
  m.data_ = data_.subspan(first * row_bytes_, count * row_bytes_);
  m.rows_ = count;
  if (f32_ != nullptr) m.f32_ = f32_ + first * cols_;
  return m;
}

void WeightMatrix::row(std::size_t i, float* dst) const {
  if (f32_ != nullptr) {
    std::memcpy(dst, f32_ + i * cols_, cols_ * sizeof(float));
  } else {
    dequantize(type_, data_.subspan(i * row_bytes_, row_bytes_), std::span(dst, cols_));
  }
}

void WeightMatrix::multiply(const float* x, std::size_t n, float* y, ThreadPool& pool) const {
  if (n == 0 || rows_ == 0) return;
  if (const std::optional<integer::Format> format = integer_format(type_)) {
    multiply_integer(*format, x, n, y, pool);
    return;
  }
  std::size_t panel_rows = panel_rows_for(rows_, pool, kPanelRowMultiple);
  if (f32_ == nullptr)
    panel_rows = std::min(panel_rows, round_up(std::max<std::size_t>(1, kPanelFloats / cols_), kPanelRowMultiple));
  const std::size_t n_panels = (rows_ + panel_rows - 1) / panel_rows;

  const ConstMatrixMap X(x, static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(cols_),
                         Eigen::OuterStride<>(static_cast<Eigen::Index>(cols_)));
  pool.for_each(n_panels, [&](std::size_t panel, std::size_t) {
    const std::size_t r0 = panel * panel_rows;
    const std::size_t m = std::min(panel_rows, rows_ - r0);
    const float* w = nullptr;
    if (f32_ != nullptr) {
      w = f32_ + r0 * cols_;
    } else {
      thread_local std::vector<float> buffer;
      buffer.resize(m * cols_);
      dequantize(type_, data_.subspan(r0 * row_bytes_, m * row_bytes_), buffer);
      w = buffer.data();
    }
    const ConstMatrixMap W(w, static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(cols_),
                           Eigen::OuterStride<>(static_cast<Eigen::Index>(cols_)));
    MatrixMap Y(y + r0, static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(m),
                Eigen::OuterStride<>(static_cast<Eigen::Index>(rows_)));
    Y.noalias() = X * W.transpose();
  });
}

void WeightMatrix::multiply_integer(const integer::Format& format, const float* x, std::size_t n, float* y,
                                    ThreadPool& pool) const {
  // The calling thread's: sessions on several threads may share this matrix.
  thread_local QuantizedActivations quantized;
  quantized.quantize(format, x, n, cols_, pool);
  // A lambda names a thread_local as the running thread's own, so the workers see it by this.
  const integer::QuantizedRows& activations = quantized.rows();
  const integer::Kernel kernel = integer_kernel(chosen_kernel_isa());
  const std::size_t panel_rows = panel_rows_for(rows_, pool, integer::kGroupRows);
  const std::size_t n_panels = (rows_ + panel_rows - 1) / panel_rows;
  pool.for_each(n_panels, [&](std::size_t panel, std::size_t) {
    thread_local ByteBuffer packed;
    const std::size_t end = std::min(rows_, (panel + 1) * panel_rows);
    for (std::size_t r0 = panel * panel_rows; r0 < end; r0 += integer::kGroupRows) {
      const std::size_t m = std::min(integer::kGroupRows, end - r0);
      const integer::PackedGroup group =
          pack_group(type_, format, data_.data() + r0 * row_bytes_, row_bytes_, m, cols_, packed);
      kernel(format, group, activations, 0, n, m, y + r0, rows_);
    }
  });
}

}  // namespace saycan::lm
