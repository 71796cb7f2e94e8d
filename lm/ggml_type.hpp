#pragma once
// ggml's tensor element types, with the ids GGUF stores and the block layouts that fix a
// tensor's size in bytes. The reader knows the size of every type so it can bound-check and
// list any model; which types it can also dequantise is dequantize.hpp's business.
#include <cstdint>
#include <optional>
#include <string_view>

namespace saycan::lm {

// Values are ggml's GGML_TYPE_* ids; gaps are ids ggml has retired.
enum class GgmlType : std::uint32_t {
  F32 = 0,
  F16 = 1,
  Q4_0 = 2,
  Q4_1 = 3,
  Q5_0 = 6,
  Q5_1 = 7,
  Q8_0 = 8,
  Q8_1 = 9,
  Q2_K = 10,
  Q3_K = 11,
  Q4_K = 12,
  Q5_K = 13,
  Q6_K = 14,
  Q8_K = 15,
  IQ2_XXS = 16,
  IQ2_XS = 17,
  IQ3_XXS = 18,
  IQ1_S = 19,
  IQ4_NL = 20,
  IQ3_S = 21,
  IQ2_S = 22,
  IQ4_XS = 23,
  I8 = 24,
  I16 = 25,
  I32 = 26,
  I64 = 27,
  F64 = 28,
  IQ1_M = 29,
  BF16 = 30,
  TQ1_0 = 34,
  TQ2_0 = 35,
  MXFP4 = 39,
};

struct GgmlTypeTraits {
  std::string_view name;     // as ggml_type_name() spells it: "f32", "q4_K", ...
  std::uint32_t block_size;  // elements per block
  std::uint32_t bytes_per_block;
};

// nullopt for an id ggml does not define (or no longer does).
std::optional<GgmlType> ggml_type_from_id(std::uint32_t id);
const GgmlTypeTraits& ggml_type_traits(GgmlType type);
std::string_view ggml_type_name(GgmlType type);

// Q8_0 and Q4_0 blocks hold 32 weights; the K-quants' super-blocks hold 256.
inline constexpr std::uint32_t kQK8_0 = 32;
inline constexpr std::uint32_t kQK4_0 = 32;
inline constexpr std::uint32_t kQK_K = 256;

}  // namespace saycan::lm
