#pragma once
// One tensor of a GGUF file as its header describes it, with its bytes already bound-checked.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "lm/ggml_type.hpp"

namespace saycan::lm {

inline constexpr std::uint32_t kGgufMaxDims = 4;

struct GgufTensor {
  std::string_view name;
  std::uint32_t n_dims = 0;
  // ggml order: dims[0] is the fastest-varying (a row's length); unused dims are 1.
  std::array<std::uint64_t, kGgufMaxDims> dims{1, 1, 1, 1};
  GgmlType type = GgmlType::F32;
  std::uint64_t offset = 0;  // from the start of the data section, as stored
  std::uint64_t n_elements = 0;
  std::uint64_t n_bytes = 0;
  std::uint64_t info_offset = 0;    // where its description starts in the file, for messages
  std::span<const std::byte> data;  // n_bytes, inside the file

  std::uint64_t row_length() const noexcept { return dims[0]; }
  std::uint64_t n_rows() const noexcept { return dims[0] == 0 ? 0 : n_elements / dims[0]; }
  std::uint64_t row_bytes() const noexcept { return n_rows() == 0 ? 0 : n_bytes / n_rows(); }
};

}  // namespace saycan::lm
