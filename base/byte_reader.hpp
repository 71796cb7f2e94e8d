// A cursor over untrusted little-endian bytes: every read checks the bytes remaining first, so
// that a parser built on it cannot read out of bounds, and decodes without regard to the host's
// byte order. The one reader under every binary format: the self-collision cache, the
// affordance model and rollout files, and GGUF (lm/gguf_reader.hpp).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace saycan::base {

// Thrown when fewer bytes remain than a field needs; each format turns it into its own error
// ("truncated at byte N while reading X").
struct TruncatedRead {
  std::size_t at;      // where the field starts
  std::size_t needed;  // its bytes
  std::size_t end;     // where the bytes end
  std::string what;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  std::size_t size() const { return bytes_.size(); }
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  void need(std::size_t n, const std::string& what) const {
    if (n > remaining()) throw TruncatedRead{pos_, n, bytes_.size(), what};
  }

  std::span<const std::uint8_t> take(std::size_t n, const std::string& what) {
    need(n, what);
    const auto out = bytes_.subspan(pos_, n);
    pos_ += n;
    return out;
  }
  std::uint8_t u8(const std::string& what) { return take(1, what)[0]; }
  std::uint32_t u32(const std::string& what) { return little_endian<std::uint32_t>(take(4, what)); }
  std::uint64_t u64(const std::string& what) { return little_endian<std::uint64_t>(take(8, what)); }
  std::int32_t i32(const std::string& what) { return static_cast<std::int32_t>(u32(what)); }
  std::int64_t i64(const std::string& what) { return static_cast<std::int64_t>(u64(what)); }
  float f32(const std::string& what) { return std::bit_cast<float>(u32(what)); }
  // `n` floats, checked as one block named `what`.
  void f32s(float* out, std::size_t n, const std::string& what) {
    const auto block = take(4 * n, what);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = std::bit_cast<float>(little_endian<std::uint32_t>(block.subspan(4 * i, 4)));
  }
  std::string raw(std::size_t n, const std::string& what) {
    const auto bytes = take(n, what);
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
  }
  // A u32 length, then the bytes.
  std::string string(const std::string& what) {
    const std::uint32_t n = u32("the length of " + what);
    return raw(n, what);
  }
  std::span<const std::uint8_t> consumed() const { return bytes_.first(pos_); }

 private:
  template <class T> static T little_endian(std::span<const std::uint8_t> bytes) {
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<T>(bytes[i]) << (8 * i);
    return v;
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace saycan::base
