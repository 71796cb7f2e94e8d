#pragma once
// The cursor a GGUF file is parsed with: base::ByteReader's bounds, GGUF's strings (a uint64
// length, then the bytes), and failures as GgufError naming the source, the byte offset, what
// was being read and in which context (header, metadata key, tensor).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "base/byte_reader.hpp"
#include "lm/gguf_error.hpp"

namespace saycan::lm {

class GgufReader {
 public:
  GgufReader(std::span<const std::byte> data, std::string_view source)
      : bytes_({reinterpret_cast<const std::uint8_t*>(data.data()), data.size()}), source_(source) {}

  std::uint64_t offset() const noexcept { return bytes_.offset(); }
  std::uint64_t remaining() const noexcept { return bytes_.remaining(); }
  std::uint64_t size() const noexcept { return bytes_.size(); }

  // Named in every failure: "header", "metadata key 'general.name'", "tensor 'output.weight'".
  void set_context(std::string context) { context_ = std::move(context); }

  std::uint32_t u32(const char* what) {
    return bounded([&] { return bytes_.u32(what); });
  }
  std::uint64_t u64(const char* what) {
    return bounded([&] { return bytes_.u64(what); });
  }
  std::span<const std::byte> take(std::uint64_t count, const char* what) {
    const auto bytes = bounded([&] { return bytes_.take(count, what); });
    return {reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()};
  }

  std::string_view read_string(const char* what) {
    const std::uint64_t start = offset();
    const auto length = u64(what);
    if (length > remaining()) {
      fail_at(start, std::string(what) + " has length " + std::to_string(length) + " but only " +
                         std::to_string(remaining()) + " bytes remain in the file");
    }
    std::span<const std::byte> bytes = take(length, what);
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
  }

  [[noreturn]] void fail_at(std::uint64_t at, const std::string& message) const {
    throw GgufError(std::string(source_) + ": " + context_ + " at byte " + std::to_string(at) + ": " + message);
  }
  [[noreturn]] void fail(const std::string& message) const { fail_at(offset(), message); }

 private:
  template <class Read> std::invoke_result_t<Read> bounded(Read read) {
    try {
      return read();
    } catch (const base::TruncatedRead& t) {
      fail_at(t.at, t.what + " needs " + std::to_string(t.needed) + " bytes but only " + std::to_string(t.end - t.at) +
                        " remain (truncated file?)");
    }
  }

  base::ByteReader bytes_;
  std::string_view source_;
  std::string context_ = "header";
};

}  // namespace saycan::lm
