#pragma once
// Quantised weight rows repacked for the integer kernels (internal to lm/): each type read
// as integer_kernels.hpp's scheme (unsigned u, sub-block scales, offsets or mins), a group of
// integer::kGroupRows rows interleaved so that one vector holds four weights of every row.
// A product packs each group once, into a per-thread buffer, and uses it for every token.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "lm/aligned_buffer.hpp"
#include "lm/ggml_type.hpp"
#include "lm/integer_kernels.hpp"

namespace saycan::lm {

// The scheme of a weight type, nullopt for the types without an integer product (the float
// ones).
std::optional<integer::Format> integer_format(GgmlType type);

using ByteBuffer = std::vector<std::uint8_t, AlignedAllocator<std::uint8_t>>;

// Packs `rows` (at most kGroupRows) rows of `cols` weights, `row_bytes` apart from `data`, into
// `buffer`; the rows past `rows` are zeros. The views point into the buffer.
integer::PackedGroup pack_group(GgmlType type, const integer::Format& format, const std::byte* data,
                                std::size_t row_bytes, std::size_t rows, std::size_t cols, ByteBuffer& buffer);

}  // namespace saycan::lm
