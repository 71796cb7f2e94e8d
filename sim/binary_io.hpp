// The byte-level pieces the project's binary files share (the self-collision cache here, the
// affordance model and rollout files above): little-endian encoding that does not depend on
// the host's byte order, FNV-1a 64 and an atomic whole-file write; they read what they wrote
// with base/byte_reader.hpp. It lives at the bottom layer of the robot's parts so that every
// part above can use the one copy.
#pragma once

#include <bit>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::sim {

// FNV-1a 64: no table, no dependency, and it catches the byte flips and cuts that a file
// on disk actually suffers (it is not meant against deliberate tampering).
inline std::uint64_t fnv1a64(std::span<const std::uint8_t> bytes, std::uint64_t hash = 0xCBF29CE484222325ull) {
  for (std::uint8_t b : bytes) {
    hash ^= b;
    hash *= 0x100000001B3ull;
  }
  return hash;
}

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void raw(std::string_view s) { bytes_.insert(bytes_.end(), s.begin(), s.end()); }
  void string(std::string_view s) {  // u32 length, then the bytes
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s);
  }
  void checksum() { u64(fnv1a64(bytes_)); }  // over everything written so far

  std::vector<std::uint8_t>& bytes() { return bytes_; }
  std::size_t size() const { return bytes_.size(); }

 private:
  std::vector<std::uint8_t> bytes_;
};

// The whole of a regular file of at most `max_bytes` (sim/regular_file.hpp) whose first bytes
// are `magic`, checked before the rest is read: a large file of another kind costs nothing.
// A file that does not start with the magic gives only its first bytes, for the format's
// parser to refuse with its own message. Throws std::runtime_error with the reason (no path:
// the caller wraps it in its error type).
std::vector<std::uint8_t> read_file_after_magic(const std::filesystem::path& path, std::string_view magic,
                                                std::uint64_t max_bytes, std::string_view what);

// Writes a temporary file beside `path`, syncs it and renames it over `path`: a reader sees
// the old file or the new one, never a part, and a failure (disk full, a kill) leaves the old
// file as it was. Throws std::runtime_error with the reason.
void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

// write(2) until done, retrying on EINTR and short writes. Throws std::runtime_error.
void write_all(int fd, const std::uint8_t* data, std::size_t size);

std::string errno_text(int error);

}  // namespace saycan::sim
