#include "sim/binary_io.hpp"

#include "sim/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace saycan::sim {

namespace {

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  // close(2) reports deferred write errors (NFS, quotas): a save must see them.
  void close_checked(const std::string& what) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw std::runtime_error("cannot close " + what + ": " + errno_text(errno));
  }

 private:
  int fd_;
};

}  // namespace

std::string errno_text(int error) { return std::generic_category().message(error); }

std::vector<std::uint8_t> read_file_after_magic(const std::filesystem::path& path, std::string_view magic,
                                                std::uint64_t max_bytes, std::string_view what) {
  try {
    const sim::RegularFile file(path, what);
    const std::string start = file.read_prefix(magic.size());
    if (start != magic) return {start.begin(), start.end()};
    return file.read_all_bytes(max_bytes);
  } catch (const sim::FileReadError& e) {
    throw std::runtime_error(e.reason());
  }
}

void write_all(int fd, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("cannot write: " + errno_text(errno));
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  static std::atomic<unsigned> counter{0};
  // Same directory, so the rename stays within one file system and is atomic.
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  Fd fd(::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644));
  if (fd.get() < 0) throw std::runtime_error("cannot create " + temp.string() + ": " + errno_text(errno));
  try {
    write_all(fd.get(), bytes.data(), bytes.size());
    if (::fsync(fd.get()) != 0) throw std::runtime_error("cannot sync " + temp.string() + ": " + errno_text(errno));
    fd.close_checked(temp.string());
    if (::rename(temp.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename " + temp.string() + " over it: " + errno_text(errno));
  } catch (...) {
    ::unlink(temp.c_str());
    throw;
  }
  // The rename itself is durable once the directory is synced; a failure here loses nothing
  // that was there before, so it is not worth an error.
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  Fd dir_fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir_fd.get() >= 0) ::fsync(dir_fd.get());
}

}  // namespace saycan::sim
