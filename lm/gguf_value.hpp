#pragma once
// A GGUF metadata value, read in place: strings are views into the mapped file and scalar
// arrays are spans of its bytes, so a 150k-token vocabulary costs no copies until asked for.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

// Every C++ type a metadata value can be read as, for the explicit instantiations of the
// typed accessors (they live in the .cpp files, so that the header stays light).
// clang-format off
#define SAYCAN_GGUF_VALUE_TYPES(X)                                                               \
  X(std::uint8_t) X(std::int8_t) X(std::uint16_t) X(std::int16_t) X(std::uint32_t) X(std::int32_t) \
  X(float) X(bool) X(std::string_view) X(std::uint64_t) X(std::int64_t) X(double)
// clang-format on

namespace saycan::lm {

// Values are the ids GGUF stores (gguf_type in ggml).
enum class GgufValueType : std::uint32_t {
  Uint8 = 0,
  Int8 = 1,
  Uint16 = 2,
  Int16 = 3,
  Uint32 = 4,
  Int32 = 5,
  Float32 = 6,
  Bool = 7,
  String = 8,
  Array = 9,
  Uint64 = 10,
  Int64 = 11,
  Float64 = 12,
};

// "uint32", "string", "array", ... ; false for an id GGUF does not define.
bool is_gguf_value_type(std::uint32_t id);
std::string_view gguf_value_type_name(GgufValueType type);
// Bytes one scalar takes in the file; 0 for string and array.
std::size_t gguf_scalar_size(GgufValueType type);

// Maps a C++ type onto the GGUF type that holds exactly it; the typed accessors are
// instantiated for these and std::string_view.
template <class T> constexpr GgufValueType gguf_type_of();
template <> constexpr GgufValueType gguf_type_of<std::uint8_t>() { return GgufValueType::Uint8; }
template <> constexpr GgufValueType gguf_type_of<std::int8_t>() { return GgufValueType::Int8; }
template <> constexpr GgufValueType gguf_type_of<std::uint16_t>() { return GgufValueType::Uint16; }
template <> constexpr GgufValueType gguf_type_of<std::int16_t>() { return GgufValueType::Int16; }
template <> constexpr GgufValueType gguf_type_of<std::uint32_t>() { return GgufValueType::Uint32; }
template <> constexpr GgufValueType gguf_type_of<std::int32_t>() { return GgufValueType::Int32; }
template <> constexpr GgufValueType gguf_type_of<float>() { return GgufValueType::Float32; }
template <> constexpr GgufValueType gguf_type_of<bool>() { return GgufValueType::Bool; }
template <> constexpr GgufValueType gguf_type_of<std::string_view>() { return GgufValueType::String; }
template <> constexpr GgufValueType gguf_type_of<std::uint64_t>() { return GgufValueType::Uint64; }
template <> constexpr GgufValueType gguf_type_of<std::int64_t>() { return GgufValueType::Int64; }
template <> constexpr GgufValueType gguf_type_of<double>() { return GgufValueType::Float64; }

// Exactly one of the three stores is used, chosen by element_type.
struct GgufArray {
  GgufValueType element_type = GgufValueType::Uint8;
  std::uint64_t size = 0;
  std::span<const std::byte> scalars;     // size × gguf_scalar_size(element_type) bytes, little-endian
  std::vector<std::string_view> strings;  // element_type == String
  std::vector<GgufArray> arrays;          // element_type == Array (nested)
};

class GgufValue {
 public:
  GgufValueType type() const noexcept { return type_; }
  // "uint32", "string", "an array of strings", "an array of arrays of strings".
  std::string description() const;

  // These throw GgufError "expected <T>, found <description>" on a mismatch; the file's
  // key-based accessors put the key in front.
  template <class T> T as() const;                     // scalars and std::string_view
  template <class T> std::vector<T> as_array() const;  // arrays of scalars or strings
  const GgufArray& array() const;
  // Any integer type whose value fits int64; writers disagree on widths (u32 vs i32 ids).
  std::int64_t as_integer() const;

  static GgufValue scalar(GgufValueType type, std::span<const std::byte> bytes);
  static GgufValue string(std::string_view text);
  static GgufValue array(GgufArray array);

 private:
  GgufValueType type_ = GgufValueType::Uint8;
  std::span<const std::byte> scalar_;
  std::string_view string_;
  GgufArray array_;
};

// "a uint32", "a string", "an array of strings": the phrase used in type-mismatch messages.
std::string gguf_expected_phrase(GgufValueType type, bool array_of);
std::string gguf_array_description(const GgufArray& array);

}  // namespace saycan::lm
