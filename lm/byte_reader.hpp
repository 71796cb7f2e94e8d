#pragma once
// A cursor over untrusted bytes. Every read checks the remaining length first, so a parser
// built on it cannot read out of bounds; a failure names the source, the byte offset, what
// was being read and in which context (header, metadata key, tensor).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

#include "lm/gguf_error.hpp"

namespace saycan::lm {

class ByteReader {
 public:
  ByteReader(std::span<const std::byte> data, std::string_view source)
      : data_(data), source_(source) {}

  std::uint64_t offset() const noexcept { return offset_; }
  std::uint64_t remaining() const noexcept { return data_.size() - offset_; }
  std::uint64_t size() const noexcept { return data_.size(); }

  // Named in every failure: "header", "metadata key 'general.name'", "tensor 'output.weight'".
  void set_context(std::string context) { context_ = std::move(context); }

  template <class T> T read(const char* what) {
    T value;
    std::memcpy(&value, take(sizeof(T), what).data(), sizeof(T));
    return value;
  }

  std::span<const std::byte> take(std::uint64_t count, const char* what) {
    if (count > remaining()) {
      fail_at(offset_, std::string(what) + " needs " + std::to_string(count) + " bytes but only " +
                           std::to_string(remaining()) + " remain (truncated file?)");
    }
    std::span<const std::byte> bytes = data_.subspan(offset_, count);
    offset_ += count;
    return bytes;
  }

  // GGUF strings: a uint64 length, then that many bytes (no terminator, not checked as UTF-8).
  std::string_view read_string(const char* what) {
    const std::uint64_t start = offset_;
    const auto length = read<std::uint64_t>(what);
    if (length > remaining()) {
      fail_at(start, std::string(what) + " has length " + std::to_string(length) + " but only " +
                         std::to_string(remaining()) + " bytes remain in the file");
    }
    std::span<const std::byte> bytes = take(length, what);
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
  }

  [[noreturn]] void fail_at(std::uint64_t at, const std::string& message) const {
    throw GgufError(std::string(source_) + ": " + context_ + " at byte " + std::to_string(at) +
                    ": " + message);
  }
  [[noreturn]] void fail(const std::string& message) const { fail_at(offset_, message); }

 private:
  std::span<const std::byte> data_;
  std::string_view source_;
  std::string context_ = "header";
  std::uint64_t offset_ = 0;
};

}  // namespace saycan::lm
