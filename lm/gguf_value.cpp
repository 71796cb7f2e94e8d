#include "lm/gguf_value.hpp"

#include <cstring>
#include <limits>
#include <utility>

#include "lm/gguf_error.hpp"

namespace saycan::lm {

namespace {

std::string plural_name(GgufValueType type) {
  if (type == GgufValueType::String) return "strings";
  if (type == GgufValueType::Array) return "arrays";
  return std::string(gguf_value_type_name(type));
}

// Reads one little-endian scalar from possibly unaligned bytes.
template <class T> T load(const std::byte* bytes) {
  if constexpr (std::is_same_v<T, bool>) {
    // A bool byte other than 0/1 is not UB for us: anything but zero is true.
    return std::to_integer<std::uint8_t>(bytes[0]) != 0;
  } else {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }
}

[[noreturn]] void mismatch(GgufValueType wanted, bool array_of, const std::string& found) {
  throw GgufError("expected " + gguf_expected_phrase(wanted, array_of) + ", found " + found);
}

}  // namespace

bool is_gguf_value_type(std::uint32_t id) { return id <= 12; }

std::string_view gguf_value_type_name(GgufValueType type) {
  switch (type) {
    case GgufValueType::Uint8: return "uint8";
    case GgufValueType::Int8: return "int8";
    case GgufValueType::Uint16: return "uint16";
    case GgufValueType::Int16: return "int16";
    case GgufValueType::Uint32: return "uint32";
    case GgufValueType::Int32: return "int32";
    case GgufValueType::Float32: return "float32";
    case GgufValueType::Bool: return "bool";
    case GgufValueType::String: return "string";
    case GgufValueType::Array: return "array";
    case GgufValueType::Uint64: return "uint64";
    case GgufValueType::Int64: return "int64";
    case GgufValueType::Float64: return "float64";
  }
  return "unknown";
}

std::size_t gguf_scalar_size(GgufValueType type) {
  switch (type) {
    case GgufValueType::Uint8:
    case GgufValueType::Int8:
    case GgufValueType::Bool: return 1;
    case GgufValueType::Uint16:
    case GgufValueType::Int16: return 2;
    case GgufValueType::Uint32:
    case GgufValueType::Int32:
    case GgufValueType::Float32: return 4;
    case GgufValueType::Uint64:
    case GgufValueType::Int64:
    case GgufValueType::Float64: return 8;
    case GgufValueType::String:
    case GgufValueType::Array: return 0;
  }
  return 0;
}

std::string gguf_expected_phrase(GgufValueType type, bool array_of) {
  if (array_of) return "an array of " + plural_name(type);
  return std::string(gguf_value_type_name(type));
}

std::string gguf_array_description(const GgufArray& array) {
  if (array.element_type == GgufValueType::Array) {
    // Nested arrays may differ in element type; name the first one's, which is what the
    // tokenizer-style readers look at.
    if (array.arrays.empty()) return "an array of arrays";
    std::string inner = gguf_array_description(array.arrays.front());
    return "an array of arrays of " + inner.substr(inner.find(" of ") + 4);
  }
  return "an array of " + plural_name(array.element_type);
}

std::string GgufValue::description() const {
  if (type_ == GgufValueType::Array) return gguf_array_description(array_);
  return std::string(gguf_value_type_name(type_));
}

template <class T> T GgufValue::as() const {
  if (type_ != gguf_type_of<T>()) mismatch(gguf_type_of<T>(), false, description());
  if constexpr (std::is_same_v<T, std::string_view>) {
    return string_;
  } else {
    return load<T>(scalar_.data());
  }
}

template <class T> std::vector<T> GgufValue::as_array() const {
  if (type_ != GgufValueType::Array || array_.element_type != gguf_type_of<T>()) {
    mismatch(gguf_type_of<T>(), true, description());
  }
  if constexpr (std::is_same_v<T, std::string_view>) {
    return array_.strings;
  } else {
    std::vector<T> values;
    values.reserve(array_.size);
    const std::size_t step = gguf_scalar_size(array_.element_type);
    for (std::uint64_t i = 0; i < array_.size; ++i) values.push_back(load<T>(array_.scalars.data() + i * step));
    return values;
  }
}

const GgufArray& GgufValue::array() const {
  if (type_ != GgufValueType::Array) throw GgufError("expected an array, found " + description());
  return array_;
}

std::int64_t GgufValue::as_integer() const {
  switch (type_) {
    case GgufValueType::Uint8: return as<std::uint8_t>();
    case GgufValueType::Int8: return as<std::int8_t>();
    case GgufValueType::Uint16: return as<std::uint16_t>();
    case GgufValueType::Int16: return as<std::int16_t>();
    case GgufValueType::Uint32: return as<std::uint32_t>();
    case GgufValueType::Int32: return as<std::int32_t>();
    case GgufValueType::Int64: return as<std::int64_t>();
    case GgufValueType::Uint64: {
      const std::uint64_t value = as<std::uint64_t>();
      if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
        throw GgufError("uint64 value " + std::to_string(value) + " does not fit int64");
      }
      return static_cast<std::int64_t>(value);
    }
    default: throw GgufError("expected an integer, found " + description());
  }
}

GgufValue GgufValue::scalar(GgufValueType type, std::span<const std::byte> bytes) {
  GgufValue value;
  value.type_ = type;
  value.scalar_ = bytes;
  return value;
}

GgufValue GgufValue::string(std::string_view text) {
  GgufValue value;
  value.type_ = GgufValueType::String;
  value.string_ = text;
  return value;
}

GgufValue GgufValue::array(GgufArray array) {
  GgufValue value;
  value.type_ = GgufValueType::Array;
  value.array_ = std::move(array);
  return value;
}

#define SAYCAN_GGUF_INSTANTIATE(T)     \
  template T GgufValue::as<T>() const; \
  template std::vector<T> GgufValue::as_array<T>() const;
SAYCAN_GGUF_VALUE_TYPES(SAYCAN_GGUF_INSTANTIATE)
#undef SAYCAN_GGUF_INSTANTIATE

}  // namespace saycan::lm
