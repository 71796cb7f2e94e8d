#pragma once
// Test-side GGUF writer: builds small files byte by byte, so tests control every field,
// including the ones a hostile file would lie about.
#include <unistd.h>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lm/ggml_type.hpp"
#include "lm/gguf_value.hpp"

namespace saycan::lm::test {

class ByteSink {
 public:
  template <class T> void put(T value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put_string(std::string_view text) {
    put<std::uint64_t>(text.size());
    bytes.insert(bytes.end(), text.begin(), text.end());
  }
  void put_bytes(const std::vector<std::uint8_t>& more) { bytes.insert(bytes.end(), more.begin(), more.end()); }
  void pad_to(std::size_t alignment) {
    while (bytes.size() % alignment != 0) bytes.push_back(0);
  }

  std::vector<std::uint8_t> bytes;
};

class GgufWriter {
 public:
  struct Tensor {
    std::string name;
    std::vector<std::uint64_t> dims;
    std::uint32_t type;
    std::vector<std::uint8_t> data;
    std::optional<std::uint64_t> offset_override;
  };

  explicit GgufWriter(std::uint32_t version = 3) : version_(version) {}

  template <class T> void add(std::string_view key, T value) {
    kv_.put_string(key);
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(gguf_type_of<T>()));
    if constexpr (std::is_same_v<T, bool>) {
      kv_.put<std::uint8_t>(value ? 1 : 0);
    } else {
      kv_.put<T>(value);
    }
    ++kv_count_;
  }
  void add_string(std::string_view key, std::string_view value) {
    kv_.put_string(key);
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::String));
    kv_.put_string(value);
    ++kv_count_;
  }
  template <class T> void add_array(std::string_view key, const std::vector<T>& values) {
    kv_.put_string(key);
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::Array));
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(gguf_type_of<T>()));
    kv_.put<std::uint64_t>(values.size());
    for (const T& v : values) {
      if constexpr (std::is_same_v<T, bool>) {
        kv_.put<std::uint8_t>(v ? 1 : 0);
      } else {
        kv_.put<T>(v);
      }
    }
    ++kv_count_;
  }
  void add_string_array(std::string_view key, const std::vector<std::string>& values) {
    kv_.put_string(key);
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::Array));
    put_string_array_body(values);
    ++kv_count_;
  }
  void add_nested_string_array(std::string_view key, const std::vector<std::vector<std::string>>& values) {
    kv_.put_string(key);
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::Array));
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::Array));
    kv_.put<std::uint64_t>(values.size());
    for (const auto& inner : values) put_string_array_body(inner);
    ++kv_count_;
  }
  // A copy of a value read from another file (any type, arrays nested or not).
  void add_value(std::string_view key, const GgufValue& value) {
    kv_.put_string(key);
    put_value(value);
    ++kv_count_;
  }
  // A key whose value bytes (after the type id) the test writes itself.
  void add_raw(std::string_view key, std::uint32_t type_id, const std::vector<std::uint8_t>& value_bytes) {
    kv_.put_string(key);
    kv_.put<std::uint32_t>(type_id);
    kv_.put_bytes(value_bytes);
    ++kv_count_;
  }
  void set_alignment(std::uint32_t alignment) {
    add<std::uint32_t>("general.alignment", alignment);
    alignment_ = alignment;
  }

  void add_tensor(std::string name, std::vector<std::uint64_t> dims, GgmlType type, std::vector<std::uint8_t> data,
                  std::optional<std::uint64_t> offset_override = {}) {
    tensors_.push_back(
        {std::move(name), std::move(dims), static_cast<std::uint32_t>(type), std::move(data), offset_override});
  }
  void add_tensor_raw_type(std::string name, std::vector<std::uint64_t> dims, std::uint32_t type_id,
                           std::vector<std::uint8_t> data) {
    tensors_.push_back({std::move(name), std::move(dims), type_id, std::move(data), {}});
  }

  std::vector<std::uint8_t> bytes() const {
    ByteSink out;
    std::size_t size = 64 + kv_.bytes.size() + alignment_;
    for (const Tensor& t : tensors_) size += 96 + t.name.size() + t.data.size() + alignment_;
    out.bytes.reserve(size);  // one allocation, for models of many megabytes
    out.bytes = {'G', 'G', 'U', 'F'};
    out.put<std::uint32_t>(version_);
    out.put<std::uint64_t>(tensors_.size());
    out.put<std::uint64_t>(kv_count_);
    out.put_bytes(kv_.bytes);
    std::uint64_t offset = 0;
    for (const Tensor& t : tensors_) {
      out.put_string(t.name);
      out.put<std::uint32_t>(static_cast<std::uint32_t>(t.dims.size()));
      for (std::uint64_t d : t.dims) out.put<std::uint64_t>(d);
      out.put<std::uint32_t>(t.type);
      out.put<std::uint64_t>(t.offset_override.value_or(offset));
      offset += (t.data.size() + alignment_ - 1) / alignment_ * alignment_;
    }
    if (!tensors_.empty()) {
      out.pad_to(alignment_);
      for (const Tensor& t : tensors_) {
        out.put_bytes(t.data);
        out.pad_to(alignment_);
      }
    }
    return out.bytes;
  }

 private:
  void put_value(const GgufValue& value) {
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(value.type()));
    switch (value.type()) {
      case GgufValueType::Uint8: kv_.put(value.as<std::uint8_t>()); break;
      case GgufValueType::Int8: kv_.put(value.as<std::int8_t>()); break;
      case GgufValueType::Uint16: kv_.put(value.as<std::uint16_t>()); break;
      case GgufValueType::Int16: kv_.put(value.as<std::int16_t>()); break;
      case GgufValueType::Uint32: kv_.put(value.as<std::uint32_t>()); break;
      case GgufValueType::Int32: kv_.put(value.as<std::int32_t>()); break;
      case GgufValueType::Float32: kv_.put(value.as<float>()); break;
      case GgufValueType::Bool: kv_.put<std::uint8_t>(value.as<bool>() ? 1 : 0); break;
      case GgufValueType::String: kv_.put_string(value.as<std::string_view>()); break;
      case GgufValueType::Array: put_array_body(value.array()); break;
      case GgufValueType::Uint64: kv_.put(value.as<std::uint64_t>()); break;
      case GgufValueType::Int64: kv_.put(value.as<std::int64_t>()); break;
      case GgufValueType::Float64: kv_.put(value.as<double>()); break;
    }
  }
  void put_array_body(const GgufArray& array) {
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(array.element_type));
    kv_.put<std::uint64_t>(array.size);
    if (array.element_type == GgufValueType::String) {
      for (std::string_view s : array.strings) kv_.put_string(s);
    } else if (array.element_type == GgufValueType::Array) {
      for (const GgufArray& inner : array.arrays) put_array_body(inner);
    } else {
      const auto* p = reinterpret_cast<const std::uint8_t*>(array.scalars.data());
      kv_.bytes.insert(kv_.bytes.end(), p, p + array.scalars.size());
    }
  }
  void put_string_array_body(const std::vector<std::string>& values) {
    kv_.put<std::uint32_t>(static_cast<std::uint32_t>(GgufValueType::String));
    kv_.put<std::uint64_t>(values.size());
    for (const auto& v : values) kv_.put_string(v);
  }

  std::uint32_t version_;
  std::uint32_t alignment_ = 32;
  std::uint64_t kv_count_ = 0;
  ByteSink kv_;
  std::vector<Tensor> tensors_;
};

// A per-test temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("saycan_lm_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::vector<std::uint8_t>& bytes) const {
    const auto file = path_ / name;
    std::FILE* f = std::fopen(file.c_str(), "wb");
    if (f != nullptr) {
      if (!bytes.empty()) std::fwrite(bytes.data(), 1, bytes.size(), f);
      std::fclose(f);
    }
    return file;
  }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path path_;
};

// Parses bytes held in an allocation of exactly their size, so ASan sees any overread.
inline std::span<const std::byte> as_span(const std::vector<std::uint8_t>& bytes) {
  return std::as_bytes(std::span(bytes));
}

}  // namespace saycan::lm::test
