// Reading a file that a person or a program names, within limits. Only a regular file is
// read: a FIFO would block its reader for ever, /dev/zero never ends, a directory is no file.
// And no more than a cap: a file can never make its reader wait or grow without bound. Every
// file saycan reads goes through here (the GGUF model is mapped by lm/mapped_file, which
// refuses the same files).
#pragma once

#include "sim/error.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::sim {

// "PATH: reason"; reason() is the message without the path, for callers whose own error
// type puts the path first.
class FileReadError : public SimError {
 public:
  FileReadError(const std::string& path, const std::string& reason) : SimError(path + ": " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

// Opened without blocking (O_NONBLOCK: opening a FIFO for reading waits for a writer
// otherwise), then checked to be a regular file. Throws FileReadError naming the file and `what`
// ("a scene file") when it cannot be opened or is not a regular file.
class RegularFile {
 public:
  RegularFile(const std::filesystem::path& path, std::string_view what);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  std::uint64_t size() const { return size_; }
  // Up to `n` bytes from the start, fewer when the file is shorter: enough to check a magic
  // before the rest is read.
  std::string read_prefix(std::size_t n) const;
  // The whole file; throws FileReadError naming the limit when it holds more than `max_bytes`
  // (also when it grows past them while being read).
  std::string read_all(std::uint64_t max_bytes) const;
  // The same as bytes, for binary formats.
  std::vector<std::uint8_t> read_all_bytes(std::uint64_t max_bytes) const;

 private:
  template <class Buffer> Buffer read_up_to(std::uint64_t n) const;
  template <class Buffer> Buffer read_within(std::uint64_t max_bytes) const;

  std::string path_;
  std::string what_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// RegularFile(path, what).read_all(max_bytes).
std::string read_regular_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view what);

// "64 MiB", for the messages that name a limit.
std::string byte_count_text(std::uint64_t bytes);

}  // namespace saycan::sim
