#include "sim/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace saycan::sim {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "of an unknown kind";
}

}  // namespace

RegularFile::RegularFile(const std::filesystem::path& path, std::string_view what) : path_(path.string()), what_(what) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw FileReadError(path_, "cannot be opened as " + what_ + ": " + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd_, &info) != 0) {
    const int error = errno;
    ::close(fd_);
    throw FileReadError(path_, std::string("cannot be examined: ") + std::strerror(error));
  }
  if (!S_ISREG(info.st_mode)) {
    ::close(fd_);
    throw FileReadError(
        path_, "is " + kind_of(info.st_mode) + ", not a regular file; only a regular file is read as " + what_);
  }
  size_ = static_cast<std::uint64_t>(info.st_size);
}

RegularFile::~RegularFile() { ::close(fd_); }

template <class Buffer> Buffer RegularFile::read_up_to(std::uint64_t n) const {
  Buffer bytes;
  // The size from fstat is a hint (a file in /proc says 0): read until the end or `n`.
  bytes.resize(static_cast<std::size_t>(std::min<std::uint64_t>(n, std::max<std::uint64_t>(size_ + 1, 4096))));
  std::size_t done = 0;
  while (done < n) {
    if (done == bytes.size()) bytes.resize(static_cast<std::size_t>(std::min<std::uint64_t>(n, 2 * bytes.size())));
    const ssize_t got = ::pread(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw FileReadError(path_, std::string("cannot be read: ") + std::strerror(errno));
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  bytes.resize(done);
  return bytes;
}

std::string RegularFile::read_prefix(std::size_t n) const { return read_up_to<std::string>(n); }

template <class Buffer> Buffer RegularFile::read_within(std::uint64_t max_bytes) const {
  const auto too_big = [&] {
    return FileReadError(path_, "holds more than " + byte_count_text(max_bytes) + ", the limit for " + what_);
  };
  if (size_ > max_bytes) throw too_big();
  Buffer bytes = read_up_to<Buffer>(max_bytes + 1);
  if (bytes.size() > max_bytes) throw too_big();
  return bytes;
}

std::string RegularFile::read_all(std::uint64_t max_bytes) const { return read_within<std::string>(max_bytes); }

std::vector<std::uint8_t> RegularFile::read_all_bytes(std::uint64_t max_bytes) const {
  return read_within<std::vector<std::uint8_t>>(max_bytes);
}

std::string read_regular_file(const std::filesystem::path& path, std::uint64_t max_bytes, std::string_view what) {
  return RegularFile(path, what).read_all(max_bytes);
}

std::string byte_count_text(std::uint64_t bytes) {
  constexpr std::uint64_t kKiB = 1024;
  constexpr std::uint64_t kMiB = kKiB * 1024;
  constexpr std::uint64_t kGiB = kMiB * 1024;
  if (bytes >= kGiB && bytes % kGiB == 0) return std::to_string(bytes / kGiB) + " GiB";
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  if (bytes >= kKiB && bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace saycan::sim
