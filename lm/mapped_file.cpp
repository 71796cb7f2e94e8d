#include "lm/mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <utility>

namespace saycan::lm {

namespace {

[[noreturn]] void throw_errno(const std::filesystem::path& path, const char* action) {
  throw std::system_error(errno, std::generic_category(), path.string() + ": cannot " + action);
}

// Closes the descriptor on every path out of the constructor; the map outlives it.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

MappedFile::MappedFile(const std::filesystem::path& path) : path_(path) {
  // O_NONBLOCK: opening a FIFO for reading waits for a writer otherwise; it is then refused
  // as not a regular file. The flag changes nothing for a regular file.
  FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) throw_errno(path, "open");
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) throw_errno(path, "stat");
  if (!S_ISREG(info.st_mode)) {
    throw std::system_error(std::make_error_code(std::errc::invalid_argument), path.string() + ": not a regular file");
  }
  size_ = static_cast<std::size_t>(info.st_size);
  // mmap refuses a zero length; an empty file is still a file the parser should judge.
  if (size_ == 0) return;
  void* address = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, file.fd, 0);
  if (address == MAP_FAILED) {
    size_ = 0;
    throw_errno(path, "mmap");
  }
  data_ = static_cast<const std::byte*>(address);
}

MappedFile::~MappedFile() { release(); }

MappedFile::MappedFile(MappedFile&& other) noexcept
    : path_(std::move(other.path_)), data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

void MappedFile::release() noexcept {
  if (data_ != nullptr) ::munmap(const_cast<std::byte*>(data_), size_);
  data_ = nullptr;
  size_ = 0;
}

}  // namespace saycan::lm
