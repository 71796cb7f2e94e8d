#pragma once
// A GGUF file (v2 or v3), mapped and fully validated on open: header, metadata, tensor
// infos and every tensor's data span. After open() succeeds nothing reads outside the file.
//
//   auto model = saycan::lm::GgufFile::open("model.gguf");
//   auto tokens = model.get_array<std::string_view>("tokenizer.ggml.tokens");
//   const auto& w = model.tensor("token_embd.weight");
//   std::vector<float> row = saycan::lm::dequantize_row(w, 42);
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "lm/gguf_tensor.hpp"
#include "lm/gguf_value.hpp"
#include "lm/mapped_file.hpp"

namespace saycan::lm {

// Hostile-header limits: counts above these are refused before anything is allocated.
// Each is far above any real model (a 400B MoE has a few thousand tensors).
struct GgufLimits {
  std::uint64_t max_tensors = 1u << 20;
  std::uint64_t max_metadata = 1u << 20;
  std::uint64_t max_array_elements = 1u << 28;
  std::uint32_t max_array_depth = 4;
};

inline constexpr std::uint32_t kGgufDefaultAlignment = 32;

class GgufFile {
 public:
  struct Entry {
    std::string_view key;
    GgufValue value;
  };

  // Throws GgufError naming the path and what was wrong.
  static GgufFile open(const std::filesystem::path& path, const GgufLimits& limits = {});
  // Parses bytes the caller keeps alive for the object's lifetime (tests, the fuzzer).
  static GgufFile from_bytes(std::span<const std::byte> bytes, std::string source_name, const GgufLimits& limits = {});

  GgufFile(GgufFile&&) noexcept = default;
  GgufFile& operator=(GgufFile&&) noexcept = default;
  GgufFile(const GgufFile&) = delete;
  GgufFile& operator=(const GgufFile&) = delete;

  const std::string& source() const noexcept { return source_; }
  std::uint32_t version() const noexcept { return version_; }
  std::uint32_t alignment() const noexcept { return alignment_; }
  std::uint64_t data_offset() const noexcept { return data_offset_; }
  std::uint64_t file_size() const noexcept { return bytes_.size(); }
  // The whole file as mapped (or as given to from_bytes).
  std::span<const std::byte> bytes() const noexcept { return bytes_; }

  // --- metadata, in file order ---
  const std::vector<Entry>& metadata() const noexcept { return metadata_; }
  bool has(std::string_view key) const;
  const GgufValue* find(std::string_view key) const;
  // Throws GgufError "<source>: <key>: missing metadata key".
  const GgufValue& value(std::string_view key) const;

  // Typed accessors for T in uint8..int64, float, double, bool, std::string_view. They throw
  // GgufError "<source>: <key>: expected an array of strings, found uint32" on a mismatch.
  template <class T> T get(std::string_view key) const;
  template <class T> std::optional<T> get_optional(std::string_view key) const;  // nullopt if missing
  template <class T> std::vector<T> get_array(std::string_view key) const;
  const GgufArray& get_raw_array(std::string_view key) const;
  std::int64_t get_integer(std::string_view key) const;  // any integer type

  // --- tensors, in file order ---
  const std::vector<GgufTensor>& tensors() const noexcept { return tensors_; }
  const GgufTensor* find_tensor(std::string_view name) const;
  // Throws GgufError "<source>: tensor 'name' not found".
  const GgufTensor& tensor(std::string_view name) const;

 private:
  GgufFile() = default;
  void parse(const GgufLimits& limits);
  [[noreturn]] void fail_key(std::string_view key, const std::string& message) const;

  std::optional<MappedFile> mapping_;
  std::span<const std::byte> bytes_;
  std::string source_;
  std::uint32_t version_ = 0;
  std::uint32_t alignment_ = kGgufDefaultAlignment;
  std::uint64_t data_offset_ = 0;
  std::vector<Entry> metadata_;
  std::unordered_map<std::string_view, std::size_t> metadata_index_;
  std::vector<GgufTensor> tensors_;
  std::unordered_map<std::string_view, std::size_t> tensor_index_;
};

}  // namespace saycan::lm
