#pragma once
// A read-only memory map of a whole file. Model weights are read in place from the map, so
// a multi-gigabyte model costs page cache, not heap, and opening it is instant.
#include <cstddef>
#include <filesystem>
#include <span>

namespace saycan::lm {

class MappedFile {
 public:
  // Throws std::system_error naming the path when the file cannot be opened or mapped, or
  // is not a regular file. An empty file is valid and maps to an empty span.
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();

  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  // Moving the object keeps the mapping's address, so spans and views into it stay valid.
  std::span<const std::byte> bytes() const noexcept { return {data_, size_}; }
  std::size_t size() const noexcept { return size_; }
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  void release() noexcept;

  std::filesystem::path path_;
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace saycan::lm
